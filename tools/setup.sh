#!/usr/bin/env bash
# Installs the Debian 12 packages cglib builds, tests and benchmarks with.
# Idempotent: when everything is installed it returns at once without touching apt.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  clang-14 libclang-rt-14-dev                            # the second compiler, its sanitizers
  libglm-dev libopenimageio-dev libtinygltf-dev          # the library
  libcli11-dev                                           # cg's command line
  libglfw3-dev libimgui-dev libgl-dev                    # the viewer
  libgtest-dev libgmock-dev libbenchmark-dev             # tests and benchmarks
  libembree-dev libopencv-dev libfftw3-dev               # peers in the benchmarks
  xvfb xauth libgl1-mesa-dri                             # the viewer's tests in a real window
  python3-matplotlib                                     # the plots of cg --tradeoffs
)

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
