// The checks the grader scores (instructors only): every test of the sheet's and the grading
// tests with its task and points, from the table in tests/grading/points.h.
#pragma once

#include "grading.h"

#include <vector>

namespace grade {

/// Every check, in the table's order.
std::vector<Check> sheet_checks();

} // namespace grade
