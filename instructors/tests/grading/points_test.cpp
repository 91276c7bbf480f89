// Instructors only. The points table (points.h) against the programs it grades: every test
// of each task's sheet program (tests/sheet/) and grading program (grading_TASK, which holds
// the sheet's tests of the task and its Grade suite) is in the table exactly once, with
// that task; the table names no test that does not exist; the points add up to the sheet's;
// a task's filter selects exactly its tests; every check says what it tests; and the task
// comments of the reference and the skeleton state the table's points.
#include "points.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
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

namespace {

// What a task comment states: "// Points of task 1a (4 in all), by test of ctest -L task1a
// (Task1a.*): Name 0.25, Name 0.5, ...; further checks when grading (...): 0.5." over
// several comment lines.
struct StatedPoints {
    double total = 0.0;
    std::string label;
    std::vector<std::pair<std::string, double>> tests; ///< "Task1a.Name", points
    double further = 0.0;
};

// The statements of `file`, by suite ("Task1a"); a suite stated twice is a failure.
std::map<std::string, StatedPoints> stated_points(const std::string& file)
{
    std::ifstream in(file);
    EXPECT_TRUE(in) << file << ": cannot read";
    std::vector<std::string> statements;
    std::string line;
    bool inside = false;
    while (std::getline(in, line)) {
        if (line.rfind("// Points of ", 0) == 0) {
            statements.push_back(line.substr(3));
            inside = line.back() != '.';
        } else if (inside && line.rfind("//   ", 0) == 0) {
            statements.back() += " " + line.substr(5);
            inside = line.back() != '.';
        } else {
            inside = false;
        }
    }
    static const std::regex statement(
        R"re(^Points of [^()]* \(([0-9.]+) in all\), by test of ctest -L (\w+) \((\w+)\.\*\): (.*); further checks when grading(?: \(.*\))?: ([0-9.]+)\.$)re");
    static const std::regex entry(R"re(^(\w+) ([0-9.]+)$)re");
    std::map<std::string, StatedPoints> result;
    for (const std::string& text : statements) {
        std::smatch match;
        if (!std::regex_match(text, match, statement)) {
            ADD_FAILURE() << file << ": a points comment not in the form \"Points of task 1a (4 in all), by test of "
                          << "ctest -L task1a (Task1a.*): Name 0.25, ...; further checks when grading (...): 0.5.\": "
                          << text;
            continue;
        }
        StatedPoints stated;
        stated.total = std::stod(match[1].str());
        stated.label = match[2].str();
        stated.further = std::stod(match[5].str());
        const std::string suite = match[3].str();
        std::istringstream entries(match[4].str());
        std::string item;
        while (std::getline(entries, item, ',')) {
            item.erase(0, item.find_first_not_of(' '));
            std::smatch parts;
            if (std::regex_match(item, parts, entry))
                stated.tests.emplace_back(suite + "." + parts[1].str(), std::stod(parts[2].str()));
            else
                ADD_FAILURE() << file << ": the comment of " << suite << " has \"" << item
                              << "\" where a test and its points belong";
        }
        EXPECT_TRUE(result.emplace(suite, stated).second) << file << ": two points comments for " << suite;
    }
    return result;
}

void expect_comments_state_the_table(const std::string& file)
{
    const std::map<std::string, StatedPoints> stated = stated_points(file);
    for (const grading::Task& task : grading::tasks()) {
        const auto found = stated.find(task.sheet_suite);
        if (found == stated.end()) {
            ADD_FAILURE() << file << ": task " << task.name << " has no comment \"Points of task ... ("
                          << task.sheet_suite << ".*)\"";
            continue;
        }
        const StatedPoints& comment = found->second;
        EXPECT_EQ(comment.total, task.points) << file << ": task " << task.name << ": the comment says "
                                              << comment.total << " in all, the sheet " << task.points;
        EXPECT_EQ(comment.label, task.label) << file << ": task " << task.name;
        std::map<std::string, double> in_comment(comment.tests.begin(), comment.tests.end());
        double further = 0.0;
        for (const grading::Check& check : grading::checks_of(task.name)) {
            const std::string test = check.test;
            if (test.rfind(std::string(task.grading_suite) + ".", 0) == 0) {
                further += check.points;
                continue;
            }
            const auto at = in_comment.find(test);
            if (at == in_comment.end()) {
                ADD_FAILURE() << file << ": task " << task.name << ": " << test << " (" << check.points
                              << " in points.cpp) is missing from the comment";
                continue;
            }
            EXPECT_EQ(at->second, check.points)
                << file << ": task " << task.name << ": " << test << ": the comment says " << at->second
                << ", points.cpp " << check.points;
            in_comment.erase(at);
        }
        for (const auto& [test, points] : in_comment)
            ADD_FAILURE() << file << ": task " << task.name << ": the comment names " << test << " (" << points
                          << "), which is not a test of the task in points.cpp";
        EXPECT_EQ(comment.further, further) << file << ": task " << task.name << ": the comment says "
                                            << comment.further << " for the further checks, points.cpp " << further;
    }
}

} // namespace

TEST(Points, TaskCommentsStateThePointsOfTheTable)
{
    expect_comments_state_the_table(CGLIB_REFERENCE_FILE);
    expect_comments_state_the_table(CGLIB_SKELETON_FILE);
}
