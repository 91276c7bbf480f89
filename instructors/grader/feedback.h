// Feedback for students (instructors only): one Markdown document per submission, written
// for the student who handed it in: the points per task, the total and whether it passes by
// the sheet's rules, and for every lost check what it tests (the points table's `what`),
// what was expected and what the submission gave, and what an abnormal end of a run means.
// It says nothing of the reference solution.
#pragma once

#include "grading.h"

#include <filesystem>
#include <string>
#include <vector>

namespace grade {

/// The Markdown document for the student of `result`.
std::string student_feedback(const SubmissionResult& result);

/// A failure reason (LostCheck::reason, see failure_reason in gtest_output.h) in a
/// student's words where GoogleTest's are left: "expected at most Y, found X" for a
/// comparison, the text of an exception.
std::string readable_reason(const std::string& reason);

/// What an abnormal end of a task's run (TaskResult::abnormal) means for the student, in
/// plain words: "the tests of this task were stopped after 180 s; an endless loop?".
std::string explain_abnormal(const std::string& abnormal);

/// The file name of each result's feedback: "ID.md", with ids[i] as the id where it is given
/// and not empty, else the stem of the submission's file. Characters other than letters,
/// digits and ". _ - + @" become '_', so that every file lands in the folder. Throws
/// std::invalid_argument when `ids` is neither empty nor as long as `results`, and
/// std::runtime_error naming both submissions when two of them would share a file.
std::vector<std::string> feedback_file_names(
    const std::vector<SubmissionResult>& results, const std::vector<std::string>& ids = {});

/// Writes student_feedback of every result into `dir` (created if missing), named by
/// feedback_file_names; each file is written to a temporary file and renamed, so that a
/// reader never sees half a file. A file of an earlier run with the same name is replaced.
/// Nothing is written when two submissions would share a file. Throws std::runtime_error
/// when a file cannot be written.
void write_feedback(const std::vector<SubmissionResult>& results, const std::filesystem::path& dir,
    const std::vector<std::string>& ids = {});

} // namespace grade
