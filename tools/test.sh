#!/usr/bin/env bash
# Builds the Release configuration (g++ 12) and the ASan+UBSan configuration (clang 14),
# with warnings in the project's own code as errors, and runs the whole test suite in each;
# then fuzzes the image, PFM and glTF readers for 60 s each under ASan+UBSan (fuzz/run.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
for preset in release asan; do
  echo "== $preset"
  cmake --preset "$preset" -DCGLIB_WARNINGS_AS_ERRORS=ON >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
echo "== fuzz"
fuzz/run.sh 60
