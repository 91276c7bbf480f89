# The sheet's tests, shipped to the students: one GoogleTest program per task, whose tests
# carry the task's ctest label (ctest -L task1a, ..., ctest -L bonus). Each program links
# the job layer and the exercise file; the helpers (sheet_support) and the golden values of
# the reference solution (data/) come with them.
include(GoogleTest)

add_library(sheet_support STATIC sheet_support.cpp)
target_include_directories(sheet_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sheet_support PUBLIC CGLIB_SHEET_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(sheet_support PUBLIC cglib::cglib GTest::gtest cglib_warnings)

# cglib_add_sheet_test(TASK) builds TASK_test from TASK_test.cpp. Its objects are the OBJECT
# library sheet_TASK_objects, so that another program (a grader) can link them again.
# Tests are listed when ctest runs (PRE_TEST), not after every link: a build stays fast.
function(cglib_add_sheet_test task)
  add_library(sheet_${task}_objects OBJECT ${task}_test.cpp)
  target_link_libraries(sheet_${task}_objects PUBLIC sheet_support cglib_jobs)
  add_executable(${task}_test $<TARGET_OBJECTS:sheet_${task}_objects>)
  # The exercise after the job layer on the link line: it defines what the jobs call.
  target_link_libraries(${task}_test PRIVATE sheet_${task}_objects GTest::gtest_main cglib_jobs cglib::exercise)
  gtest_discover_tests(${task}_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 LABELS ${task})
endfunction()

foreach(task task1a task1b task1c task2a task2b bonus)
  cglib_add_sheet_test(${task})
endforeach()
