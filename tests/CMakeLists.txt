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
target_link_libraries(cglib_test_support PUBLIC cglib::cglib GTest::gtest GTest::gtest_main cglib_warnings)

# cglib_add_test(NAME source...) builds test program NAME against the exercise file and
# registers each of its tests with ctest.
function(cglib_add_test name)
  add_library(${name}_objects OBJECT ${ARGN})
  target_link_libraries(${name}_objects PUBLIC cglib_test_support cglib::exercise)
  add_executable(${name} $<TARGET_OBJECTS:${name}_objects>)
  target_link_libraries(${name} PRIVATE ${name}_objects)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# cglib_add_skeleton_check(NAME) links test program NAME's objects with the students'
# skeleton instead of the solution, and registers one test that passes when that program
# runs to its end and reports failures: the tests can fail, and fail without crashing.
# A student's file or a submission has no solution markers: its "skeleton" is itself, and
# there is nothing to check.
file(STRINGS "${CGLIB_EXERCISE_SOURCE}" cglib_solution_markers REGEX "^[ \t]*// BEGIN SOLUTION")
function(cglib_add_skeleton_check name)
  if(NOT cglib_solution_markers)
    return()
  endif()
  add_executable(${name}_on_skeleton $<TARGET_OBJECTS:${name}_objects>)
  target_link_libraries(${name}_on_skeleton PRIVATE cglib_test_support cglib_exercise_skeleton)
  set_target_properties(${name}_on_skeleton PROPERTIES CGLIB_LINK_SKELETON ON)
  add_test(NAME Skeleton.${name}FailsOnTheSkeleton
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${name}_on_skeleton>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_test_failures.cmake)
endfunction()

cglib_add_test(image_test image_test.cpp)
cglib_add_test(bitmap_font_test bitmap_font_test.cpp)
cglib_add_test(camera_test camera_test.cpp)
cglib_add_test(colormap_test colormap_test.cpp)
cglib_add_test(heatmap_test heatmap_test.cpp)
cglib_add_test(progress_test progress_test.cpp)
cglib_add_test(renderer_test renderer_test.cpp)
cglib_add_test(bvh_cli_test bvh_cli_test.cpp)
cglib_add_test(scene_loader_test scene_loader_test.cpp)
add_dependencies(scene_loader_test make_scenes)
target_compile_definitions(scene_loader_test_objects PRIVATE CGLIB_MAKE_SCENES_PATH="$<TARGET_FILE:make_scenes>")
cglib_add_test(fourier_test fourier_test.cpp)
cglib_add_skeleton_check(fourier_test)
cglib_add_test(pfm_test pfm_test.cpp)
cglib_add_test(complex_image_test complex_image_test.cpp)
cglib_add_test(cg_fourier_test cg_fourier_test.cpp)
cglib_add_test(gauss_kernel_test gauss_kernel_test.cpp)
cglib_add_test(gauss_filter_test gauss_filter_test.cpp)
cglib_add_skeleton_check(gauss_kernel_test)
cglib_add_skeleton_check(gauss_filter_test)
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
cglib_add_test(bvh_traversal_test bvh_traversal_test.cpp)
cglib_add_skeleton_check(bvh_traversal_test)
cglib_add_test(bvh_invariants_test bvh_invariants_test.cpp)
cglib_add_skeleton_check(bvh_invariants_test)
cglib_add_test(aabb_test aabb_test.cpp)
cglib_add_test(triangle_intersection_test triangle_intersection_test.cpp)
