# Programs for instructors and maintainers; built with the project, never run by students.

# make_skeleton: the students' exercise file from the reference solution.
add_executable(make_skeleton make_skeleton.cpp)
target_link_libraries(make_skeleton PRIVATE cglib_warnings)
