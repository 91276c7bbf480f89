# The instructors' parts: the framework's own answers to tasks 2a, 2b and 3 in another form
# (methods/), the trade-off studies and extremes (studies/), the instructors' tools and
# grader, their tests, benchmarks and fuzz targets. They reach cg through the registry
# (cglib/include/cglib/jobs/methods.h), which register.cpp fills.

# The SAH builder, the iterative and any-hit traversals and the FFT.
add_library(cglib_methods STATIC
  methods/src/bvh_sah_builder.cpp
  methods/src/bvh_traversal.cpp
  methods/src/fft.cpp
)
target_include_directories(cglib_methods PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/methods/include)
target_link_libraries(cglib_methods PUBLIC cglib_rt PRIVATE cglib_warnings)

# The oracles: the Gaussian, the filters and the DFT from their formulas in double and long
# double, and sRGB, written apart from the students' functions and the framework's; the
# tests, the grading checks and the studies compare with them.
add_library(cglib_oracles INTERFACE)
target_include_directories(cglib_oracles INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/oracles/include)
target_link_libraries(cglib_oracles INTERFACE cglib_core)

# cg --tradeoffs and its numerical extremes: they compare the sheet's functions with the
# methods above, and against references in double and long double. Like the job layer,
# they call the sheet's functions: a program links them with one exercise library.
add_library(cglib_studies STATIC
  studies/src/extremes.cpp
  studies/src/extremes_bvh.cpp
  studies/src/extremes_fourier.cpp
  studies/src/extremes_gauss.cpp
  studies/src/tradeoffs_bvh.cpp
  studies/src/tradeoffs_fourier.cpp
  studies/src/tradeoffs_gauss.cpp
  studies/src/tradeoffs_job.cpp
  studies/src/tradeoffs_report.cpp
)
target_include_directories(cglib_studies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/studies/include)
target_link_libraries(cglib_studies PUBLIC cglib_jobs cglib_methods PRIVATE cglib_oracles cglib_warnings)
# The trade-off report names the build type it measured.
set_property(SOURCE studies/src/tradeoffs_job.cpp APPEND PROPERTY COMPILE_DEFINITIONS CGLIB_BUILD_TYPE="$<CONFIG>")

# The registration, as an OBJECT library: a program that links it holds its static object,
# which adds the methods and --tradeoffs to the registry before main.
add_library(cglib_instructors_registry OBJECT register.cpp)
target_link_libraries(cglib_instructors_registry PUBLIC cglib_studies cglib_methods cglib_jobs PRIVATE cglib_warnings)
# The exercise again after them on the link line: it defines what the studies call.
target_link_libraries(cg PRIVATE cglib_instructors_registry cglib_jobs cglib_exercise)

# The students' skeleton (04_bvh/exercise_04.cpp, made from the reference by
# tools/make_skeleton) as a library of its own: the tests link it to show that they fail on
# an unsolved exercise.
set(CGLIB_REFERENCE_SOURCE "${CMAKE_CURRENT_SOURCE_DIR}/solution/exercise_04.cpp")
set(CGLIB_SKELETON_SOURCE "${PROJECT_SOURCE_DIR}/04_bvh/exercise_04.cpp")
add_library(cglib_exercise_skeleton STATIC EXCLUDE_FROM_ALL ${CGLIB_SKELETON_SOURCE})
target_link_libraries(cglib_exercise_skeleton PUBLIC cglib::cglib)

add_subdirectory(tools)
if(CGLIB_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(grader)
endif()
if(CGLIB_BUILD_BENCHMARKS AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  cglib_require(benchmark "libbenchmark-dev")
  add_subdirectory(bench)
endif()
if(CGLIB_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
