# Every dependency comes from Debian 12. A missing one stops cmake with the package to install.
include_guard(GLOBAL)

macro(cglib_require package debian_package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR
      "cglib needs ${package}; install it with: sudo apt-get install ${debian_package}")
  endif()
endmacro()

cglib_require(Threads   "build-essential")
cglib_require(glm       "libglm-dev")
cglib_require(PkgConfig "pkg-config")
# OpenImageIO through pkg-config: Debian's CMake package file for it also demands the
# command-line tools of openimageio-tools, which the library does not need.
pkg_check_modules(OIIO QUIET IMPORTED_TARGET OpenImageIO)
if(NOT OIIO_FOUND)
  message(FATAL_ERROR "cglib needs OpenImageIO; install it with: sudo apt-get install libopenimageio-dev")
endif()
cglib_require(TinyGLTF  "libtinygltf-dev")
cglib_require(CLI11     "libcli11-dev")

if(CGLIB_BUILD_TESTS)
  cglib_require(GTest "libgtest-dev")
endif()
if(CGLIB_BUILD_BENCHMARKS)
  cglib_require(benchmark "libbenchmark-dev")
endif()
if(CGLIB_BUILD_VIEWER)
  cglib_require(glfw3 "libglfw3-dev")
  cglib_require(OpenGL "libgl-dev")
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
  if(NOT IMGUI_FOUND)
    message(FATAL_ERROR "cglib's viewer needs Dear ImGui; install it with: sudo apt-get install libimgui-dev")
  endif()
endif()
