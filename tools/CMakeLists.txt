# make_scenes writes the shipped scenes (assets/scenes/*.glb); see assets/README.md.
add_executable(make_scenes make_scenes.cpp)
target_link_libraries(make_scenes PRIVATE TinyGLTF::TinyGLTF glm::glm cglib_warnings)
