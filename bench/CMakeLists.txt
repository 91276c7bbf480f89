# Google Benchmark programs: built by default, never run by ctest. Peers (OpenCV, Embree,
# FFTW) are measured in the same run when their Debian packages are installed.
find_package(OpenCV QUIET COMPONENTS core imgproc)
find_package(embree 3 QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FFTW3F QUIET IMPORTED_TARGET fftw3f)
endif()

# cglib_add_benchmark(NAME source...) builds benchmark program NAME.
function(cglib_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cglib::exercise benchmark::benchmark cglib_warnings)
  target_compile_definitions(${name} PRIVATE CGLIB_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
endfunction()
cglib_add_benchmark(render_bench render_bench.cpp)
if(embree_FOUND)
  target_link_libraries(render_bench PRIVATE embree)
  target_compile_definitions(render_bench PRIVATE CGLIB_HAVE_EMBREE)
endif()
if(CGLIB_BUILD_VIEWER)
  cglib_add_benchmark(viewer_bench viewer_bench.cpp)
  target_link_libraries(viewer_bench PRIVATE cglib_viewer)
endif()
