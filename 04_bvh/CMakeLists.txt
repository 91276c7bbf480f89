# The exercise: the students' file as its own library (so tests and cg share it and a
# grader can swap it with CGLIB_EXERCISE_SOURCE), and the program cg.
add_library(cglib_exercise STATIC ${CGLIB_EXERCISE_SOURCE})
add_library(cglib::exercise ALIAS cglib_exercise)
target_link_libraries(cglib_exercise PUBLIC cglib::cglib PRIVATE $<BUILD_INTERFACE:cglib_warnings>)
# cglib's BVH constructor calls the sheet's build_bvh and intersect_recursive, which live in
# the exercise file: the two static libraries need each other, and CMake repeats a cycle of
# static libraries on the link line so that a program using only BVH links.
target_link_libraries(cglib PUBLIC $<BUILD_INTERFACE:cglib_exercise>)

add_executable(cg main.cpp)
target_link_libraries(cg PRIVATE cglib_exercise cglib_warnings)
if(CGLIB_BUILD_VIEWER)
  target_link_libraries(cg PRIVATE cglib_viewer)
endif()
# The course's instructions run ./cg inside build/.
set_target_properties(cg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(CGLIB_INSTALL)
  install(TARGETS cglib_exercise EXPORT cglibTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(TARGETS cg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
