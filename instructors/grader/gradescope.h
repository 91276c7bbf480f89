// Gradescope (instructors only): the autograder's package, and the results.json of one
// submission in Gradescope's form.
#pragma once

#include "grading.h"

#include <filesystem>
#include <string>
#include <vector>

namespace grade {

/// {"score", "output", "tests": [{"name", "score", "max_score", "output"}, ...]}: one test
/// per check of `checks`, scored by the sheet's rules (a task that crashed or ran out of
/// time scores 0 in each of its checks; so does every check when the file does not compile
/// or crashes); the tests' scores add up to "score", the sheet's total.
std::string gradescope_results(const SubmissionResult& result, const std::vector<Check>& checks);

/// Writes dir/autograder.zip: Gradescope's setup.sh and run_autograder (from gradescope/
/// in the grader's sources) and the tree at `source_dir`'s git HEAD as cglib/, which
/// setup.sh builds. Throws std::runtime_error when git cannot make the archive.
void write_gradescope_autograder(const std::filesystem::path& dir, const std::filesystem::path& source_dir);

} // namespace grade
