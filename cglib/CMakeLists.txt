# The cglib static library: everything of the framework except the students' exercise file.
add_library(cglib STATIC
  src/asset_paths.cpp
  src/atomic_file.cpp
  src/bitmap_font.cpp
  src/bvh.cpp
  src/bvh_sah.cpp
  src/bvh_traversal.cpp
  src/camera.cpp
  src/colormap.cpp
  src/complex_image.cpp
  src/cpu_dispatch.cpp
  src/fft.cpp
  src/heatmap.cpp
  src/image.cpp
  src/image_io.cpp
  src/kernel_arguments.cpp
  src/parallel.cpp
  src/pfm.cpp
  src/progress.cpp
  src/renderer.cpp
  src/scene_loader.cpp
  src/shading.cpp
  src/srgb8.cpp
)
add_library(cglib::cglib ALIAS cglib)
target_include_directories(cglib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cglib
  PUBLIC glm::glm Threads::Threads
  PRIVATE PkgConfig::OIIO TinyGLTF::TinyGLTF $<BUILD_INTERFACE:cglib_warnings>)
target_compile_features(cglib PUBLIC cxx_std_17)
# OpenImageIO brings some 250 shared libraries, and loading them costs a quarter of a
# second at every start. Programs that never read or write an image file (most test
# programs) then do not load it at all.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  target_link_options(cglib INTERFACE "LINKER:--as-needed")
endif()
# The source tree is the last place asset_paths.cpp looks for assets/.
set_source_files_properties(src/asset_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS CGLIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(cglib PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The viewer is a library of its own: its scenes call the exercise's functions, which live
# in cglib_exercise (04_bvh/CMakeLists.txt), built on top of cglib.
if(CGLIB_BUILD_VIEWER)
  add_library(cglib_viewer STATIC
    src/gui/background_worker.cpp
    src/gui/bvh_scene.cpp
    src/gui/fourier_scene.cpp
    src/gui/gauss_scene.cpp
    src/gui/image_view.cpp
    src/gui/viewer.cpp
  )
  add_library(cglib::viewer ALIAS cglib_viewer)
  target_link_libraries(cglib_viewer
    PUBLIC cglib_exercise
    PRIVATE glfw OpenGL::GL PkgConfig::IMGUI $<BUILD_INTERFACE:cglib_warnings>)
  target_compile_definitions(cglib_viewer PUBLIC CGLIB_HAVE_VIEWER)
endif()

if(CGLIB_INSTALL)
  include(CMakePackageConfigHelpers)
  install(TARGETS cglib EXPORT cglibTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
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
