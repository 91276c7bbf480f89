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
  src/huge_pages.cpp
  src/image.cpp
  src/image_io.cpp
  src/input_file.cpp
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
  PRIVATE TinyGLTF::TinyGLTF ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:cglib_warnings>)
target_compile_features(cglib PUBLIC cxx_std_17)
# Programs link only the shared libraries they use.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  target_link_options(cglib INTERFACE "LINKER:--as-needed")
endif()

# OpenImageIO brings some 260 shared libraries, and loading them costs about half a second.
# Image files are read and written by this module, which cglib loads on the first image
# file (src/image_io.cpp): a program starts without it, the viewer shows its window first.
# It lies beside libcglib.a, in the build tree and installed.
add_library(cglib_image_io MODULE src/image_io_oiio.cpp)
target_link_libraries(cglib_image_io PRIVATE PkgConfig::OIIO cglib_warnings)
set_target_properties(cglib_image_io PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(cglib cglib_image_io)
file(RELATIVE_PATH cglib_lib_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_property(SOURCE src/image_io.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  CGLIB_IMAGE_IO_BUILD_PATH="$<TARGET_FILE:cglib_image_io>" CGLIB_IMAGE_IO_FROM_BINDIR="${cglib_lib_from_bin}")
# Programs built against the installed package find the module by their run path.
target_link_options(cglib INTERFACE "$<INSTALL_INTERFACE:LINKER:-rpath,$<INSTALL_PREFIX>/${CMAKE_INSTALL_LIBDIR}>")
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
  install(TARGETS cglib_image_io LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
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
