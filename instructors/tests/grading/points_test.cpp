// Instructors only. The points table (points.h) against the programs it grades: every test
// of each task's sheet program (tests/sheet/) and grading program (grading_TASK, which holds
// the sheet's tests of the task and its Grade suite) is in the table exactly once, with
// that task; the table names no test that does not exist; the points add up to the sheet's;
// and a task's filter selects exactly its tests.
#include "points.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

// The sheet's tests of a task: the sheet's program (all tasks) with the task's suite.
struct Programs {
    std::string sheet_filter; ///< "--gtest_filter=Task1a.*"
    const char* grading;
};

const std::map<std::string, Programs>& programs()
{
    static const std::map<std::string, Programs> all = [] {
        const std::map<std::string, const char*> grading_programs = {
            { "1a", CGLIB_GRADING_PROGRAM_1a },
            { "1b", CGLIB_GRADING_PROGRAM_1b },
            { "1c", CGLIB_GRADING_PROGRAM_1c },
            { "2a", CGLIB_GRADING_PROGRAM_2a },
            { "2b", CGLIB_GRADING_PROGRAM_2b },
            { "bonus", CGLIB_GRADING_PROGRAM_bonus },
        };
        std::map<std::string, Programs> result;
        for (const grading::Task& task : grading::tasks())
            result[task.name]
                = { std::string("--gtest_filter=") + task.sheet_suite + ".*", grading_programs.at(task.name) };
        return result;
    }();
    return all;
}

// The tests a GoogleTest program lists ("Suite.Name"), with `arguments` added.
std::vector<std::string> listed_tests(const std::string& program, const std::string& arguments = "")
{
    const cglib_test::CommandResult result
        = cglib_test::run_command("'" + program + "' --gtest_list_tests " + arguments);
    EXPECT_EQ(result.exit_code, 0) << program << ":\n" << result.output;
    std::vector<std::string> tests;
    std::istringstream lines(result.output);
    std::string line, suite;
    while (std::getline(lines, line)) {
        if (line.empty() || line.rfind("Running main()", 0) == 0)
            continue;
        const std::string name = line.substr(0, line.find_first_of(" #"));
        if (line[0] != ' ')
            suite = name; // "Suite."
        else
            tests.push_back(suite + line.substr(2, line.find_first_of(" #", 2) - 2));
    }
    return tests;
}

} // namespace

TEST(Points, EveryTestOfTheProgramsIsInTheTableOnce)
{
    std::map<std::string, std::string> task_of;
    for (const grading::Check& check : grading::checks())
        EXPECT_TRUE(task_of.emplace(check.test, check.task).second) << check.test << " is in the table twice";
    std::set<std::string> seen;
    for (const auto& [task, program] : programs()) {
        const std::vector<std::string> sheet = listed_tests(CGLIB_SHEET_PROGRAM, "'" + program.sheet_filter + "'");
        const std::vector<std::string> graded = listed_tests(program.grading);
        EXPECT_FALSE(sheet.empty()) << CGLIB_SHEET_PROGRAM << " lists no tests of task " << task;
        const std::set<std::string> in_grading(graded.begin(), graded.end());
        for (const std::string& test : sheet)
            EXPECT_TRUE(in_grading.count(test))
                << test << " of " << CGLIB_SHEET_PROGRAM << " is not in " << program.grading;
        for (const std::string& test : graded) {
            seen.insert(test);
            const auto found = task_of.find(test);
            if (found == task_of.end())
                ADD_FAILURE() << test << " (" << program.grading << ") is not in the points table (points.cpp)";
            else
                EXPECT_EQ(found->second, task)
                    << test << " is run for task " << task << " but counts for task " << found->second;
        }
    }
    for (const grading::Check& check : grading::checks())
        EXPECT_TRUE(seen.count(check.test)) << check.test << " is in the points table, but no program has it";
}

TEST(Points, AddUpToTheSheetsPointsPerTask)
{
    double total = 0.0;
    for (const grading::Task& task : grading::tasks()) {
        EXPECT_NEAR(grading::points_of(task.name), task.points, 1e-9) << "task " << task.name;
        total += task.points;
        for (const grading::Check& check : grading::checks_of(task.name))
            EXPECT_GT(check.points, 0.0) << check.test << " counts nothing";
    }
    EXPECT_EQ(total, 28.0) << "the sheet: 1a 4, 1b 2, 1c 2, 2a 6, 2b 6, bonus 8";
    for (const grading::Check& check : grading::checks()) {
        bool known = false;
        for (const grading::Task& task : grading::tasks())
            known = known || task.name == std::string(check.task);
        EXPECT_TRUE(known) << check.test << " counts for the unknown task " << check.task;
    }
}

TEST(Points, EveryCheckSaysWhatItTests)
{
    // One sentence for the students' feedback: not empty, a full stop at its end, and
    // nothing of the grader's folders or suites.
    for (const grading::Check& check : grading::checks()) {
        ASSERT_NE(check.what, nullptr) << check.test << " has no description (what) in points.cpp";
        const std::string what = check.what;
        EXPECT_GT(what.size(), 20u) << check.test << ": the description \"" << what << "\" says too little";
        EXPECT_TRUE(!what.empty() && what.back() == '.')
            << check.test << ": the description \"" << what << "\" is not a sentence";
        EXPECT_EQ(what.find("instructors"), std::string::npos) << check.test << ": " << what;
        for (const grading::Task& task : grading::tasks())
            EXPECT_EQ(what.find(task.grading_suite), std::string::npos) << check.test << ": " << what;
    }
}

TEST(Points, SuitesNameTheirTask)
{
    for (const grading::Task& task : grading::tasks())
        for (const grading::Check& check : grading::checks_of(task.name)) {
            const std::string suite = std::string(check.test).substr(0, std::string(check.test).find('.'));
            EXPECT_TRUE(suite == task.sheet_suite || suite == task.grading_suite)
                << check.test << " counts for task " << task.name << ", whose suites are " << task.sheet_suite
                << " and " << task.grading_suite;
        }
}

TEST(Points, FilterSelectsExactlyTheTasksTests)
{
    for (const auto& [task, program] : programs()) {
        std::vector<std::string> expected;
        for (const grading::Check& check : grading::checks_of(task))
            expected.push_back(check.test);
        std::vector<std::string> selected
            = listed_tests(program.grading, "'--gtest_filter=" + grading::gtest_filter(task) + "'");
        std::sort(expected.begin(), expected.end());
        std::sort(selected.begin(), selected.end());
        EXPECT_EQ(selected, expected) << "task " << task;
    }
    EXPECT_THROW(grading::gtest_filter("3"), std::invalid_argument);
}
