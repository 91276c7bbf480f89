# Programs for instructors and maintainers; built with the project, never run by students.

# make_skeleton: the students' exercise file from the reference solution.
add_library(cglib_source_filters STATIC source_filters.cpp)
target_link_libraries(cglib_source_filters PRIVATE cglib_warnings)
add_executable(make_skeleton make_skeleton.cpp)
target_link_libraries(make_skeleton PRIVATE cglib_source_filters cglib_warnings)

# The students' package: build/<preset>/handout/uebung04/ and uebung04.zip, written by
# make_handout (what it ships is listed there) with `cmake --build --preset release --target handout`.
add_executable(make_handout make_handout.cpp)
target_link_libraries(make_handout PRIVATE cglib_source_filters cglib_warnings)
set(CGLIB_HANDOUT_DIR "${CMAKE_BINARY_DIR}/handout")
add_custom_target(handout
  COMMAND make_handout "${PROJECT_SOURCE_DIR}" "${CGLIB_HANDOUT_DIR}/uebung04"
  COMMAND ${CMAKE_COMMAND} -E rm -f "${CGLIB_HANDOUT_DIR}/uebung04.zip"
  COMMAND ${CMAKE_COMMAND} -E chdir "${CGLIB_HANDOUT_DIR}" ${CMAKE_COMMAND} -E tar cf uebung04.zip --format=zip uebung04
  DEPENDS make_handout
  COMMENT "Writing the students' package ${CGLIB_HANDOUT_DIR}/uebung04.zip"
  VERBATIM)

# make_mystery: the shipped spectrum assets/mystery.pfm from a secret image. Like every
# tool that makes a shipped asset, it uses only the framework, never the exercise file.
add_executable(make_mystery make_mystery.cpp)
target_link_libraries(make_mystery PRIVATE cglib::cglib cglib_warnings)

# make_scenes: the shipped scenes (assets/scenes/*.glb); see assets/README.md.
add_executable(make_scenes make_scenes.cpp)
target_link_libraries(make_scenes PRIVATE ${CGLIB_TINYGLTF_TARGET} glm::glm cglib_warnings)

# grade: the course grader's building blocks (see grade/CMakeLists.txt).
# Its build files in tools/grade-build/: the program itself is build/.../tools/grade.
add_subdirectory(grade grade-build)

# make_sheet_data: the golden values of the sheet's tests (tests/sheet/data/) from the
# reference solution. Instructors only: it links the exercise file, which must be the
# reference, and the tests' own inputs (tests/sheet/sheet_support.h).
if(CGLIB_BUILD_TESTS)
  add_executable(make_sheet_data make_sheet_data.cpp)
  target_link_libraries(make_sheet_data PRIVATE sheet_support cglib_jobs cglib::exercise cglib_warnings)
endif()
