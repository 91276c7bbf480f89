// Instructors only, not shipped. The points table of sheet 4: every test of the sheet's
// programs (tests/sheet/) and of the grading checks (tests/grading/) with its task and its
// share of the task's points. tests/grading/points_test.cpp checks it against the programs:
// each of their tests listed exactly once, and the points of each task adding up to the
// sheet's.
#pragma once

#include <string>
#include <vector>

namespace grading {

/// A task of the sheet: its name as the table uses it ("1a", ..., "bonus"), its points on
/// the sheet, the ctest label of its sheet tests and the suites of its tests.
struct Task {
    const char* name;
    double points;
    const char* label;
    const char* sheet_suite; ///< "Task1a": tests/sheet/task1a_test.cpp
    const char* grading_suite; ///< "Grade1a": tests/grading/grade_1a_test.cpp
};

/// The sheet's tasks: 1a 4, 1b 2, 1c 2, 2a 6, 2b 6, bonus 8 points.
const std::vector<Task>& tasks();

/// One test ("Suite.Name", as GoogleTest names it), its task and its points, and what it
/// tests in one sentence a student understands (English, with the sheet's German terms),
/// for the feedback to students: what must hold, never how the reference does it.
struct Check {
    const char* test;
    const char* task;
    double points;
    const char* what;
};

/// Every test of the sheet's and the grading programs, task by task.
const std::vector<Check>& checks();

/// The tests of `task`.
std::vector<Check> checks_of(const std::string& task);
/// The points of `task`'s tests, added up.
double points_of(const std::string& task);
/// A --gtest_filter value that selects exactly `task`'s tests: their names joined by ':'.
/// Throws std::invalid_argument for a task that is not the sheet's.
std::string gtest_filter(const std::string& task);

} // namespace grading
