# Google Benchmark programs: built by default, never run by ctest. Peers (OpenCV, Embree,
# FFTW) are measured in the same run when their Debian packages are installed.
find_package(OpenCV QUIET COMPONENTS core imgproc)
find_package(embree 3 QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FFTW3F QUIET IMPORTED_TARGET fftw3f)
endif()

# cglib_add_benchmark(NAME source...) builds benchmark program NAME, with the job layer and
# the exercise file (the reference solution is measured beside the peers).
function(cglib_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE benchmark::benchmark cglib_warnings)
  target_compile_definitions(${name} PRIVATE CGLIB_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
endfunction()

cglib_add_benchmark(gauss_bench gauss_bench.cpp)
if(OpenCV_FOUND)
  target_link_libraries(gauss_bench PRIVATE opencv_core opencv_imgproc)
  target_compile_definitions(gauss_bench PRIVATE CGLIB_HAVE_OPENCV)
  message(STATUS "gauss_bench: OpenCV ${OpenCV_VERSION} measured alongside")
else()
  message(STATUS "gauss_bench: OpenCV not found (libopencv-dev), measured without it")
endif()

cglib_add_benchmark(fourier_bench fourier_bench.cpp)
if(FFTW3F_FOUND)
  target_link_libraries(fourier_bench PRIVATE PkgConfig::FFTW3F)
  target_compile_definitions(fourier_bench PRIVATE CGLIB_HAVE_FFTW3F=1)
endif()

cglib_add_benchmark(render_bench render_bench.cpp)
if(TARGET embree)
  target_link_libraries(render_bench PRIVATE embree)
  target_compile_definitions(render_bench PRIVATE CGLIB_HAVE_EMBREE)
endif()
if(CGLIB_BUILD_VIEWER)
  cglib_add_benchmark(viewer_bench viewer_bench.cpp)
  target_link_libraries(viewer_bench PRIVATE cglib_viewer)
  target_compile_definitions(viewer_bench PRIVATE CGLIB_CG_PROGRAM="$<TARGET_FILE:cg>")
  add_dependencies(viewer_bench cg)
endif()
cglib_add_benchmark(scene_loader_bench scene_loader_bench.cpp)
target_link_libraries(scene_loader_bench PRIVATE ${CGLIB_TINYGLTF_TARGET})

cglib_add_benchmark(bvh_bench bvh_bench.cpp)
if(TARGET embree)
  target_link_libraries(bvh_bench PRIVATE embree)
  target_compile_definitions(bvh_bench PRIVATE CGLIB_HAVE_EMBREE)
endif()

# Last on each link line: the instructors' methods in the registry, then the exercise, which
# defines what the job layer and the viewer call.
foreach(bench gauss_bench fourier_bench render_bench scene_loader_bench bvh_bench)
  target_link_libraries(${bench} PRIVATE cglib_instructors_registry cglib_jobs cglib::exercise)
endforeach()
if(CGLIB_BUILD_VIEWER)
  target_link_libraries(viewer_bench PRIVATE cglib_instructors_registry cglib_jobs cglib::exercise)
endif()
