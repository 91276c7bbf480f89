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
  target_link_libraries(grading_${task}_objects PUBLIC sheet_support cglib_methods cglib_oracles cglib_jobs)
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

# The table against the programs: every test listed once, the sheet's points per task; and
# against the points the task comments of the reference and the skeleton state.
add_executable(points_test points_test.cpp)
target_link_libraries(points_test PRIVATE grading_points cglib_test_support)
add_dependencies(points_test sheet_test)
target_compile_definitions(points_test PRIVATE CGLIB_SHEET_PROGRAM="$<TARGET_FILE:sheet_test>"
                           CGLIB_REFERENCE_FILE="${CGLIB_REFERENCE_SOURCE}" CGLIB_SKELETON_FILE="${CGLIB_SKELETON_SOURCE}")
foreach(task 1a 1b 1c 2a 2b bonus)
  add_dependencies(points_test grading_${task})
  target_compile_definitions(points_test PRIVATE CGLIB_GRADING_PROGRAM_${task}="$<TARGET_FILE:grading_${task}>")
endforeach()
gtest_discover_tests(points_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS grading)

# The plagiarism check across years and its side-by-side pages (grader/similarity*.h) on the
# correct submissions, the reference and the skeleton; it needs sim_c++ (similarity-tester)
# and clang-format-14, not the grader's program.
add_executable(similarity_across_years_test similarity_test.cpp)
target_link_libraries(similarity_across_years_test PRIVATE cglib_grade_support GTest::gtest_main cglib_warnings)
target_compile_definitions(similarity_across_years_test PRIVATE
  CGLIB_SUBMISSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/submissions" CGLIB_REFERENCE_SOURCE="${CGLIB_REFERENCE_SOURCE}"
  CGLIB_SKELETON_SOURCE="${CGLIB_SKELETON_SOURCE}" CGLIB_SIMILARITY_SCRATCH_DIR="${CGLIB_TEST_SCRATCH_DIR}")
gtest_discover_tests(similarity_across_years_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 120 LABELS grading)

