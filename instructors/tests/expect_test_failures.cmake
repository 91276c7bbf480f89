# Runs a GoogleTest program built against the students' skeleton. It must end normally
# (exit status 1, not a crash or a hang) and report failed tests; a program whose tests all
# pass on the skeleton has tests that cannot fail.
# 120 s: the tests take seconds on the skeleton; the bound only ends a program that hangs.
execute_process(COMMAND ${PROGRAM} --gtest_brief=1 RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output
                TIMEOUT 120)
if(result EQUAL 0)
  message(FATAL_ERROR "${PROGRAM}: every test passed on the skeleton:\n${output}")
endif()
if(NOT result EQUAL 1 OR NOT output MATCHES "FAILED")
  message(FATAL_ERROR "${PROGRAM}: did not end with test failures (status '${result}'):\n${output}")
endif()
string(REGEX MATCHALL "\\[  FAILED  \\] [A-Za-z0-9_]+\\.[A-Za-z0-9_]+" failed "${output}")
list(REMOVE_DUPLICATES failed)
list(LENGTH failed count)
message(STATUS "${count} test(s) fail on the skeleton, as they should")
