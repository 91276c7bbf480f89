# The students' package, checked as a student gets it: unpacked from its zip into a fresh
# folder, its content checked (no answers, nothing of instructors/), built with the sheet's
# commands, its tests failing cleanly on the skeleton and passing with the reference solution
# dropped in, and the students' loop (edit, make) timed.
#
#   cmake -DHANDOUT_ZIP=... -DWORK_DIR=... -DREFERENCE=.../exercise_04.cpp -P handout_test.cmake
cmake_policy(VERSION 3.20)

function(fail)
  list(JOIN ARGN "" text)
  message(FATAL_ERROR "${text}")
endfunction()

function(run)
  cmake_parse_arguments(RUN "MAY_FAIL" "DIR;OUTPUT;RESULT" "COMMAND" ${ARGN})
  execute_process(COMMAND ${RUN_COMMAND} WORKING_DIRECTORY "${RUN_DIR}" RESULT_VARIABLE result
                  OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT RUN_MAY_FAIL AND NOT result EQUAL 0)
    fail("`${RUN_COMMAND}` in ${RUN_DIR} failed (${result}):\n${output}")
  endif()
  if(RUN_OUTPUT)
    set(${RUN_OUTPUT} "${output}" PARENT_SCOPE)
  endif()
  if(RUN_RESULT)
    set(${RUN_RESULT} "${result}" PARENT_SCOPE)
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
run(COMMAND ${CMAKE_COMMAND} -E tar xf "${HANDOUT_ZIP}" DIR "${WORK_DIR}")
set(package "${WORK_DIR}/uebung04")
if(NOT EXISTS "${package}/04_bvh/exercise_04.cpp")
  fail("${HANDOUT_ZIP} holds no uebung04/04_bvh/exercise_04.cpp")
endif()

# ---- What is in it -------------------------------------------------------------------
foreach(present CMakeLists.txt Kompilieren.txt README.md 04_bvh/main.cpp assets/mystery.pfm assets/astronaut.png
                assets/scenes/hall.glb tests/sheet/CMakeLists.txt tools/setup.sh)
  if(NOT EXISTS "${package}/${present}")
    fail("the package lacks ${present}")
  endif()
endforeach()
# The package is the tree without instructors/: nothing of it, and no other file naming it.
if(EXISTS "${package}/instructors")
  fail("the package holds instructors/")
endif()
file(GLOB_RECURSE files LIST_DIRECTORIES false "${package}/*")
foreach(file IN LISTS files)
  if(file MATCHES "\\.(cpp|h|txt|cmake|md|sh|json)$")
    file(READ "${file}" text)
    foreach(marker "BEGIN SOLUTION" "END SOLUTION" "// SKELETON:" "instructors/" "CGLIB_INSTRUCTOR_EDITION"
                   "Instructors: this is the reference")
      string(FIND "${text}" "${marker}" at)
      if(NOT at EQUAL -1)
        fail("${file} holds \"${marker}\": instructors' text in the students' package")
      endif()
    endforeach()
    # No definition of the framework's answers: a fast transform, a SAH build, an
    # iterative traversal.
    if(text MATCHES "(fft_2d|build_sah|intersect_nearest|intersect_any)\\([^)]*\\)[ \t\r\n]*\\{")
      fail("${file} defines ${CMAKE_MATCH_1}, one of the framework's answers to a task")
    endif()
  endif()
endforeach()
file(READ "${package}/04_bvh/exercise_04.cpp" skeleton)
foreach(task "\"1a\"" "\"1b\"" "\"1c\"" "\"2a\"" "\"2b\"" "\"3\"")
  string(FIND "${skeleton}" "NotImplemented(${task}" at)
  if(at EQUAL -1)
    fail("the skeleton's exercise_04.cpp has no NotImplemented(${task}, ...) stub")
  endif()
endforeach()

# ---- Built as the sheet says: mkdir build && cd build && cmake .. && make -----------------
# (make with two jobs, as two cores allow; the build is the same.)
file(MAKE_DIRECTORY "${package}/build")
run(COMMAND ${CMAKE_COMMAND} .. DIR "${package}/build")
run(COMMAND make -j2 DIR "${package}/build")

# The skeleton's tests fail, each program running to its end with a failure, none crashing.
run(COMMAND ctest --output-on-failure DIR "${package}/build" OUTPUT tests RESULT result MAY_FAIL)
if(result EQUAL 0)
  fail("the sheet's tests pass on the skeleton:\n${tests}")
endif()
if(tests MATCHES "(SegFault|Child aborted|Subprocess aborted|Timeout|Exception: )")
  fail("a test of the skeleton crashed or hung instead of failing (${CMAKE_MATCH_1}):\n${tests}")
endif()
string(FIND "${tests}" "is not implemented yet" at)
if(at EQUAL -1)
  fail("the skeleton's test failures do not say which task is not implemented:\n${tests}")
endif()
# cg --fourier on the skeleton says which task is missing and shows no picture.
run(COMMAND ./cg --fourier DIR "${package}/build" OUTPUT fourier RESULT result MAY_FAIL)
if(NOT result EQUAL 1 OR NOT fourier MATCHES "task 3: DiscreteFourier2D::transform is not implemented yet")
  fail("cg --fourier on the skeleton should exit 1 naming task 3, gave ${result}:\n${fourier}")
endif()
if(EXISTS "${package}/assignment_images/reconstruction.png")
  fail("cg --fourier on the skeleton wrote a reconstruction")
endif()

# ---- With the reference solution dropped in, every test passes -------------------------
configure_file("${REFERENCE}" "${package}/04_bvh/exercise_04.cpp" COPYONLY)
string(TIMESTAMP start "%s")
run(COMMAND make DIR "${package}/build")
string(TIMESTAMP stop "%s")
math(EXPR seconds "${stop} - ${start}")
message(STATUS "the students' loop: make after replacing exercise_04.cpp took ${seconds} s")
run(COMMAND ctest --output-on-failure DIR "${package}/build" OUTPUT tests RESULT result MAY_FAIL)
if(NOT result EQUAL 0)
  fail("the sheet's tests fail with the reference solution in the package:\n${tests}")
endif()
message(STATUS "the package builds from its zip, fails cleanly on the skeleton and passes with the reference")
