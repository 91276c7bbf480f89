#!/usr/bin/env bash
# Installs the Debian 12 packages cglib builds and tests with, and those that an extension
# folder (one with a cglib_extension.cmake, see CMakeLists.txt) lists in its packages.txt.
# Idempotent: when everything is installed it returns at once without touching apt.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libglm-dev libopenimageio-dev libtinygltf-dev          # the library
  g++-mingw-w64-x86-64-posix nlohmann-json3-dev          # tools/check_windows.sh
  libcli11-dev                                           # cg's command line
  libglfw3-dev libimgui-dev libgl-dev libgl1-mesa-dri    # the viewer
  libgtest-dev libgmock-dev                              # the tests
  clang-14 libclang-rt-14-dev clang-format-14            # tools/test.sh: the sanitizers' build, the layout check
)
for extension in */cglib_extension.cmake; do
  list="$(dirname "$extension")/packages.txt"
  [ -f "$list" ] || continue
  # shellcheck disable=SC2207 # package names hold no spaces
  packages+=($(sed 's/#.*//' "$list"))
done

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
