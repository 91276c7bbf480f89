#!/usr/bin/env bash
# Checks the sources' layout; builds the Release configuration (g++ 12) and the ASan+UBSan
# configuration (clang 14), with warnings in the project's own code as errors, and runs the
# whole test suite in each; repeats the sandbox tests; then fuzzes the image, PFM and glTF
# readers for 60 s each under ASan+UBSan (fuzz/run.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
# The tree's layout is its .clang-format; the graded submissions stay as their authors wrote them.
echo "== format"
git ls-files -z '*.cpp' '*.h' ':!tests/grading/submissions/' | xargs -0 clang-format-14 --dry-run -Werror
for preset in release asan; do
  echo "== $preset"
  cmake --preset "$preset" -DCGLIB_WARNINGS_AS_ERRORS=ON >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
# The sandbox runs several programs at once when tests or gradings run in parallel: its tests
# again and again, four at a time, so that a race shows as a failure, not as bad luck.
echo "== sandbox, repeated"
ctest --preset release -R '^SandboxedRun\.' -j4 --repeat until-fail:20 --output-on-failure | grep -v -e ' Passed ' -e ' Start '
echo "== fuzz"
fuzz/run.sh 60
