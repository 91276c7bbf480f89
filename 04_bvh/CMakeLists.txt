# The exercise: the students' file as its own library (so that tests and cg share it and a
# submission can take its place with CGLIB_EXERCISE_SOURCE), and the program cg. Dependencies run one
# way: the exercise uses cglib; cg links the job layer, the viewer and one exercise library.
add_library(cglib_exercise STATIC ${CGLIB_EXERCISE_SOURCE})
add_library(cglib::exercise ALIAS cglib_exercise)
set_target_properties(cglib_exercise PROPERTIES EXPORT_NAME exercise)
target_link_libraries(cglib_exercise PUBLIC cglib::cglib PRIVATE $<BUILD_INTERFACE:cglib_warnings>)

add_executable(cg main.cpp console_report.cpp option_table.cpp)
target_link_libraries(cg PRIVATE CLI11::CLI11 cglib_warnings)
if(CGLIB_BUILD_VIEWER)
  target_link_libraries(cg PRIVATE cglib_viewer)
endif()
# The exercise after the job layer and the viewer on the link line: it defines what they call.
target_link_libraries(cg PRIVATE cglib_jobs cglib_exercise)
# The course's instructions run ./cg inside build/.
set_target_properties(cg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(CGLIB_INSTALL)
  install(TARGETS cglib_exercise EXPORT cglibTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(TARGETS cg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
