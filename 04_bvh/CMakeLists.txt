# The exercise: the students' file as its own library (so tests and cg share it and a
# grader can swap it with CGLIB_EXERCISE_SOURCE), and the program cg.
add_library(cglib_exercise STATIC ${CGLIB_EXERCISE_SOURCE})
add_library(cglib::exercise ALIAS cglib_exercise)
set_target_properties(cglib_exercise PROPERTIES EXPORT_NAME exercise)
target_link_libraries(cglib_exercise PUBLIC cglib::cglib PRIVATE $<BUILD_INTERFACE:cglib_warnings>)
# cglib's BVH constructor calls the sheet's build_bvh and intersect_recursive, which live in
# the exercise file: the two static libraries need each other, and CMake repeats a cycle of
# static libraries on the link line so that a program using only BVH links. Which exercise
# library closes the cycle is the program's choice: the students' skeleton for the programs
# that set CGLIB_LINK_SKELETON (the tests that must fail on it), the solution for all others.
target_link_libraries(cglib PUBLIC
  "$<BUILD_INTERFACE:$<IF:$<BOOL:$<TARGET_PROPERTY:CGLIB_LINK_SKELETON>>,cglib_exercise_skeleton,cglib_exercise>>"
  "$<INSTALL_INTERFACE:cglib::exercise>")

add_executable(cg main.cpp)
target_link_libraries(cg PRIVATE cglib_exercise cglib_warnings)
if(CGLIB_BUILD_VIEWER)
  target_link_libraries(cg PRIVATE cglib_viewer)
endif()
# The course's instructions run ./cg inside build/.
set_target_properties(cg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The students' file, made from the exercise file by tools/make_skeleton, and built as a
# library of its own: the tests link it to show that they fail on an unsolved exercise.
set(CGLIB_SKELETON_SOURCE "${CMAKE_BINARY_DIR}/skeleton/exercise_04.cpp" CACHE INTERNAL "")
add_custom_command(OUTPUT ${CGLIB_SKELETON_SOURCE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/skeleton
  COMMAND make_skeleton ${CGLIB_EXERCISE_SOURCE} ${CGLIB_SKELETON_SOURCE}
  DEPENDS make_skeleton ${CGLIB_EXERCISE_SOURCE}
  COMMENT "Making the students' skeleton of ${CGLIB_EXERCISE_SOURCE}")
add_library(cglib_exercise_skeleton STATIC EXCLUDE_FROM_ALL ${CGLIB_SKELETON_SOURCE})
target_link_libraries(cglib_exercise_skeleton PUBLIC cglib::cglib)

if(CGLIB_INSTALL)
  install(TARGETS cglib_exercise EXPORT cglibTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(TARGETS cg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
