// The grader's reports (instructors only): a Markdown table per submission and a summary of
// the batch for people, and CSV for a spreadsheet (the JSON: report_json.h).
#pragma once

#include "grading.h"
#include "similarity.h"

#include <string>
#include <vector>

namespace grade {

std::string markdown_report(const std::vector<SubmissionResult>& results, const SimilarityReport* similarity);

/// One row per submission: file, the six tasks' points, total, sheet_total, passed.
std::string csv_report(const std::vector<SubmissionResult>& results);

} // namespace grade
