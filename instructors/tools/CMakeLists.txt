# The instructors' tools: the skeleton, the package, the shipped assets and the sheet's golden values.

# make_skeleton: the students' exercise file from the reference solution. The target
# `skeleton` writes it into 04_bvh/exercise_04.cpp (a test checks that the file there is
# what it writes).
add_library(cglib_source_filters STATIC source_filters.cpp)
target_link_libraries(cglib_source_filters PRIVATE cglib_warnings)
add_executable(make_skeleton make_skeleton.cpp)
target_link_libraries(make_skeleton PRIVATE cglib_source_filters cglib_warnings)
add_custom_target(skeleton
  COMMAND make_skeleton "${CGLIB_REFERENCE_SOURCE}" "${CGLIB_SKELETON_SOURCE}"
  DEPENDS make_skeleton
  COMMENT "Writing ${CGLIB_SKELETON_SOURCE} from ${CGLIB_REFERENCE_SOURCE}"
  VERBATIM)

# The students' package: build/<preset>/handout/uebung04/ and uebung04.zip, the tree without
# instructors/ (make_handout.cmake), with `cmake --build --preset release --target handout`.
set(CGLIB_HANDOUT_DIR "${CMAKE_BINARY_DIR}/handout")
add_custom_target(handout
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT_DIR=${CGLIB_HANDOUT_DIR}/uebung04
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_handout.cmake
  COMMENT "Writing the students' package ${CGLIB_HANDOUT_DIR}/uebung04.zip"
  VERBATIM)

# make_mystery: the shipped spectrum assets/mystery.pfm from a secret image. Like every
# tool that makes a shipped asset, it uses only the framework and its methods, never the
# exercise file.
add_executable(make_mystery make_mystery.cpp)
target_link_libraries(make_mystery PRIVATE cglib_methods cglib_warnings)

# make_scenes: the shipped scenes (assets/scenes/*.glb); see assets/README.md.
add_executable(make_scenes make_scenes.cpp scene_meshes.cpp)
target_link_libraries(make_scenes PRIVATE ${CGLIB_TINYGLTF_TARGET} glm::glm cglib_warnings)

# make_sheet_data: the golden values of the sheet's tests (tests/sheet/data/) from the
# reference solution. It links the exercise file, which must be the
# reference, and the tests' own inputs (tests/sheet/sheet_support.h).
if(CGLIB_BUILD_TESTS)
  add_executable(make_sheet_data make_sheet_data.cpp)
  target_link_libraries(make_sheet_data PRIVATE sheet_support cglib_jobs cglib::exercise cglib_warnings)
endif()
