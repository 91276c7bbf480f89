# The exercise: the students' file as its own library (so that tests and cg share it and a
# grader can swap it with CGLIB_EXERCISE_SOURCE), and the program cg. Dependencies run one
# way: the exercise uses cglib; cg links the job layer, the viewer and one exercise library.
add_library(cglib_exercise STATIC ${CGLIB_EXERCISE_SOURCE})
add_library(cglib::exercise ALIAS cglib_exercise)
set_target_properties(cglib_exercise PROPERTIES EXPORT_NAME exercise)
target_link_libraries(cglib_exercise PUBLIC cglib::cglib PRIVATE $<BUILD_INTERFACE:cglib_warnings>)

add_executable(cg main.cpp console_report.cpp)
target_link_libraries(cg PRIVATE CLI11::CLI11 cglib_warnings)
if(CGLIB_BUILD_VIEWER)
  target_link_libraries(cg PRIVATE cglib_viewer)
endif()
# The exercise after the job layer and the viewer on the link line: it defines what they call.
target_link_libraries(cg PRIVATE cglib_jobs cglib_exercise)
# The course's instructions run ./cg inside build/.
set_target_properties(cg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The students' file, made from the exercise file by tools/make_skeleton, and built as a
# library of its own: the tests link it to show that they fail on an unsolved exercise.
# Instructors only: in the students' package the exercise file is the skeleton.
if(CGLIB_INSTRUCTOR_EDITION)
set(CGLIB_SKELETON_SOURCE "${CMAKE_BINARY_DIR}/skeleton/exercise_04.cpp" CACHE INTERNAL "")
add_custom_command(OUTPUT ${CGLIB_SKELETON_SOURCE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/skeleton
  COMMAND make_skeleton ${CGLIB_EXERCISE_SOURCE} ${CGLIB_SKELETON_SOURCE}
  DEPENDS make_skeleton ${CGLIB_EXERCISE_SOURCE}
  COMMENT "Making the students' skeleton of ${CGLIB_EXERCISE_SOURCE}")
add_library(cglib_exercise_skeleton STATIC EXCLUDE_FROM_ALL ${CGLIB_SKELETON_SOURCE})
target_link_libraries(cglib_exercise_skeleton PUBLIC cglib::cglib)
endif()

if(CGLIB_INSTALL)
  install(TARGETS cglib_exercise EXPORT cglibTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(TARGETS cg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
