#!/usr/bin/env bash
# Checks the sources' layout (.clang-format); builds the Release configuration (g++ 12) and
# the ASan+UBSan configuration (clang 14), with warnings in the project's own code as
# errors, and runs the whole test suite in each; compiles what a student gets for Windows
# (tools/check_windows.sh); then runs the test.sh of each extension folder (one with a
# cglib_extension.cmake, see CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== format"
git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format-14 --dry-run -Werror
for preset in release asan; do
  echo "== $preset"
  cmake --preset "$preset" -DCGLIB_WARNINGS_AS_ERRORS=ON >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
echo "== windows"
tools/check_windows.sh
for extension in */cglib_extension.cmake; do
  script="$(dirname "$extension")/test.sh"
  if [ -x "$script" ]; then
    echo "== $script"
    "$script"
  fi
done
