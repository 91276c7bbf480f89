# Programs that make the shipped assets. They use only the framework, never the exercise file.
add_executable(make_mystery make_mystery.cpp)
target_link_libraries(make_mystery PRIVATE cglib::cglib cglib_warnings)
# make_scenes writes the shipped scenes (assets/scenes/*.glb); see assets/README.md.
add_executable(make_scenes make_scenes.cpp)
target_link_libraries(make_scenes PRIVATE TinyGLTF::TinyGLTF glm::glm cglib_warnings)