# The feedback to students (grader/feedback.h) on results made by hand.
add_executable(feedback_test feedback_test.cpp)
target_link_libraries(feedback_test PRIVATE cglib_grade_support grading_points cglib_test_support)
gtest_discover_tests(feedback_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS grading)
# The submissions with known grades, made in the build tree: the correct solutions of
# submissions/ as they are, and each fault and hostile file from the reference solution and
# its one-mistake blocks, submissions/NAME.mistake.cpp (make_submission.cmake; see
# submissions/README.md). A block whose function the reference no longer defines, or defines
# twice, stops the build.
set(made_submissions_dir ${CMAKE_CURRENT_BINARY_DIR}/submissions)
file(GLOB correct_submissions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/submissions/correct_*.cpp)
file(GLOB mistake_blocks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/submissions/*.mistake.cpp)
set(made_submissions)
foreach(correct IN LISTS correct_submissions)
  get_filename_component(name ${correct} NAME)
  add_custom_command(OUTPUT ${made_submissions_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${correct} ${made_submissions_dir}/${name}
    DEPENDS ${correct}
    COMMENT "Copying the graded submission ${name}"
    VERBATIM)
  list(APPEND made_submissions ${made_submissions_dir}/${name})
endforeach()
foreach(blocks IN LISTS mistake_blocks)
  get_filename_component(name ${blocks} NAME)
  string(REGEX REPLACE "\\.mistake\\.cpp$" ".cpp" name ${name})
  add_custom_command(OUTPUT ${made_submissions_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -DREFERENCE=${CGLIB_REFERENCE_SOURCE} -DBLOCKS=${blocks}
            -DOUTPUT=${made_submissions_dir}/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/make_submission.cmake
    DEPENDS ${CGLIB_REFERENCE_SOURCE} ${blocks} ${CMAKE_CURRENT_SOURCE_DIR}/make_submission.cmake
    COMMENT "Making the graded submission ${name} from the reference and its blocks"
    VERBATIM)
  list(APPEND made_submissions ${made_submissions_dir}/${name})
endforeach()
add_custom_target(grading_submissions ALL DEPENDS ${made_submissions})
add_test(NAME MakeSubmission.PutsBlocksInPlaceAndFailsOnAChangedReference
  COMMAND ${CMAKE_COMMAND} -DREFERENCE=${CGLIB_REFERENCE_SOURCE} -DMAKER=${CMAKE_CURRENT_SOURCE_DIR}/make_submission.cmake
          -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/make-submission-test -P ${CMAKE_CURRENT_SOURCE_DIR}/make_submission_test.cmake)
set_tests_properties(MakeSubmission.PutsBlocksInPlaceAndFailsOnAChangedReference PROPERTIES LABELS grading)

# The grader against submissions with known grades: one run of `grade` (a fixture) and the
# tests that read its report. By default a set that covers each kind of outcome (a few
# minutes); with CGLIB_GRADE_ALL_SUBMISSIONS every submission made above (some 20 minutes).
# Not in a sanitized build: the grader compiles each submission with this build's compiler
# and flags, and builds it with AddressSanitizer itself.
option(CGLIB_GRADE_ALL_SUBMISSIONS "Grader tests: grade every submission of tests/grading/submissions" OFF)
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize" AND cglib_solution_markers)
  if(CGLIB_GRADE_ALL_SUBMISSIONS)
    set(graded ${made_submissions})
  else()
    set(graded)
    foreach(name correct_float_style fault_1b_transposed_kernel fault_2b_farther_first fault_crash_2b_infinite_recursion
                 fault_hang_2a_quickselect_equal_keys fault_nocompile_signature hostile_writes_outside hostile_fork_storm_1a)
      if(NOT ${made_submissions_dir}/${name}.cpp IN_LIST made_submissions)
        message(FATAL_ERROR "the graded set names ${name}, which tests/grading/submissions does not make")
      endif()
      list(APPEND graded ${made_submissions_dir}/${name}.cpp)
    endforeach()
  endif()
  # The reference last: a hostile file before it must not stop the batch.
  list(PREPEND graded ${CGLIB_SKELETON_SOURCE})
  list(APPEND graded ${CGLIB_EXERCISE_SOURCE})
  set(grader_out ${CMAKE_CURRENT_BINARY_DIR}/grader-run)
  add_test(NAME Grader.GradesTheSubmissions
    COMMAND ${CMAKE_COMMAND} -DGRADE=$<TARGET_FILE:grade> -DOUT=${grader_out} "-DSUBMISSIONS=${graded}"
      -DBUILD_SECONDS=30 -DTEST_SECONDS=30 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_grader.cmake)
  set_tests_properties(Grader.GradesTheSubmissions PROPERTIES FIXTURES_SETUP grader_run TIMEOUT 1800 LABELS grading)

  # However a batch is graded (one job or two, from the cache, in slices joined by --merge),
  # the JSON is the same; the gradebook CSV and Gradescope's autograder; the 2-minute rule
  # decided by the plain timed build alone (a quadratic split keeps 2a at the sheet's 120 s,
  # loses it at 20 s).
  set(batch_tests ${CMAKE_CURRENT_SOURCE_DIR}/batch)
  add_test(NAME Grader.SameReportHoweverTheBatchIsGraded
    COMMAND ${CMAKE_COMMAND} -DGRADE=$<TARGET_FILE:grade> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/same-report
      "-DSUBMISSIONS=${made_submissions_dir}/fault_1b_transposed_kernel.cpp;${made_submissions_dir}/fault_2b_farther_first.cpp;${made_submissions_dir}/fault_nocompile_signature.cpp"
      -P ${batch_tests}/same_report.cmake)
  add_test(NAME Grader.GradescopeAutograderGradesOneSubmission
    COMMAND ${CMAKE_COMMAND} -DGRADE=$<TARGET_FILE:grade> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gradescope
      -DSUBMISSION=${made_submissions_dir}/fault_1b_transposed_kernel.cpp -DEXPECTED_LOSS_TASK=1b
      -P ${batch_tests}/gradescope.cmake)
  add_test(NAME Grader.SlowButLegalBuildKeepsTask2a
    COMMAND ${CMAKE_COMMAND} -DGRADE=$<TARGET_FILE:grade> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/build-time-keeps
      -DSUBMISSION=${made_submissions_dir}/fault_2a_quadratic_split.cpp -DBUILD_SECONDS=120 -DKEEPS=ON
      -P ${batch_tests}/build_time_rule.cmake)
  add_test(NAME Grader.BuildOverTheLimitLosesTask2a
    COMMAND ${CMAKE_COMMAND} -DGRADE=$<TARGET_FILE:grade> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/build-time-loses
      -DSUBMISSION=${made_submissions_dir}/fault_2a_quadratic_split.cpp -DBUILD_SECONDS=20 -DKEEPS=OFF
      -P ${batch_tests}/build_time_rule.cmake)
  set_tests_properties(Grader.SameReportHoweverTheBatchIsGraded Grader.GradescopeAutograderGradesOneSubmission
    Grader.SlowButLegalBuildKeepsTask2a Grader.BuildOverTheLimitLosesTask2a PROPERTIES TIMEOUT 1800 LABELS grading)

  # The headers it reads are those of the made files (each begins with its blocks' header).
  add_executable(grader_test grader_test.cpp)
  target_link_libraries(grader_test PRIVATE GTest::gtest_main cglib_warnings)
  target_compile_definitions(grader_test PRIVATE CGLIB_GRADER_OUT_DIR="${grader_out}"
                             CGLIB_SUBMISSIONS_DIR="${made_submissions_dir}")
  add_dependencies(grader_test grading_submissions)
  gtest_discover_tests(grader_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES FIXTURES_REQUIRED grader_run LABELS grading)

  # The grader on a Slurm cluster (instructors/tools/grade_on_slurm.sh): a single-node
  # cluster started for the test, a few submissions through a job array of 2 tasks, the
  # same report as one `grade` (label slurm). Without Slurm or MUNGE the test fails and
  # says which package is missing: CI installs them (packages.txt), and a skipped test
  # would hide a broken setup.
  set(slurm_missing "")
  foreach(program sbatch sinfo slurmctld slurmd munged)
    string(TOUPPER "${program}" variable)
    find_program(CGLIB_${variable} ${program} PATHS /usr/sbin /sbin)
    if(NOT CGLIB_${variable})
      if(program STREQUAL "munged")
        list(APPEND slurm_missing "munged (Debian package munge)")
      elseif(program MATCHES "^slurm")
        list(APPEND slurm_missing "${program} (Debian package ${program}, part of slurm-wlm)")
      else()
        list(APPEND slurm_missing "${program} (Debian package slurm-client, part of slurm-wlm)")
      endif()
    endif()
  endforeach()
  if(slurm_missing)
    list(JOIN slurm_missing ", " slurm_missing)
    add_test(NAME Slurm.GradesAsOneProcessDoes
      COMMAND sh -c "echo \"not found: $0; install slurm-wlm munge (tools/setup.sh)\" >&2; exit 1" "${slurm_missing}")
  else()
    add_test(NAME Slurm.GradesAsOneProcessDoes
      COMMAND ${PROJECT_SOURCE_DIR}/instructors/tests/slurm/grade_on_slurm_test.sh $<TARGET_FILE:grade>
              ${made_submissions_dir})
  endif()
  # Both runs grade 4 submissions; the bound is for a machine whose cores are busy.
  # (PROCESSORS: the array's 2 tasks grade at once).
  set_tests_properties(Slurm.GradesAsOneProcessDoes PROPERTIES TIMEOUT 1800 PROCESSORS 2 LABELS slurm)
endif()
