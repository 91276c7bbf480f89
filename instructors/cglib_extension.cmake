# The instructors' parts of cglib (README.md here), an extension of the framework: read by
# the top-level CMakeLists.txt before any target. In this tree cg and the tests are built
# with the reference solution unless another exercise file is given.
set(CGLIB_EXERCISE_SOURCE "${CMAKE_CURRENT_LIST_DIR}/solution/exercise_04.cpp" CACHE FILEPATH
    "The exercise file to build cg and the tests with (a student's submission when grading)")
option(CGLIB_BUILD_BENCHMARKS "Build the Google Benchmark programs of instructors/bench" ${CGLIB_TOP_LEVEL})
option(CGLIB_BUILD_FUZZERS "Build the libFuzzer targets of instructors/fuzz (clang; see fuzz/run.sh)" OFF)
