# Programs that make the shipped assets. They use only the framework, never the exercise file.
add_executable(make_mystery make_mystery.cpp)
target_link_libraries(make_mystery PRIVATE cglib::cglib cglib_warnings)
