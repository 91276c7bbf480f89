#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image: the grader's
# tree (cglib/, the instructors' tree as `grade --gradescope` packed it) is set up and built
# as its README says. Gradescope's image is Ubuntu; tools/setup.sh installs by Debian's
# package names, which Ubuntu shares.
set -euo pipefail
cd "$(dirname "$0")/cglib"
tools/setup.sh
cmake --preset release
cmake --build --preset release -j"$(nproc)" --target grade
chmod +x ../run_autograder
