# libFuzzer targets for cglib's readers of input files: images (Image::load), PFM
# (cglib::read_pfm) and glTF scenes (load_scene). They need clang and a build of their own
# in which cglib itself carries the fuzzer's instrumentation; fuzz/run.sh configures one
# (build/fuzz), builds these targets and runs each for a given time.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CGLIB_BUILD_FUZZERS needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14; "
                      "fuzz/run.sh configures such a build")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(FATAL_ERROR "CGLIB_BUILD_FUZZERS: cglib itself must be compiled for the fuzzer, with "
                      "CMAKE_CXX_FLAGS=\"-fsanitize=fuzzer-no-link,address,undefined\"; fuzz/run.sh configures such a build")
endif()

# Images and PFM are read by the core layer, scenes by the rt layer.
foreach(reader image pfm gltf)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${reader} PRIVATE cglib_warnings)
endforeach()
target_link_libraries(fuzz_image PRIVATE cglib::core)
target_link_libraries(fuzz_pfm PRIVATE cglib::core)
target_link_libraries(fuzz_gltf PRIVATE cglib::rt)

# The seed corpora, written from assets/ at build time (nothing large is kept in the tree).
add_executable(make_fuzz_seeds make_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE cglib::core cglib_warnings)
set(CGLIB_FUZZ_SEEDS "${CMAKE_CURRENT_BINARY_DIR}/seeds")
add_custom_command(OUTPUT ${CGLIB_FUZZ_SEEDS}/stamp
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
          $<TARGET_FILE:make_fuzz_seeds> ${PROJECT_SOURCE_DIR}/assets ${CGLIB_FUZZ_SEEDS}
  COMMAND ${CMAKE_COMMAND} -E touch ${CGLIB_FUZZ_SEEDS}/stamp
  DEPENDS make_fuzz_seeds ${PROJECT_SOURCE_DIR}/assets/astronaut.png ${PROJECT_SOURCE_DIR}/assets/mystery.pfm
          ${PROJECT_SOURCE_DIR}/assets/scenes/small_room.glb
  COMMENT "Writing the fuzzers' seed corpora")
add_custom_target(fuzz_seeds ALL DEPENDS ${CGLIB_FUZZ_SEEDS}/stamp)
