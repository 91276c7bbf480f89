// The grader's JSON (instructors only): the report of a batch, which a course platform
// reads and `grade --merge` joins, and the record of one submission in the cache. The JSON
// holds no timings and no paths of the grader's own, so that the same files give the same
// JSON however they were graded: in one process, with several jobs, or in slices on a
// cluster. The form is documented in README.md, "Grading".
#pragma once

#include "grading.h"
#include "similarity.h"

#include <filesystem>
#include <string>
#include <vector>

namespace grade {

/// {"submissions": [{"file", "points": {"1a": ..., "bonus": ...}, "total", "sheet_total",
/// "passed", "compiled", "compile_error", "findings": [...], "tasks": [{"task", "points",
/// "max", "crashed", "abnormal", "lost": [{"test", "points", "gate", "reason"}]}]}, ...]}
/// and, when checked, "similar_pairs".
std::string json_report(const std::vector<SubmissionResult>& results, const SimilarityReport* similarity);

/// The submissions of a report that json_report wrote. Throws std::runtime_error naming
/// the file and the problem when it cannot be read or is not such a report.
std::vector<SubmissionResult> read_json_report(const std::filesystem::path& file);

/// One submission's result as the cache keeps it: its JSON without the file's name, with
/// the timed build's seconds and the isolation note, which the Markdown report shows.
std::string cache_record(const SubmissionResult& result);
/// The result a cache record holds, for the submission `file`. Throws std::runtime_error
/// when the record is not one that cache_record wrote.
SubmissionResult read_cache_record(const std::string& record, const std::string& file);

} // namespace grade
