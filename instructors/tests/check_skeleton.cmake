# Fails unless SKELETON is what MAKE_SKELETON writes from REFERENCE (into SCRATCH).
#   cmake -DMAKE_SKELETON=... -DREFERENCE=... -DSKELETON=... -DSCRATCH=... -P check_skeleton.cmake
cmake_policy(VERSION 3.20)
execute_process(COMMAND "${MAKE_SKELETON}" "${REFERENCE}" "${SCRATCH}" RESULT_VARIABLE result ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "make_skeleton failed on ${REFERENCE}: ${errors}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${SCRATCH}" "${SKELETON}" RESULT_VARIABLE different)
if(different)
  message(FATAL_ERROR "${SKELETON} is not the skeleton of ${REFERENCE}: write it anew with "
                      "`cmake --build --preset release --target skeleton` and commit it")
endif()
