# Gradescope's autograder, run against a fake /autograder tree:
#   cmake -DGRADE=... -DOUT=dir -DSUBMISSION=file.cpp -DEXPECTED_LOSS_TASK=1b -P gradescope.cmake
# `grade --gradescope` packs autograder.zip; its run_autograder grades SUBMISSION as
# root/submission/exercise_04.cpp and must write root/results/results.json in Gradescope's
# form: one test per check, their scores adding up to the score, points lost in
# EXPECTED_LOSS_TASK only. A submission folder without a .cpp gets a score of 0 and says why.
include(${CMAKE_CURRENT_LIST_DIR}/grade_steps.cmake)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}/unpacked" "${OUT}/root/submission")

run_grade(pack ARGS --gradescope "${OUT}")
execute_process(COMMAND "${CMAKE_COMMAND}" -E tar xf "${OUT}/autograder.zip" WORKING_DIRECTORY "${OUT}/unpacked"
                RESULT_VARIABLE status)
foreach(member setup.sh run_autograder cglib/CMakeLists.txt cglib/instructors/grader/grade_main.cpp
               cglib/instructors/solution/exercise_04.cpp)
  if(status OR NOT EXISTS "${OUT}/unpacked/${member}")
    message(FATAL_ERROR "autograder.zip lacks ${member} (unpacking: ${status})")
  endif()
endforeach()

function(run_autograder)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env "AUTOGRADER_ROOT=${OUT}/root" "CGLIB_GRADE=${GRADE}"
                          bash "${OUT}/unpacked/run_autograder"
                  RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(status OR NOT EXISTS "${OUT}/root/results/results.json")
    message(FATAL_ERROR "run_autograder exited with ${status} and wrote no results.json:\n${errors}")
  endif()
  file(READ "${OUT}/root/results/results.json" json)
  set(json "${json}" PARENT_SCOPE)
endfunction()

run_autograder()
string(JSON score GET "${json}" score)
if(NOT score STREQUAL "0" OR NOT json MATCHES "Hand in one file")
  message(FATAL_ERROR "with no file handed in, results.json is:\n${json}")
endif()

configure_file("${SUBMISSION}" "${OUT}/root/submission/exercise_04.cpp" COPYONLY)
run_autograder()
execute_process(COMMAND python3 "${CMAKE_CURRENT_LIST_DIR}/check_gradescope_results.py"
                        "${OUT}/root/results/results.json" "${EXPECTED_LOSS_TASK}"
                RESULT_VARIABLE status OUTPUT_VARIABLE summary ERROR_VARIABLE problem)
if(status)
  message(FATAL_ERROR "results.json (${OUT}/root/results/results.json): ${problem}")
endif()
message(STATUS "${summary}")
