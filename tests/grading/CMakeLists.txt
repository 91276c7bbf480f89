# The instructors' grading checks, not shipped: one source per task (grade_1a_test.cpp, ...,
# suites Grade1a, ...), with the oracles and the larger inputs that the sheet's tests leave
# out, and the points table (points.h) that gives every test of tests/sheet/ and of these
# programs its task and points.
#
# For each task an OBJECT library grading_TASK_objects, and a program grading_TASK that
# links it with the sheet's objects of the task (sheet_taskTASK_objects), the job layer and
# the exercise: here the reference solution, on which every test must pass (label
# "grading"). The grader links the same objects with a submission.
include(GoogleTest)

add_library(grading_points STATIC points.cpp)
target_include_directories(grading_points PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grading_points PRIVATE cglib_warnings)

function(cglib_add_grading_program task sheet_task)
  add_library(grading_${task}_objects OBJECT grade_${task}_test.cpp)
  target_link_libraries(grading_${task}_objects PUBLIC sheet_support cglib_jobs)
  target_compile_definitions(grading_${task}_objects PRIVATE CGLIB_GRADING_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  add_executable(grading_${task} $<TARGET_OBJECTS:sheet_${sheet_task}_objects> $<TARGET_OBJECTS:grading_${task}_objects>)
  # The exercise after the job layer on the link line: it defines what the jobs call.
  target_link_libraries(grading_${task} PRIVATE sheet_${sheet_task}_objects grading_${task}_objects GTest::gtest_main
                        cglib_jobs cglib::exercise)
  # The sheet's tests run here a second time: the prefix keeps their ctest names apart.
  gtest_discover_tests(grading_${task} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 TEST_PREFIX "grading_${task}."
                       PROPERTIES TIMEOUT 600 LABELS grading)
endfunction()

cglib_add_grading_program(1a task1a)
cglib_add_grading_program(1b task1b)
cglib_add_grading_program(1c task1c)
cglib_add_grading_program(2a task2a)
cglib_add_grading_program(2b task2b)
cglib_add_grading_program(bonus bonus)

# The table against the programs: every test listed once, the sheet's points per task.
add_executable(points_test points_test.cpp)
target_link_libraries(points_test PRIVATE grading_points cglib_test_support)
foreach(task 1a 1b 1c 2a 2b bonus)
  set(sheet_task task${task})
  if(task STREQUAL "bonus")
    set(sheet_task bonus)
  endif()
  add_dependencies(points_test grading_${task} ${sheet_task}_test)
  target_compile_definitions(points_test PRIVATE CGLIB_GRADING_PROGRAM_${task}="$<TARGET_FILE:grading_${task}>"
                             CGLIB_SHEET_PROGRAM_${task}="$<TARGET_FILE:${sheet_task}_test>")
endforeach()
gtest_discover_tests(points_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS grading)
