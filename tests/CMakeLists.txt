# One GoogleTest program per concept; every TEST is its own ctest test.
include(GoogleTest)

# Scratch files of the tests stay inside the build tree.
set(CGLIB_TEST_SCRATCH_DIR "${CMAKE_CURRENT_BINARY_DIR}/scratch")
file(MAKE_DIRECTORY "${CGLIB_TEST_SCRATCH_DIR}")

add_library(cglib_test_support INTERFACE)
target_include_directories(cglib_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_sources(cglib_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp)
target_compile_definitions(cglib_test_support INTERFACE
  CGLIB_TEST_SCRATCH_DIR="${CGLIB_TEST_SCRATCH_DIR}"
  CGLIB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CGLIB_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  CGLIB_CG_PATH="$<TARGET_FILE:cg>")
target_link_libraries(cglib_test_support INTERFACE cglib::exercise GTest::gtest GTest::gtest_main cglib_warnings)

# cglib_add_test(NAME source...) builds test program NAME and registers its tests.
function(cglib_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cglib_test_support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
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
target_compile_definitions(scene_loader_test PRIVATE CGLIB_MAKE_SCENES_PATH="$<TARGET_FILE:make_scenes>")
cglib_add_test(bvh_traversal_test bvh_traversal_test.cpp)
cglib_add_test(bvh_invariants_test bvh_invariants_test.cpp)
cglib_add_test(aabb_test aabb_test.cpp)
cglib_add_test(triangle_intersection_test triangle_intersection_test.cpp)
