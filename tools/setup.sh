#!/usr/bin/env bash
# Installs the Debian 12 packages cglib builds and tests with; in the instructors' tree also
# those of its benchmarks, the second compiler, the grader and the viewer's window tests.
# Idempotent: when everything is installed it returns at once without touching apt.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libglm-dev libopenimageio-dev libtinygltf-dev          # the library
  libcli11-dev                                           # cg's command line
  libglfw3-dev libimgui-dev libgl-dev libgl1-mesa-dri    # the viewer
  libgtest-dev libgmock-dev                              # the tests
)
if grep -q "CGLIB_INSTRUCTOR_EDITION ON" cmake/CglibEdition.cmake; then
  packages+=(
    clang-14 libclang-rt-14-dev                          # the second compiler, its sanitizers, libFuzzer
    clang-format-14                                      # the layout check
    libbenchmark-dev                                     # benchmarks
    libembree-dev libopencv-dev libfftw3-dev             # peers in the benchmarks
    xvfb xauth                                           # the viewer's tests in a real window
    bubblewrap similarity-tester                         # the grader's sandbox and plagiarism check
    python3-matplotlib                                   # the plots of cg --tradeoffs
  )
fi

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
[ ${#missing[@]} -eq 0 ] && exit 0

run_as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
run_as_root apt-get update -qq
run_as_root apt-get install -y -qq --no-install-recommends "${missing[@]}"
