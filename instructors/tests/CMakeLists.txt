# One GoogleTest program per concept; every TEST is its own ctest test.
include(GoogleTest)

# Scratch files of the tests stay inside the build tree.
set(CGLIB_TEST_SCRATCH_DIR "${CMAKE_CURRENT_BINARY_DIR}/scratch")
file(MAKE_DIRECTORY "${CGLIB_TEST_SCRATCH_DIR}")

add_library(cglib_test_support STATIC test_support.cpp)
target_include_directories(cglib_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cglib_test_support PUBLIC
  CGLIB_TEST_SCRATCH_DIR="${CGLIB_TEST_SCRATCH_DIR}"
  CGLIB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CGLIB_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  CGLIB_CG_PATH="$<TARGET_FILE:cg>")
target_link_libraries(cglib_test_support PUBLIC cglib::cglib cglib_methods cglib_oracles sheet_support GTest::gtest GTest::gtest_main
                      cglib_warnings)

# cglib_add_test(NAME source...) builds test program NAME of the framework alone and
# registers each of its tests with ctest. cglib_add_exercise_test does the same for a
# program that needs the sheet's functions: it links the job layer with the instructors'
# methods in its registry, and the exercise file.
function(cglib_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cglib_test_support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()
function(cglib_add_exercise_test name)
  add_library(${name}_objects OBJECT ${ARGN})
  target_link_libraries(${name}_objects PUBLIC cglib_test_support cglib_studies)
  add_executable(${name} $<TARGET_OBJECTS:${name}_objects>)
  # The exercise after the job layer on the link line: it defines what the jobs call.
  target_link_libraries(${name} PRIVATE ${name}_objects cglib_instructors_registry cglib_jobs cglib::exercise)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# cglib_add_skeleton_check(NAME [OBJECTS]) links the objects of exercise test program NAME
# (the OBJECT library OBJECTS, by default NAME_objects) with the students' skeleton instead
# of the solution, and registers one test that passes when that program runs to its end and
# reports failures: the tests can fail, and fail without crashing.
# A student's file or a submission has no solution markers: its "skeleton" is itself, and
# there is nothing to check.
file(STRINGS "${CGLIB_EXERCISE_SOURCE}" cglib_solution_markers REGEX "^[ \t]*// BEGIN SOLUTION")
function(cglib_add_skeleton_check name)
  if(NOT cglib_solution_markers)
    return()
  endif()
  set(objects ${name}_objects)
  if(ARGC GREATER 1)
    set(objects ${ARGV1})
  endif()
  add_executable(${name}_on_skeleton $<TARGET_OBJECTS:${objects}>)
  target_link_libraries(${name}_on_skeleton PRIVATE ${objects} GTest::gtest_main cglib_instructors_registry cglib_jobs
                        cglib_exercise_skeleton)
  add_test(NAME Skeleton.${name}FailsOnTheSkeleton
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${name}_on_skeleton>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_test_failures.cmake)
endfunction()

cglib_add_test(image_test image_test.cpp)
cglib_add_test(srgb8_test srgb8_test.cpp)
cglib_add_test(parallel_test parallel_test.cpp)

# The viewer's tests, label "viewer". Those in a real window run cg under xvfb-run, one
# at a time (several Xvfb servers started at once may race for a display number).
if(CGLIB_BUILD_VIEWER)
  function(cglib_add_viewer_test name)
    cmake_parse_arguments(VIEWER_TEST "" "" "SOURCES;PROPERTIES" ${ARGN})
    add_executable(${name} ${VIEWER_TEST_SOURCES})
    target_link_libraries(${name} PRIVATE cglib_test_support cglib_viewer cglib_instructors_registry cglib_jobs
                          cglib::exercise)
    add_dependencies(${name} cg)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS viewer ${VIEWER_TEST_PROPERTIES})
  endfunction()
  cglib_add_viewer_test(background_worker_test SOURCES background_worker_test.cpp)
  cglib_add_viewer_test(viewer_test SOURCES viewer_test.cpp)
  cglib_add_viewer_test(fourier_scene_test SOURCES fourier_scene_test.cpp)
  cglib_add_viewer_test(bvh_cost_panel_test SOURCES bvh_cost_panel_test.cpp)
  cglib_add_viewer_test(bvh_inspector_test SOURCES bvh_inspector_test.cpp)
  if(cglib_solution_markers)
    # The inspector in the viewer on the students' skeleton: these pass there.
    add_executable(bvh_inspector_on_skeleton_test bvh_inspector_on_skeleton_test.cpp)
    target_link_libraries(bvh_inspector_on_skeleton_test PRIVATE cglib_test_support cglib_viewer
                          cglib_instructors_registry cglib_jobs cglib_exercise_skeleton)
    gtest_discover_tests(bvh_inspector_on_skeleton_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS viewer)
  endif()
  find_program(CGLIB_XVFB_RUN xvfb-run)
  if(CGLIB_XVFB_RUN)
    # Under ASan, LeakSanitizer reports blocks that GLFW, Xlib and Mesa leave at exit (a bare
    # GLFW program that only opens a GL 3.3 window reports 255 of them), so the tests with a
    # window run without leak checks; address and undefined-behaviour errors still fail them.
    set(CGLIB_WINDOW_TEST_ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
    cglib_add_viewer_test(viewer_window_test SOURCES viewer_window_test.cpp
                          PROPERTIES RESOURCE_LOCK xvfb ENVIRONMENT ${CGLIB_WINDOW_TEST_ENVIRONMENT})
    target_compile_definitions(viewer_window_test PRIVATE CGLIB_XVFB_RUN="${CGLIB_XVFB_RUN}")
    # These run the viewer in their own process, so the whole program runs under xvfb-run.
    add_executable(viewer_shutdown_test viewer_shutdown_test.cpp)
    target_link_libraries(viewer_shutdown_test PRIVATE cglib_viewer cglib_instructors_registry cglib_jobs
                          cglib::exercise GTest::gtest GTest::gtest_main cglib_warnings)
    foreach(case ClosingWhileGaussFiltersReturns ClosingWhileBvhWorksReturns ClosingWhileRenderingSmallRoomReturns
                 ClosingWithoutASceneReturns)
      add_test(NAME ViewerShutdown.${case}
               COMMAND ${CGLIB_XVFB_RUN} -a -f ${CGLIB_TEST_SCRATCH_DIR}/xvfb.ViewerShutdown.${case}.auth
                       -s "-screen 0 1600x1000x24" $<TARGET_FILE:viewer_shutdown_test>
                       --gtest_filter=ViewerShutdown.${case})
      set_tests_properties(ViewerShutdown.${case} PROPERTIES LABELS viewer RESOURCE_LOCK xvfb TIMEOUT 300
                           ENVIRONMENT ${CGLIB_WINDOW_TEST_ENVIRONMENT})
    endforeach()
  else()
    message(STATUS "xvfb-run not found: the viewer's window tests are not registered (sudo apt-get install xvfb)")
  endif()
endif()
cglib_add_test(bitmap_font_test bitmap_font_test.cpp)
cglib_add_test(camera_test camera_test.cpp)
cglib_add_test(colormap_test colormap_test.cpp)
cglib_add_test(heatmap_test heatmap_test.cpp)
cglib_add_test(progress_test progress_test.cpp)
cglib_add_exercise_test(renderer_test renderer_test.cpp renderer_pictures_test.cpp)
cglib_add_test(cli_bvh_test cli_bvh_test.cpp)
# load_scene: its features, bad files, files made to attack it, and the shipped scenes
# (which make_scenes must write again byte for byte).
cglib_add_test(scene_file_test scene_file_test.cpp)
cglib_add_test(scene_file_bad_test scene_file_bad_test.cpp)
cglib_add_test(scene_file_hostile_test scene_file_hostile_test.cpp)
cglib_add_test(scene_file_shipped_test scene_file_shipped_test.cpp)
add_dependencies(scene_file_shipped_test make_scenes)
target_compile_definitions(scene_file_shipped_test PRIVATE CGLIB_MAKE_SCENES_PATH="$<TARGET_FILE:make_scenes>")
cglib_add_test(pfm_test pfm_test.cpp)
cglib_add_test(complex_image_test complex_image_test.cpp)
cglib_add_exercise_test(cli_fourier_test cli_fourier_test.cpp)
cglib_add_test(cli_gauss_test cli_gauss_test.cpp)

# The installed package works for another CMake project: install into the build tree,
# configure, build and run tests/consumer against it.
if(CGLIB_INSTALL)
  set(consumer_prefix "${CMAKE_CURRENT_BINARY_DIR}/consumer/prefix")
  set(consumer_build "${CMAKE_CURRENT_BINARY_DIR}/consumer/build")
  add_test(NAME Install.AnotherProjectFindsAndLinksCglib
    COMMAND ${CMAKE_COMMAND}
      -DCGLIB_BUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${consumer_prefix} -DCONSUMER_BUILD=${consumer_build}
      -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DBUILD_TYPE=$<CONFIG>
      "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  set_tests_properties(Install.AnotherProjectFindsAndLinksCglib PROPERTIES TIMEOUT 300)
endif()

# The grading checks on top of the sheet's tests (tests/sheet/). Each task's sheet tests
# also run on the skeleton (a program of the task's objects), where they must fail cleanly.
foreach(task task1a task1b task1c task2a task2b bonus)
  cglib_add_skeleton_check(${task}_test sheet_${task}_objects)
endforeach()
add_subdirectory(grading)
# The committed golden values are what the reference solution writes (tools/make_sheet_data).
# A build of another exercise file (a submission) would write other values.
if(cglib_solution_markers)
  cglib_add_test(sheet_data_test sheet_data_test.cpp)
  add_dependencies(sheet_data_test make_sheet_data)
  target_compile_definitions(sheet_data_test PRIVATE CGLIB_MAKE_SHEET_DATA_PATH="$<TARGET_FILE:make_sheet_data>"
                             CGLIB_SHEET_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/sheet/data")
endif()

# The framework's own parts that today's tasks use, instructors only: its fast transform,
# SAH builder, iterative and any-hit traversals, statistics, argument checks and counts.
cglib_add_test(fft_test fft_test.cpp)
cglib_add_test(kernel_arguments_test kernel_arguments_test.cpp)
cglib_add_test(bvh_sah_builder_test bvh_sah_builder_test.cpp)
cglib_add_test(bvh_traversal_test bvh_traversal_test.cpp)
cglib_add_test(bvh_statistics_test bvh_statistics_test.cpp)
cglib_add_test(count_aabb_intersections_test count_aabb_intersections_test.cpp)
foreach(test bvh_sah_builder_test bvh_traversal_test bvh_statistics_test count_aabb_intersections_test)
  target_link_libraries(${test} PRIVATE sheet_support)
endforeach()
cglib_add_exercise_test(bvh_job_test bvh_job_test.cpp)
target_link_libraries(bvh_job_test_objects PUBLIC sheet_support)

# The ray inspector and the BVH explorer: recorded traversals, the tree's topology, the
# overlays, and the inspector on the students' skeleton (where it says what is missing).
cglib_add_exercise_test(bvh_trace_test bvh_trace_test.cpp)
cglib_add_skeleton_check(bvh_trace_test)
cglib_add_test(bvh_overlay_test bvh_overlay_test.cpp)
cglib_add_exercise_test(bvh_topology_test bvh_topology_test.cpp)
cglib_add_skeleton_check(bvh_topology_test)
if(cglib_solution_markers)
  add_executable(inspector_on_skeleton_test inspector_on_skeleton_test.cpp)
  target_link_libraries(inspector_on_skeleton_test PRIVATE cglib_test_support cglib_instructors_registry cglib_jobs
                        cglib_exercise_skeleton)
  gtest_discover_tests(inspector_on_skeleton_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
cglib_add_test(aabb_test aabb_test.cpp)
cglib_add_test(triangle_intersection_test triangle_intersection_test.cpp triangle_accuracy_test.cpp)
cglib_add_test(batch_outputs_test batch_outputs_test.cpp)

# The grader's building blocks (grader/), without cglib or the exercise file.
# sandbox_probe misbehaves on purpose (fork storm, allocation storm, endless output, ...).
# It is built without sanitizers: under AddressSanitizer it would reserve terabytes of
# address space and fail every memory limit at once.
add_executable(sandbox_probe sandbox_probe.cpp)
target_compile_options(sandbox_probe PRIVATE -fno-sanitize=all)
target_link_options(sandbox_probe PRIVATE -fno-sanitize=all)
function(cglib_add_grade_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE cglib_grade_support GTest::gtest GTest::gtest_main cglib_warnings)
  target_compile_definitions(${name} PRIVATE GRADE_TEST_SCRATCH_DIR="${CGLIB_TEST_SCRATCH_DIR}"
                             GRADE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endfunction()
cglib_add_grade_test(sandboxed_run_test)
target_sources(sandboxed_run_test PRIVATE sandboxed_run_processes_test.cpp)
target_compile_definitions(sandboxed_run_test PRIVATE SANDBOX_PROBE_PATH="$<TARGET_FILE:sandbox_probe>")
add_dependencies(sandboxed_run_test sandbox_probe)
cglib_add_grade_test(similarity_test)

# The library calls nothing of the exercise: its archives (rt and core) linked whole into a
# program without the exercise (link_alone_main.cpp) leave no symbol undefined. And its
# layers run one way: core's archive linked whole without rt's leaves none either. Each
# program is built by its test, so that a failure names what is undefined.
add_executable(cglib_links_alone EXCLUDE_FROM_ALL link_alone_main.cpp)
target_link_libraries(cglib_links_alone PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,cglib_rt,cglib_core>")
# rt also names core, without the feature: core is linked whole wherever it occurs.
set_target_properties(cglib_links_alone PROPERTIES LINK_LIBRARY_OVERRIDE_cglib_core WHOLE_ARCHIVE)
add_test(NAME Layout.TheLibraryLinksWithoutTheExercise
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target cglib_links_alone)
set_tests_properties(Layout.TheLibraryLinksWithoutTheExercise PROPERTIES TIMEOUT 300)
add_executable(cglib_core_links_alone EXCLUDE_FROM_ALL link_alone_main.cpp)
target_link_libraries(cglib_core_links_alone PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,cglib_core>")
add_test(NAME Layout.TheCoreLinksWithoutRt
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target cglib_core_links_alone)
set_tests_properties(Layout.TheCoreLinksWithoutRt PROPERTIES TIMEOUT 300)
# The skeleton in 04_bvh/ is what make_skeleton writes from the reference now (the target
# `skeleton` writes it anew).
add_test(NAME Skeleton.TheShippedSkeletonIsMadeFromTheReference
  COMMAND ${CMAKE_COMMAND} -DMAKE_SKELETON=$<TARGET_FILE:make_skeleton> -DREFERENCE=${CGLIB_REFERENCE_SOURCE}
          -DSKELETON=${CGLIB_SKELETON_SOURCE} -DSCRATCH=${CGLIB_TEST_SCRATCH_DIR}/skeleton.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_skeleton.cmake)
cglib_add_test(input_file_test input_file_test.cpp)
cglib_add_test(printable_test printable_test.cpp)
cglib_add_test(platform_test platform_test.cpp)
cglib_add_test(image_input_test image_input_test.cpp)
cglib_add_test(scene_budget_test scene_budget_test.cpp)
cglib_add_exercise_test(work_limit_test work_limit_test.cpp)
cglib_add_exercise_test(work_watch_test work_watch_test.cpp)
cglib_add_test(cli_limits_test cli_limits_test.cpp)
cglib_add_test(cli_error_messages_test cli_error_messages_test.cpp)
cglib_add_test(cli_file_text_test cli_file_text_test.cpp)
cglib_add_exercise_test(interrupt_test interrupt_test.cpp)
cglib_add_exercise_test(extremes_test extremes_test.cpp)
cglib_add_exercise_test(bvh_ray_cost_test bvh_ray_cost_test.cpp)

# cg --tradeoffs --quick runs once, as the fixture of the tests that read what it wrote. Not
# under sanitizers: there it takes about 100 s (its Gauss and BVH studies 2.5 to 4.5 times as
# long as in Release) to measure times that mean nothing; extremes_test still runs every
# extreme case of its report under them.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(CGLIB_TRADEOFFS_DIR "${CGLIB_TEST_SCRATCH_DIR}/tradeoffs_quick")
  add_test(NAME Tradeoffs.QuickRun COMMAND cg --tradeoffs --quick --output-dir ${CGLIB_TRADEOFFS_DIR})
  set_tests_properties(Tradeoffs.QuickRun PROPERTIES FIXTURES_SETUP tradeoffs_quick TIMEOUT 600)
  add_library(tradeoffs_test_objects OBJECT tradeoffs_test.cpp)
  target_link_libraries(tradeoffs_test_objects PUBLIC cglib_test_support cglib_studies)
  target_compile_definitions(tradeoffs_test_objects PRIVATE CGLIB_TRADEOFFS_DIR="${CGLIB_TRADEOFFS_DIR}"
                             CGLIB_TEST_BUILD_TYPE="$<CONFIG>")
  add_executable(tradeoffs_test $<TARGET_OBJECTS:tradeoffs_test_objects>)
  target_link_libraries(tradeoffs_test PRIVATE tradeoffs_test_objects cglib_instructors_registry cglib_jobs
                        cglib::exercise)
  add_dependencies(tradeoffs_test cg)
  gtest_discover_tests(tradeoffs_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED tradeoffs_quick)
endif()

# The students' package as a student gets it (tests/handout_test.cmake): written by the
# `handout` target, unpacked from its zip, built with the sheet's commands, failing cleanly
# on the skeleton and passing with the reference dropped in. Several minutes: it builds the
# whole package once. Not in a sanitized build (the package builds with its own defaults).
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize" AND cglib_solution_markers)
  add_test(NAME Handout.ThePackageIsWritten
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target handout)
  set_tests_properties(Handout.ThePackageIsWritten PROPERTIES FIXTURES_SETUP handout_zip LABELS handout)
  add_test(NAME Handout.BuildsFromItsZipFailsCleanlyOnTheSkeletonAndPassesWithTheReference
    COMMAND ${CMAKE_COMMAND} -DHANDOUT_ZIP=${CMAKE_BINARY_DIR}/handout/uebung04.zip
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/handout-check -DREFERENCE=${CGLIB_EXERCISE_SOURCE}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/handout_test.cmake)
  set_tests_properties(Handout.BuildsFromItsZipFailsCleanlyOnTheSkeletonAndPassesWithTheReference
    PROPERTIES FIXTURES_REQUIRED handout_zip TIMEOUT 1800 LABELS handout)
endif()
