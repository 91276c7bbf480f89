# The sheet's tests, shipped to the students: one GoogleTest program per task, whose tests
# carry the task's ctest label (ctest -L task1a, ..., ctest -L bonus). Each program links
# the job layer and the exercise file; the helpers (sheet_support) and the golden values of
# the reference solution (data/) come with them.
include(GoogleTest)

add_library(sheet_support STATIC sheet_support.cpp sheet_support_bounds.cpp sheet_support_checks.cpp)
target_include_directories(sheet_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sheet_support PUBLIC CGLIB_SHEET_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(sheet_support PUBLIC cglib::cglib GTest::gtest cglib_warnings)

# One OBJECT library per task, sheet_TASK_objects (TASK_test.cpp), so that another program (a
# grading program) can link a task's tests again; and one program of them all, sheet_test, whose tests
# carry their task's label. One program, not six: after an edit of exercise_04.cpp, make
# relinks it and cg, not seven programs (make after an edit: 4.0-4.7 s instead of 5.4-6.0 s
# on an idle 2-core machine).
set(sheet_tasks task1a task1b task1c task2a task2b bonus)
set(sheet_objects "")
foreach(task IN LISTS sheet_tasks)
  add_library(sheet_${task}_objects OBJECT ${task}_test.cpp)
  target_link_libraries(sheet_${task}_objects PUBLIC sheet_support cglib_jobs)
  list(APPEND sheet_objects $<TARGET_OBJECTS:sheet_${task}_objects>)
endforeach()
add_executable(sheet_test ${sheet_objects})
# The exercise after the job layer on the link line: it defines what the jobs call.
target_link_libraries(sheet_test PRIVATE sheet_support GTest::gtest_main cglib_jobs cglib::exercise)
# Tests are listed when ctest runs (PRE_TEST), not after every link: a build stays fast.
# Each task's suite gets the task's label: ctest -L task1a.
set(suite_task1a Task1a)
set(suite_task1b Task1b)
set(suite_task1c Task1c)
set(suite_task2a Task2a)
set(suite_task2b Task2b)
set(suite_bonus Bonus)
foreach(task IN LISTS sheet_tasks)
  gtest_discover_tests(sheet_test TEST_FILTER "${suite_${task}}.*" DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 LABELS ${task})
endforeach()
