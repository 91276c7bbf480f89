#include "checks.h"

#include "points.h" // tests/grading/points.h

namespace grade {

std::vector<Check> sheet_checks()
{
    const GradeSettings defaults;
    std::vector<Check> result;
    for (const grading::Check& check : grading::checks()) {
        // The sheet's 2-minute rule: over the limit, the build earns no points at all.
        const bool gate = check.test == defaults.build_time_check;
        result.push_back({ check.test, check.task, check.points, gate });
    }
    return result;
}

} // namespace grade
