// The grader's reports (instructors only): a Markdown table per submission and a summary of
// the batch for people, JSON and CSV for a course platform. The JSON is a stable interface
// (README.md, "Grading").
#pragma once

#include "grading.h"
#include "similarity.h"

#include <string>
#include <vector>

namespace grade {

std::string markdown_report(const std::vector<SubmissionResult>& results, const SimilarityReport* similarity);

/// {"submissions": [{"file", "points": {"1a", "1b", "1c", "2a", "2b", "bonus"}, "total",
/// "sheet_total", "passed", "findings": [...]}, ...]} and, when checked, "similar_pairs".
std::string json_report(const std::vector<SubmissionResult>& results, const SimilarityReport* similarity);

/// One row per submission: file, the six tasks' points, total, sheet_total, passed.
std::string csv_report(const std::vector<SubmissionResult>& results);

} // namespace grade
