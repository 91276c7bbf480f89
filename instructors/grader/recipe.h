// How the grader compiles and links a submission (instructors only): the compiler, its
// flags, and per task the objects of the sheet's and the grading tests, as this build made
// them. CMake writes the recipe when it generates the build (grader/CMakeLists.txt).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace grade {

struct Recipe {
    std::string compiler;
    std::vector<std::string> compile_flags; ///< for the submission: standard, optimisation, includes, defines
    std::vector<std::string> objects; ///< the tests of every task, and their main
    std::vector<std::string> link_items; ///< libraries and flags after the objects
    std::vector<std::string> hidden; ///< folders a submission must not see (the reference)
    std::vector<std::string> readable; ///< folders its tests read (the source and build trees)
    std::string skeleton; ///< the students' skeleton, for the plagiarism check
};

/// Reads a recipe: one item a line, "KEY VALUE" with KEY compiler, compile_flag, object,
/// link, hidden, readable or skeleton. Throws std::runtime_error naming the file if it cannot be read
/// or lacks the compiler or the objects.
Recipe read_recipe(const std::string& path);

} // namespace grade
