// The grader's reports (instructors only): a Markdown table per submission and a summary of
// the batch for people, CSV for a spreadsheet and for a gradebook import (the JSON:
// report_json.h).
#pragma once

#include "grading.h"
#include "similarity.h"

#include <string>
#include <vector>

namespace grade {

std::string markdown_report(const std::vector<SubmissionResult>& results, const SimilarityReport* similarity);

/// One row per submission: file, the six tasks' points, total, sheet_total, passed.
std::string csv_report(const std::vector<SubmissionResult>& results);

/// student_id,1a,1b,1c,2a,2b,bonus,total,passed: the points by the sheet's rules (a file
/// that does not compile or crashes has 0 in every task), passed as 1 or 0.
std::string lms_csv(const std::vector<SubmissionResult>& results, const std::vector<std::string>& ids);

} // namespace grade
