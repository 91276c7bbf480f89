#!/usr/bin/env bash
# Builds the Release and the ASan+UBSan configurations and runs the whole test suite in each.
set -euo pipefail
cd "$(dirname "$0")/.."
for preset in release asan; do
  echo "== $preset"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
