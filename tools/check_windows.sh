#!/usr/bin/env bash
# Checks that every C++ source a student gets compiles for Windows: each tracked .cpp file of
# the tree outside extension folders (those with a cglib_extension.cmake) goes through
# MinGW-w64's g++ with -fsyntax-only and the project's warnings as errors, as the viewer's
# build sees it (CGLIB_HAVE_VIEWER) and with the image module's loading code
# (CGLIB_IMAGE_IO_MODULE). Nothing is linked, so what only the
# linker would find (a function that Windows' libraries do not export) is not checked.
#
# The dependencies have no Windows build in Debian; their headers are portable, so the
# compiler gets those alone, through a temporary folder of links into /usr/include: never
# /usr/include itself, whose Linux headers would stand in for Windows' own.
#
# Prints a line per file and a summary; exits non-zero if any file fails. The compiler is
# Debian's g++-mingw-w64-x86-64-posix (tools/setup.sh); CGLIB_MINGW_CXX names another.
set -euo pipefail
cd "$(dirname "$0")/.."

compiler=${CGLIB_MINGW_CXX:-x86_64-w64-mingw32-g++-posix}
if ! command -v "$compiler" >/dev/null; then
  echo "check_windows: $compiler not found (apt-get install g++-mingw-w64-x86-64-posix)" >&2
  exit 1
fi

deps=$(mktemp -d)
trap 'rm -rf "$deps"' EXIT
# glm; tinygltf and the JSON parser of its implementation; the viewer's GLFW and Dear ImGui
# (the OpenGL headers are MinGW's own); GoogleTest; cg's CLI11; OpenImageIO.
for header in glm tiny_gltf.h nlohmann GLFW imgui gtest gmock CLI OpenImageIO; do
  if [ ! -e "/usr/include/$header" ]; then
    echo "check_windows: /usr/include/$header is missing (tools/setup.sh installs it)" >&2
    exit 1
  fi
  ln -s "/usr/include/$header" "$deps/$header"
done

# The definitions that CMake gives the sources (cglib/CMakeLists.txt,
# tests/sheet/CMakeLists.txt), with paths as a Windows build would have them.
flags=(
  -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror
  -Icglib/include -Itests/sheet -I04_bvh
  -isystem "$deps" -isystem "$deps/imgui"
  -DCGLIB_HAVE_VIEWER
  '-DCGLIB_SOURCE_DIR="C:/cglib"'
  '-DCGLIB_SHEET_DATA_DIR="C:/cglib/tests/sheet/data"'
  -DCGLIB_IMAGE_IO_MODULE=1
  '-DCGLIB_IMAGE_IO_BUILD_PATH="C:/cglib/build/cglib/libcglib_image_io.dll"'
  '-DCGLIB_IMAGE_IO_FILE="libcglib_image_io.dll"'
  '-DCGLIB_IMAGE_IO_FROM_BINDIR="../lib"'
)

# Compiles the file named last with the flags before it.
check_one() {
  local file=${!#} log status=0
  log=$("$compiler" "$@" 2>&1) || status=1
  # One write per file, so that the parallel compilations' lines do not mix.
  printf '%-7s %s\n%s' "$([ $status -eq 0 ] && echo ok || echo FAILED)" "$file" "${log:+$log$'\n'}"
  return $status
}
export -f check_one
export compiler

start=$SECONDS
# The framework's files: every extension folder left out.
files=('*.cpp')
for extension in */cglib_extension.cmake; do
  [ -f "$extension" ] && files+=(":!$(dirname "$extension")/")
done
count=$(git ls-files "${files[@]}" | wc -l)
status=0
git ls-files -z "${files[@]}" | xargs -0 -n1 -P2 bash -c 'check_one "$@"' _ "${flags[@]}" || status=1
echo "check_windows: $count files, $compiler, $((SECONDS - start)) s: $([ $status -eq 0 ] && echo ok || echo FAILED)"
exit $status
