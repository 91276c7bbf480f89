# Parts of the grader: sandboxed runs of students' programs and the plagiarism check.
# They use neither cglib nor the exercise file.
add_library(cglib_grade_support STATIC sandboxed_run.cpp similarity.cpp)
target_include_directories(cglib_grade_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cglib_grade_support PRIVATE cglib_warnings)
