# cglib: framework for exercise sheet 4 (Gaussian filter, BVH, Fourier bonus).
# Students never edit this file; another exercise file is built with
#   cmake -DCGLIB_EXERCISE_SOURCE=/path/to/exercise_04.cpp ..
cmake_minimum_required(VERSION 3.20)
project(cglib VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CGLIB_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(CGLIB_TOP_LEVEL ON)
endif()

option(CGLIB_BUILD_TESTS      "Build the GoogleTest suites"         ${CGLIB_TOP_LEVEL})
option(CGLIB_INSTALL          "Generate install and export rules"   ${CGLIB_TOP_LEVEL})
option(CGLIB_BUILD_VIEWER     "Build the interactive viewer (GLFW, OpenGL, Dear ImGui)" ON)
set(cglib_module_default OFF)
if(UNIX)
  set(cglib_module_default ON)
endif()
option(CGLIB_IMAGE_IO_MODULE  "Read and write image files through a module loaded on first use (cglib/CMakeLists.txt)"
       ${cglib_module_default})

# Extensions: a top-level folder with a file cglib_extension.cmake adds to the framework
# (methods and batch jobs through the registry, cglib/include/cglib/jobs/methods.h, and its
# own tools and tests). Its file is read here, before any target, so that it may set the
# defaults below; its folder is added last. tools/setup.sh installs the packages of its
# packages.txt and tools/test.sh runs its test.sh.
file(GLOB cglib_extension_files "${PROJECT_SOURCE_DIR}/*/cglib_extension.cmake")
set(CGLIB_EXTENSION_DIRS "")
foreach(extension_file IN LISTS cglib_extension_files)
  get_filename_component(extension_dir "${extension_file}" DIRECTORY)
  list(APPEND CGLIB_EXTENSION_DIRS "${extension_dir}")
  include("${extension_file}")
endforeach()

set(CGLIB_EXERCISE_SOURCE "${PROJECT_SOURCE_DIR}/04_bvh/exercise_04.cpp" CACHE FILEPATH
    "The exercise file to build cg and the tests with (a student's submission when grading)")

set(CGLIB_ARCH "" CACHE STRING
    "Instruction set to compile for, e.g. x86-64-v3 or native (default: the compiler's portable baseline)")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(CGLIB_ARCH)
  # For every target alike: code built for different instruction sets must not mix.
  add_compile_options(-march=${CGLIB_ARCH})
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
# Before any target: the install paths appear in the targets' include directories.
include(GNUInstallDirs)
include(CglibDependencies)
include(CglibWarnings)

add_subdirectory(cglib)
add_subdirectory(04_bvh)
if(CGLIB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/sheet)
endif()
foreach(extension_dir IN LISTS CGLIB_EXTENSION_DIRS)
  add_subdirectory("${extension_dir}")
endforeach()
