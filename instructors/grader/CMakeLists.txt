# Parts of the grader: sandboxed runs of students' programs, the plagiarism check with its
# side-by-side pages, and the feedback to students (with the points table's descriptions of
# the checks). They use neither cglib nor the exercise file.
add_library(cglib_grade_support STATIC sandboxed_run.cpp sandbox_monitor.cpp similarity.cpp similarity_html.cpp
                                       gtest_output.cpp feedback.cpp atomic_write.cpp)
target_include_directories(cglib_grade_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cglib_grade_support PRIVATE grading_points cglib_warnings)

# The grader: `grade SUBMISSION.cpp...` compiles each submission alone and
# links it with the objects of the sheet's and the grading tests (tests/sheet/,
# instructors/tests/grading/), as this build made them, by the recipe written below.
if(CGLIB_BUILD_TESTS)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(grade grade_main.cpp grading.cpp recipe.cpp report.cpp report_json.cpp checks.cpp
                       batch.cpp content_hash.cpp student_ids.cpp gradescope.cpp)
  target_link_libraries(grade PRIVATE cglib_grade_support grading_points CLI11::CLI11 nlohmann_json::nlohmann_json
                        cglib_warnings)
  set(recipe "${CMAKE_CURRENT_BINARY_DIR}/grade_recipe.txt")
  target_compile_definitions(grade PRIVATE CGLIB_GRADE_RECIPE="${recipe}"
                             CGLIB_GRADE_WORK_DIR="${CMAKE_BINARY_DIR}/grade-work"
                             CGLIB_GRADE_CACHE_DIR="${CMAKE_BINARY_DIR}/grade-cache"
                             CGLIB_GRADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Beside cg: build/release/grade.
  set_target_properties(grade PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  # The programs the recipe links must exist before the grader runs.
  foreach(task 1a 1b 1c 2a 2b bonus)
    add_dependencies(grade grading_${task})
  endforeach()

  if(NOT CGLIB_IMAGE_IO_MODULE)
    message(STATUS "grade: image files are linked into cglib here (CGLIB_IMAGE_IO_MODULE off); "
                   "the grader's link line then also needs OpenImageIO, which it does not name")
  endif()
  # The submission is compiled as the exercise library is (the same compiler, standard,
  # optimisation, include folders and definitions) and linked with every task's test
  # objects and the static libraries they use, in dependency order.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
  separate_arguments(flags UNIX_COMMAND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}")
  list(JOIN flags "\ncompile_flag " flags_lines)
  separate_arguments(link_flags UNIX_COMMAND "${CMAKE_EXE_LINKER_FLAGS}")
  list(JOIN link_flags "\nlink " link_flag_lines)
  set(include_dirs "$<TARGET_PROPERTY:cglib,INTERFACE_INCLUDE_DIRECTORIES>")
  set(definitions "$<TARGET_PROPERTY:cglib,INTERFACE_COMPILE_DEFINITIONS>")
  set(objects "")
  foreach(task 1a 1b 1c 2a 2b bonus)
    set(sheet_task task${task})
    if(task STREQUAL "bonus")
      set(sheet_task bonus)
    endif()
    string(APPEND objects "object $<JOIN:$<TARGET_OBJECTS:sheet_${sheet_task}_objects>,\nobject >\n")
    string(APPEND objects "object $<JOIN:$<TARGET_OBJECTS:grading_${task}_objects>,\nobject >\n")
  endforeach()
  # The scene loader's library: Debian's is a shared library, vcpkg's the header alone
  # (compiled into the static cglib_tinygltf).
  get_target_property(tinygltf_type ${CGLIB_TINYGLTF_TARGET} TYPE)
  set(tinygltf "")
  if(NOT tinygltf_type STREQUAL "INTERFACE_LIBRARY")
    set(tinygltf "link $<TARGET_LINKER_FILE:${CGLIB_TINYGLTF_TARGET}>\n")
  endif()
  file(GENERATE OUTPUT "${recipe}" CONTENT
"compiler ${CMAKE_CXX_COMPILER}
compile_flag -std=c++17
compile_flag ${flags_lines}
compile_flag -I$<JOIN:${include_dirs},\ncompile_flag -I>
$<$<BOOL:${definitions}>:compile_flag -D$<JOIN:${definitions},\ncompile_flag -D>\n>${objects}link $<TARGET_FILE:sheet_support>
link $<TARGET_FILE:cglib_methods>
link $<TARGET_FILE:cglib_jobs>
link $<TARGET_FILE:cglib_rt>
link $<TARGET_FILE:cglib_core>
${tinygltf}link $<TARGET_LINKER_FILE:GTest::gtest_main>
link $<TARGET_LINKER_FILE:GTest::gtest>
link -pthread
link -l${CMAKE_DL_LIBS}
link ${link_flag_lines}
readable ${PROJECT_SOURCE_DIR}
readable ${CMAKE_BINARY_DIR}
hidden ${PROJECT_SOURCE_DIR}/04_bvh
hidden ${CMAKE_BINARY_DIR}/04_bvh
hidden ${PROJECT_SOURCE_DIR}/instructors
skeleton ${CGLIB_SKELETON_SOURCE}
")
endif()
