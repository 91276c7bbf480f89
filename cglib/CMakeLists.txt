# The cglib static library: the framework. It never calls the sheet's functions (the
# students' 04_bvh/exercise_04.cpp): those are handed to it, as BVH::Builder and BvhQueries,
# by the job layer below.
add_library(cglib STATIC
  src/core/asset_paths.cpp
  src/core/atomic_file.cpp
  src/core/bitmap_font.cpp
  src/rt/bvh.cpp
  src/rt/bvh_overlay.cpp
  src/rt/bvh_statistics.cpp
  src/rt/bvh_topology.cpp
  src/rt/bvh_trace.cpp
  src/rt/camera.cpp
  src/core/colormap.cpp
  src/core/complex_image.cpp
  src/rt/gltf_accessors.cpp
  src/rt/gltf_nodes.cpp
  src/rt/gltf_read_budget.cpp
  src/rt/gltf_uri_policy.cpp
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
  src/rt/renderer.cpp
  src/rt/scene_file.cpp
  src/rt/shading.cpp
  src/core/spectrum_images.cpp
  src/core/srgb8.cpp
)
add_library(cglib::cglib ALIAS cglib)
target_include_directories(cglib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cglib
  PUBLIC glm::glm Threads::Threads
  PRIVATE ${CGLIB_TINYGLTF_TARGET} $<BUILD_INTERFACE:cglib_warnings>)
target_compile_features(cglib PUBLIC cxx_std_17)
# Programs link only the shared libraries they use.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  target_link_options(cglib INTERFACE "LINKER:--as-needed")
endif()

# OpenImageIO brings a few hundred shared libraries, and loading them at start delays every
# program noticeably, also one that never reads an image. Where the system can load
# libraries at run time, image files are read and written by this module, which cglib loads
# on the first image file (src/core/image_io.cpp): a program starts without it, the viewer
# shows its window first. It lies beside libcglib.a, in the build tree and installed.
# Elsewhere (CGLIB_IMAGE_IO_MODULE off) the same code is linked into cglib.
if(CGLIB_IMAGE_IO_MODULE)
  add_library(cglib_image_io MODULE src/core/image_io_oiio.cpp)
  target_link_libraries(cglib_image_io PRIVATE ${CGLIB_OIIO_TARGET} cglib_warnings)
  set_target_properties(cglib_image_io PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  add_dependencies(cglib cglib_image_io)
  target_link_libraries(cglib PRIVATE ${CMAKE_DL_LIBS})
  file(RELATIVE_PATH cglib_lib_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
  set_property(SOURCE src/core/image_io.cpp APPEND PROPERTY COMPILE_DEFINITIONS CGLIB_IMAGE_IO_MODULE=1
    CGLIB_IMAGE_IO_BUILD_PATH="$<TARGET_FILE:cglib_image_io>" CGLIB_IMAGE_IO_FILE="$<TARGET_FILE_NAME:cglib_image_io>"
    CGLIB_IMAGE_IO_FROM_BINDIR="${cglib_lib_from_bin}")
  # Programs built against the installed package find the module by their run path.
  target_link_options(cglib INTERFACE "$<INSTALL_INTERFACE:LINKER:-rpath,$<INSTALL_PREFIX>/${CMAKE_INSTALL_LIBDIR}>")
else()
  target_sources(cglib PRIVATE src/core/image_io_oiio.cpp)
  target_link_libraries(cglib PRIVATE ${CGLIB_OIIO_TARGET})
endif()
# The source tree is the last place asset_paths.cpp looks for assets/.
set_source_files_properties(src/core/asset_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS CGLIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(cglib PROPERTIES POSITION_INDEPENDENT_CODE ON)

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
target_link_libraries(cglib_jobs PUBLIC cglib PRIVATE $<BUILD_INTERFACE:cglib_warnings>)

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
  install(TARGETS cglib cglib_jobs EXPORT cglibTargets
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
