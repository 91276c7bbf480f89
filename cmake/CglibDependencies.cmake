# Every dependency comes from Debian 12. A missing one stops cmake with the package to install.
# With vcpkg's toolchain (the Visual Studio preset, vcpkg.json; untested) the same libraries
# come from their own CMake packages instead. Either way the libraries that have no common
# target name are reached through CGLIB_OIIO_TARGET, CGLIB_IMGUI_TARGET and CGLIB_TINYGLTF_TARGET.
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
cglib_require(CLI11     "libcli11-dev")

if(VCPKG_TOOLCHAIN)
  find_package(OpenImageIO CONFIG REQUIRED)
  set(CGLIB_OIIO_TARGET OpenImageIO::OpenImageIO)
  # vcpkg's tinygltf is the header alone; cglib then compiles its implementation.
  find_path(CGLIB_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
  add_library(cglib_tinygltf STATIC ${PROJECT_SOURCE_DIR}/cglib/src/rt/tinygltf_implementation.cpp)
  target_include_directories(cglib_tinygltf PUBLIC ${CGLIB_TINYGLTF_INCLUDE_DIR})
  set(CGLIB_TINYGLTF_TARGET cglib_tinygltf)
else()
  cglib_require(PkgConfig "pkg-config")
  # OpenImageIO through pkg-config: Debian's CMake package file for it also demands the
  # command-line tools of openimageio-tools, which the library does not need.
  pkg_check_modules(OIIO QUIET IMPORTED_TARGET OpenImageIO)
  if(NOT OIIO_FOUND)
    message(FATAL_ERROR "cglib needs OpenImageIO; install it with: sudo apt-get install libopenimageio-dev")
  endif()
  set(CGLIB_OIIO_TARGET PkgConfig::OIIO)
  cglib_require(TinyGLTF "libtinygltf-dev")
  set(CGLIB_TINYGLTF_TARGET TinyGLTF::TinyGLTF)
endif()

if(CGLIB_BUILD_TESTS)
  cglib_require(GTest "libgtest-dev")
endif()
if(CGLIB_BUILD_VIEWER)
  cglib_require(glfw3 "libglfw3-dev")
  cglib_require(OpenGL "libgl-dev")
  if(VCPKG_TOOLCHAIN)
    find_package(imgui CONFIG REQUIRED)
    set(CGLIB_IMGUI_TARGET imgui::imgui)
  else()
    pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
    if(NOT IMGUI_FOUND)
      message(FATAL_ERROR "cglib's viewer needs Dear ImGui; install it with: sudo apt-get install libimgui-dev")
    endif()
    set(CGLIB_IMGUI_TARGET PkgConfig::IMGUI)
  endif()
endif()
