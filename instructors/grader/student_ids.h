// Student ids (instructors only): found in each submission's path, for the gradebook file and
// the feedback files named after the students.
#pragma once

#include <string>
#include <vector>

namespace grade {

/// The default --id-pattern: the folder's name when the file is called exercise_04.cpp (as
/// a platform's download of all submissions names them, one folder per student), else the
/// file's name without .cpp.
extern const char* const default_id_pattern;

/// The student ids of `files` by `pattern` (ECMAScript regex searched in each path as
/// given; the id is the first capture group that matched, else the whole match). Throws
/// std::runtime_error naming the file when a path does not match, the id is empty, or
/// two files give the same id, and naming the pattern when it is not a regex.
std::vector<std::string> student_ids(const std::vector<std::string>& files, const std::string& pattern);

} // namespace grade
