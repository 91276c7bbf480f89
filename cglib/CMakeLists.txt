# The framework, in two static libraries with arrows one way (README.md, Layout):
#   cglib_core (cglib::core): images, PFM, complex images, the platform, files, the bitmap
#     font, colour maps, parallel loops and progress (include/cglib/core/, src/core/);
#   cglib_rt (cglib::rt): boxes, triangle soups, the BVH with its statistics, trace and
#     overlay, the camera, the renderer, shading and scene files (include/cglib/rt/, src/rt/).
# rt uses core; core includes no header of rt and calls nothing of it. Neither calls the
# sheet's functions (the students' 04_bvh/exercise_04.cpp): those are handed to them, as
# BVH::Builder and BvhQueries, by the job layer below. `cglib` (cglib::cglib) is both layers,
# for what uses the framework as a whole: the exercise, the sheet's tests, the instructors'.
add_library(cglib_core STATIC
  src/core/asset_paths.cpp
  src/core/atomic_file.cpp
  src/core/bitmap_font.cpp
  src/core/colormap.cpp
  src/core/complex_image.cpp
  src/core/heatmap.cpp
  src/core/image.cpp
  src/core/image_io.cpp
  src/core/input_file.cpp
  src/core/kernel_arguments.cpp
  src/core/parallel.cpp
  src/core/pfm.cpp
  src/core/platform.cpp
  src/core/printable.cpp
  src/core/progress.cpp
  src/core/spectrum_images.cpp
  src/core/srgb8.cpp
)
add_library(cglib::core ALIAS cglib_core)
set_target_properties(cglib_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
target_include_directories(cglib_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cglib_core
  PUBLIC glm::glm Threads::Threads
  PRIVATE $<BUILD_INTERFACE:cglib_warnings>)
target_compile_features(cglib_core PUBLIC cxx_std_17)
# Programs link only the shared libraries they use.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  target_link_options(cglib_core INTERFACE "LINKER:--as-needed")
endif()

# OpenImageIO brings a few hundred shared libraries, and loading them at start delays every
# program noticeably, also one that never reads an image. Where the system can load
# libraries at run time, image files are read and written by this module, which cglib_core
# loads on the first image file (src/core/image_io.cpp): a program starts without it, the
# viewer shows its window first. It lies beside libcglib_core.a, in the build tree and
# installed. Elsewhere (CGLIB_IMAGE_IO_MODULE off) the same code is linked into cglib_core.
if(CGLIB_IMAGE_IO_MODULE)
  add_library(cglib_image_io MODULE src/core/image_io_oiio.cpp)
  target_link_libraries(cglib_image_io PRIVATE ${CGLIB_OIIO_TARGET} cglib_warnings)
  set_target_properties(cglib_image_io PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  add_dependencies(cglib_core cglib_image_io)
  target_link_libraries(cglib_core PRIVATE ${CMAKE_DL_LIBS})
  file(RELATIVE_PATH cglib_lib_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
  set_property(SOURCE src/core/image_io.cpp APPEND PROPERTY COMPILE_DEFINITIONS CGLIB_IMAGE_IO_MODULE=1
    CGLIB_IMAGE_IO_BUILD_PATH="$<TARGET_FILE:cglib_image_io>" CGLIB_IMAGE_IO_FILE="$<TARGET_FILE_NAME:cglib_image_io>"
    CGLIB_IMAGE_IO_FROM_BINDIR="${cglib_lib_from_bin}")
  # Programs built against the installed package find the module by their run path.
  target_link_options(cglib_core INTERFACE "$<INSTALL_INTERFACE:LINKER:-rpath,$<INSTALL_PREFIX>/${CMAKE_INSTALL_LIBDIR}>")
else()
  target_sources(cglib_core PRIVATE src/core/image_io_oiio.cpp)
  target_link_libraries(cglib_core PRIVATE ${CGLIB_OIIO_TARGET})
endif()
# The source tree is the last place asset_paths.cpp looks for assets/.
set_source_files_properties(src/core/asset_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS CGLIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_library(cglib_rt STATIC
  src/rt/bvh.cpp
  src/rt/bvh_overlay.cpp
  src/rt/bvh_statistics.cpp
  src/rt/bvh_topology.cpp
  src/rt/bvh_trace.cpp
  src/rt/camera.cpp
  src/rt/gltf_accessors.cpp
  src/rt/gltf_nodes.cpp
  src/rt/gltf_read_budget.cpp
  src/rt/gltf_uri_policy.cpp
  src/rt/renderer.cpp
  src/rt/scene_file.cpp
  src/rt/shading.cpp
)
add_library(cglib::rt ALIAS cglib_rt)
set_target_properties(cglib_rt PROPERTIES EXPORT_NAME rt POSITION_INDEPENDENT_CODE ON)
target_link_libraries(cglib_rt
  PUBLIC cglib_core
  PRIVATE ${CGLIB_TINYGLTF_TARGET} $<BUILD_INTERFACE:cglib_warnings>)

add_library(cglib INTERFACE)
add_library(cglib::cglib ALIAS cglib)
target_link_libraries(cglib INTERFACE cglib_rt)

# The job layer: each task's settings, defaults, inputs and checks, shared by cg's batch
# mode and the viewer. It calls the sheet's functions, so a program links it together with
# one exercise library (04_bvh/CMakeLists.txt): the solution, the skeleton or a submission.
add_library(cglib_jobs STATIC
  src/jobs/batch.cpp
  src/jobs/bvh_job.cpp
  src/jobs/bvh_ray_cost.cpp
  src/jobs/fourier_job.cpp
  src/jobs/gauss_job.cpp
  src/jobs/inspect_job.cpp
  src/jobs/interrupt.cpp
  src/jobs/methods.cpp
  src/jobs/work_limit.cpp
  src/jobs/work_watch.cpp
)
add_library(cglib::jobs ALIAS cglib_jobs)
set_target_properties(cglib_jobs PROPERTIES EXPORT_NAME jobs)
target_link_libraries(cglib_jobs PUBLIC cglib_rt PRIVATE $<BUILD_INTERFACE:cglib_warnings>)

# The viewer, on top of the job layer (and, like it, linked with an exercise library).
if(CGLIB_BUILD_VIEWER)
  add_library(cglib_viewer STATIC
    src/gui/background_worker.cpp
    src/gui/bvh_cost_panel.cpp
    src/gui/bvh_explorer.cpp
    src/gui/bvh_inspector.cpp
    src/gui/bvh_inspector_picture.cpp
    src/gui/bvh_scene.cpp
    src/gui/fourier_scene.cpp
    src/gui/gauss_scene.cpp
    src/gui/image_view.cpp
    src/gui/viewer.cpp
    src/gui/viewer_window.cpp
  )
  add_library(cglib::viewer ALIAS cglib_viewer)
  target_link_libraries(cglib_viewer
    PUBLIC cglib_jobs
    PRIVATE glfw OpenGL::GL ${CGLIB_IMGUI_TARGET} $<BUILD_INTERFACE:cglib_warnings>)
  target_compile_definitions(cglib_viewer PUBLIC CGLIB_HAVE_VIEWER)
endif()

if(CGLIB_INSTALL)
  include(CMakePackageConfigHelpers)
  install(TARGETS cglib cglib_core cglib_rt cglib_jobs EXPORT cglibTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(CGLIB_IMAGE_IO_MODULE)
    install(TARGETS cglib_image_io LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
  install(DIRECTORY include/cglib DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT cglibTargets NAMESPACE cglib:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cglib)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cglibConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/cglibConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cglib)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cglibConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cglibConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/cglibConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cglib)
endif()
