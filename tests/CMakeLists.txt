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
cglib_add_test(fourier_test fourier_test.cpp)
cglib_add_test(pfm_test pfm_test.cpp)
cglib_add_test(complex_image_test complex_image_test.cpp)
cglib_add_test(cg_fourier_test cg_fourier_test.cpp)
cglib_add_test(srgb8_test srgb8_test.cpp)

# The viewer's tests, label "viewer". Those in a real window run cg under xvfb-run, one
# at a time (several Xvfb servers started at once may race for a display number).
if(CGLIB_BUILD_VIEWER)
  function(cglib_add_viewer_test name)
    cmake_parse_arguments(VIEWER_TEST "" "" "SOURCES;PROPERTIES" ${ARGN})
    add_executable(${name} ${VIEWER_TEST_SOURCES})
    target_link_libraries(${name} PRIVATE cglib_test_support cglib_viewer)
    add_dependencies(${name} cg)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS viewer ${VIEWER_TEST_PROPERTIES})
  endfunction()
  cglib_add_viewer_test(background_worker_test SOURCES background_worker_test.cpp)
  cglib_add_viewer_test(viewer_test SOURCES viewer_test.cpp)
  cglib_add_viewer_test(fourier_scene_test SOURCES fourier_scene_test.cpp)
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
    target_link_libraries(viewer_shutdown_test PRIVATE cglib_viewer GTest::gtest GTest::gtest_main cglib_warnings)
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
cglib_add_test(renderer_test renderer_test.cpp)
cglib_add_test(bvh_cli_test bvh_cli_test.cpp)
cglib_add_test(scene_loader_test scene_loader_test.cpp)
add_dependencies(scene_loader_test make_scenes)
target_compile_definitions(scene_loader_test PRIVATE CGLIB_MAKE_SCENES_PATH="$<TARGET_FILE:make_scenes>")
cglib_add_test(bvh_traversal_test bvh_traversal_test.cpp)
cglib_add_test(bvh_invariants_test bvh_invariants_test.cpp)
cglib_add_test(aabb_test aabb_test.cpp)
cglib_add_test(triangle_intersection_test triangle_intersection_test.cpp)
