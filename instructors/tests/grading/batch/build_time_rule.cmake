# The sheet's 2-minute rule is decided by the plain timed build alone:
#   cmake -DGRADE=... -DOUT=dir -DSUBMISSION=slow.cpp -DBUILD_SECONDS=s -DKEEPS=ON|OFF -P build_time_rule.cmake
# grades a correct but slow build (a quadratic split) with the limit BUILD_SECONDS and
# requires task 2a to keep all its points (KEEPS) or to lose them all, whatever the
# AddressSanitizer runs take; a build over the limit is graded twice and must give the same
# JSON bytes (its measured time is in the Markdown report only).
include(${CMAKE_CURRENT_LIST_DIR}/grade_steps.cmake)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
run_grade(graded ARGS "${SUBMISSION}" --no-cache --work-dir "${OUT}/work" --json "${OUT}/graded.json"
                      --build-seconds ${BUILD_SECONDS} --test-seconds 180)
file(READ "${OUT}/graded.json" json)
file(READ "${OUT}/graded.md" report)
string(JSON points GET "${json}" submissions 0 points 2a)
string(JSON findings GET "${json}" submissions 0 findings)
string(REGEX MATCH "The BVH build of the hall took [0-9.]+ s" took "${report}")
if(KEEPS AND NOT points STREQUAL "6.0")
  message(FATAL_ERROR "with a limit of ${BUILD_SECONDS} s, task 2a earned ${points} of 6 (${took}): ${findings}")
elseif(NOT KEEPS AND (NOT points STREQUAL "0.0" OR NOT findings MATCHES "took longer than the limit"))
  message(FATAL_ERROR "with a limit of ${BUILD_SECONDS} s, task 2a earned ${points} (${took}): ${findings}")
endif()
message(STATUS "limit ${BUILD_SECONDS} s: ${took}; task 2a ${points} of 6")
if(NOT KEEPS)
  run_grade(again ARGS "${SUBMISSION}" --no-cache --work-dir "${OUT}/work" --json "${OUT}/again.json"
                       --build-seconds ${BUILD_SECONDS} --test-seconds 180)
  require_same_bytes("${OUT}/graded.json" "${OUT}/again.json" "the same file graded again")
endif()
