# cglib: framework for exercise sheet 4 (Gaussian filter, BVH, Fourier bonus).
# Students never edit this file; instructors grade another exercise file with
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
option(CGLIB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${CGLIB_TOP_LEVEL})
option(CGLIB_INSTALL          "Generate install and export rules"   ${CGLIB_TOP_LEVEL})
option(CGLIB_BUILD_VIEWER     "Build the interactive viewer (GLFW, OpenGL, Dear ImGui)" ON)
set(cglib_module_default OFF)
if(UNIX)
  set(cglib_module_default ON)
endif()
option(CGLIB_IMAGE_IO_MODULE  "Read and write image files through a module loaded on first use (cglib/CMakeLists.txt)"
       ${cglib_module_default})
option(CGLIB_BUILD_FUZZERS    "Build the libFuzzer targets of fuzz/ (clang; see fuzz/run.sh)" OFF)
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
include(CglibEdition)
# Before any target: the install paths appear in the targets' include directories.
include(GNUInstallDirs)
include(CglibDependencies)
include(CglibWarnings)

add_subdirectory(cglib)
add_subdirectory(04_bvh)
if(CGLIB_INSTRUCTOR_EDITION)
  # The instructors' tools (skeleton, scenes, spectrum, hand-out, grader) and, below, their
  # tests, benchmarks and fuzz targets; the students' package has the sheet's tests alone.
  add_subdirectory(tools)
endif()

if(CGLIB_BUILD_TESTS)
  enable_testing()
  if(CGLIB_INSTRUCTOR_EDITION)
    add_subdirectory(tests)
  else()
    add_subdirectory(tests/sheet)
  endif()
endif()
if(CGLIB_BUILD_BENCHMARKS AND CGLIB_INSTRUCTOR_EDITION)
  add_subdirectory(bench)
endif()
if(CGLIB_BUILD_FUZZERS AND CGLIB_INSTRUCTOR_EDITION)
  add_subdirectory(fuzz)
endif()
