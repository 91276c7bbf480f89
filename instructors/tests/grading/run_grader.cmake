# Runs the grader once over a set of submissions with known grades (a ctest fixture):
#   cmake -DGRADE=... -DOUT=dir -DSUBMISSIONS="a.cpp;b.cpp" -DBUILD_SECONDS=s -DTEST_SECONDS=s -P run_grader.cmake
# writes OUT/report.md (its standard output), OUT/grades.csv, OUT/grades.json and OUT/stderr.txt,
# and fails when the grader fails or its JSON does not list every submission.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(
  COMMAND "${GRADE}" ${SUBMISSIONS} --csv "${OUT}/grades.csv" --json "${OUT}/grades.json"
          --work-dir "${OUT}/work" --no-cache --build-seconds ${BUILD_SECONDS} --test-seconds ${TEST_SECONDS}
  OUTPUT_FILE "${OUT}/report.md"
  ERROR_FILE "${OUT}/stderr.txt"
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  file(READ "${OUT}/stderr.txt" errors)
  message(FATAL_ERROR "grade exited with ${status}:\n${errors}")
endif()
file(READ "${OUT}/grades.json" json)
string(JSON listed ERROR_VARIABLE problem LENGTH "${json}" submissions)
if(problem)
  message(FATAL_ERROR "grades.json is not the documented JSON: ${problem}")
endif()
list(LENGTH SUBMISSIONS given)
if(NOT listed EQUAL given)
  message(FATAL_ERROR "grades.json lists ${listed} submissions, the grader was given ${given}")
endif()
math(EXPR last "${listed} - 1")
foreach(i RANGE ${last})
  foreach(key file points total sheet_total passed compiled compile_error findings tasks)
    string(JSON type ERROR_VARIABLE problem TYPE "${json}" submissions ${i} ${key})
    if(problem)
      message(FATAL_ERROR "grades.json: submission ${i} has no \"${key}\": ${problem}")
    endif()
  endforeach()
endforeach()
message(STATUS "graded ${listed} submissions; the report is ${OUT}/report.md")
