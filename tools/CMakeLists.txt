# Programs for instructors and maintainers; built with the project, never run by students.

# make_skeleton: the students' exercise file from the reference solution.
add_executable(make_skeleton make_skeleton.cpp)
target_link_libraries(make_skeleton PRIVATE cglib_warnings)

# make_mystery: the shipped spectrum assets/mystery.pfm from a secret image. Like every
# tool that makes a shipped asset, it uses only the framework, never the exercise file.
add_executable(make_mystery make_mystery.cpp)
target_link_libraries(make_mystery PRIVATE cglib::cglib cglib_warnings)

# make_scenes: the shipped scenes (assets/scenes/*.glb); see assets/README.md.
add_executable(make_scenes make_scenes.cpp)
target_link_libraries(make_scenes PRIVATE ${CGLIB_TINYGLTF_TARGET} glm::glm cglib_warnings)

# grade: the course grader's building blocks (see grade/CMakeLists.txt).
add_subdirectory(grade)

# make_sheet_data: the golden values of the sheet's tests (tests/sheet/data/) from the
# reference solution. Instructors only: it links the exercise file, which must be the
# reference, and the tests' own inputs (tests/sheet/sheet_support.h).
if(CGLIB_BUILD_TESTS)
  add_executable(make_sheet_data make_sheet_data.cpp)
  target_link_libraries(make_sheet_data PRIVATE sheet_support cglib_jobs cglib::exercise cglib_warnings)
endif()
