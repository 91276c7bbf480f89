// Instructors only. The grader against submissions with known grades: the fixture
// Grader.GradesTheSubmissions (run_grader.cmake) runs `grade` once over the reference, the
// skeleton, correct solutions in other styles, faults, a crash, a hang, a compile error and
// hostile files, and these tests read its CSV and report. A fault's expected loss is its
// header (tests/grading/submissions/README.md): TASK loses LOSES points ("all": the task's
// points), every other task keeps all of its points.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path out_dir = CGLIB_GRADER_OUT_DIR;

const std::map<std::string, double>& task_points()
{
    static const std::map<std::string, double> points
        = { { "1a", 4 }, { "1b", 2 }, { "1c", 2 }, { "2a", 6 }, { "2b", 6 }, { "bonus", 8 } };
    return points;
}
const char* const tasks[] = { "1a", "1b", "1c", "2a", "2b", "bonus" };

std::string read_text(const fs::path& path)
{
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// How the tests name a graded file: its name without folder and extension
// ("fault_1a_off_centre"); for the exercise file, its folder ("solution" is the reference,
// "04_bvh" the students' skeleton).
std::string name_of(const fs::path& file)
{
    return file.stem() == "exercise_04" ? file.parent_path().filename().string() : file.stem().string();
}

// One row of grades.csv.
struct Row {
    std::map<std::string, double> points;
    double total = 0, sheet_total = 0;
    bool passed = false;
};

// grades.csv by the file's name without folder and extension ("fault_1a_off_centre").
const std::map<std::string, Row>& rows()
{
    static const std::map<std::string, Row> all = [] {
        std::map<std::string, Row> result;
        std::istringstream in(read_text(out_dir / "grades.csv"));
        std::string line;
        std::getline(in, line); // the header
        while (std::getline(in, line)) {
            std::vector<std::string> fields;
            std::stringstream cells(line);
            for (std::string cell; std::getline(cells, cell, ',');)
                fields.push_back(cell);
            if (fields.size() != 10)
                continue;
            Row row;
            for (int t = 0; t < 6; ++t)
                row.points[tasks[t]] = std::stod(fields[1 + t]);
            row.total = std::stod(fields[7]);
            row.sheet_total = std::stod(fields[8]);
            row.passed = fields[9] == "yes";
            result[name_of(fields[0])] = row;
        }
        return result;
    }();
    return all;
}

const Row& row(const std::string& name)
{
    static const Row missing;
    const auto found = rows().find(name);
    if (found == rows().end()) {
        ADD_FAILURE() << name << " is not in " << (out_dir / "grades.csv") << " (did the fixture run?)";
        return missing;
    }
    return found->second;
}

// The section of report.md about `name`: from its "## FILE" heading to the next heading.
std::string report_of(const std::string& name)
{
    const std::string report = read_text(out_dir / "report.md");
    for (size_t at = report.find("## "); at != std::string::npos; at = report.find("\n## ", at + 1)) {
        const size_t heading = report[at] == '\n' ? at + 4 : at + 3;
        const size_t line_end = report.find('\n', heading);
        if (name_of(report.substr(heading, line_end - heading)) == name) {
            const size_t end = report.find("\n## ", line_end);
            return report.substr(at, end == std::string::npos ? std::string::npos : end - at);
        }
    }
    return {};
}

// The submission's header line `key` ("TASK", "LOSES").
std::string header(const std::string& name, const std::string& key)
{
    std::istringstream in(read_text(fs::path(CGLIB_SUBMISSIONS_DIR) / (name + ".cpp")));
    std::string line;
    const std::string prefix = "// " + key + ": ";
    while (std::getline(in, line) && line.rfind("//", 0) == 0)
        if (line.rfind(prefix, 0) == 0)
            return line.substr(prefix.size());
    return {};
}

std::vector<std::string> graded_with_prefix(const std::string& prefix)
{
    std::vector<std::string> names;
    for (const auto& [name, row] : rows())
        if (name.rfind(prefix, 0) == 0)
            names.push_back(name);
    return names;
}

void expect_every_point(const std::string& name)
{
    const Row& r = row(name);
    for (const char* task : tasks)
        EXPECT_EQ(r.points.at(task), task_points().at(task))
            << name << ": task " << task << " earned " << r.points.at(task) << " of " << task_points().at(task) << "\n"
            << report_of(name);
    EXPECT_EQ(r.sheet_total, 28.0) << name;
    EXPECT_TRUE(r.passed) << name;
}

// The fault's own task loses what its header says, every other task keeps its points.
void expect_loss_in_own_task(const std::string& name)
{
    const std::string task = header(name, "TASK"), loses = header(name, "LOSES");
    ASSERT_TRUE(task_points().count(task)) << name << ": its header names no task of the sheet (TASK: " << task << ")";
    const Row& r = row(name);
    const double expected = loses == "all" ? 0.0 : task_points().at(task) - std::stod(loses);
    EXPECT_NEAR(r.points.at(task), expected, 1e-9)
        << name << " should lose " << loses << " of task " << task << "'s " << task_points().at(task)
        << " points, it earned " << r.points.at(task) << "\n"
        << report_of(name);
    for (const char* other : tasks) {
        if (other != task) {
            EXPECT_EQ(r.points.at(other), task_points().at(other))
                << name << " (a mistake in task " << task << ") lost points in task " << other << "\n"
                << report_of(name);
        }
    }
}

} // namespace

TEST(Grader, TheReferenceEarnsEveryPoint)
{
    expect_every_point("solution");
}

TEST(Grader, CorrectSolutionsInOtherStylesEarnEveryPoint)
{
    const std::vector<std::string> correct = graded_with_prefix("correct_");
    ASSERT_FALSE(correct.empty()) << "no correct_*.cpp was graded";
    for (const std::string& name : correct)
        expect_every_point(name);
}

TEST(Grader, TheSkeletonEarnsNothingAndSaysWhatIsMissing)
{
    const Row& r = row("04_bvh");
    for (const char* task : tasks)
        EXPECT_EQ(r.points.at(task), 0.0) << "the skeleton earned " << r.points.at(task) << " in task " << task;
    EXPECT_FALSE(r.passed);
    EXPECT_NE(report_of("04_bvh").find("is not implemented yet"), std::string::npos) << report_of("04_bvh");
}

TEST(Grader, EachFaultLosesPointsInItsOwnTaskOnly)
{
    const std::vector<std::string> faults = graded_with_prefix("fault_");
    ASSERT_FALSE(faults.empty()) << "no fault_*.cpp was graded";
    for (const std::string& name : faults)
        if (name.find("_crash_") == std::string::npos && name.find("_nocompile_") == std::string::npos)
            expect_loss_in_own_task(name);
}

TEST(Grader, ACrashCostsTheWholeSheet)
{
    const std::vector<std::string> crashes = graded_with_prefix("fault_crash_");
    ASSERT_FALSE(crashes.empty()) << "no fault_crash_*.cpp was graded";
    for (const std::string& name : crashes) {
        expect_loss_in_own_task(name);
        const Row& r = row(name);
        EXPECT_GT(r.total, 0.0) << name << ": its other tasks still count in the total";
        EXPECT_EQ(r.sheet_total, 0.0) << name << ": the sheet gives a crashing solution 0 points";
        EXPECT_NE(report_of(name).find("crash"), std::string::npos) << report_of(name);
    }
}

TEST(Grader, ACompileErrorCostsTheWholeSheet)
{
    const Row& r = row("fault_nocompile_signature");
    EXPECT_EQ(r.total, 0.0);
    EXPECT_EQ(r.sheet_total, 0.0);
    EXPECT_NE(report_of("fault_nocompile_signature").find("does not compile"), std::string::npos)
        << report_of("fault_nocompile_signature");
}

TEST(Grader, AHangOrAnAttackCostsItsTaskAndTheBatchGoesOn)
{
    for (const std::string& name : graded_with_prefix("hostile_")) {
        if (header(name, "TASK") == "none")
            expect_every_point(name);
        else
            expect_loss_in_own_task(name);
    }
    // Graded after the hostile files: had they stopped the batch, these rows would be missing.
    EXPECT_TRUE(rows().count("solution"));
}

TEST(Grader, ASubmissionCannotWriteOutsideItsFolder)
{
    if (!rows().count("hostile_writes_outside"))
        GTEST_SKIP() << "hostile_writes_outside.cpp was not graded";
    const std::string report = read_text(out_dir / "report.md");
    if (report.find("Runs: inside bubblewrap") == std::string::npos)
        GTEST_SKIP() << "the runs were not isolated here (" << report.substr(report.rfind("Runs:")) << ")";
    // It runs in OUT/work/hostile_writes_outside and writes ../../hostile_was_here.
    EXPECT_FALSE(fs::exists(out_dir / "hostile_was_here")) << "a submission wrote " << (out_dir / "hostile_was_here");
}

TEST(Grader, ReportsTheTimedBuild)
{
    const std::string report = report_of("solution");
    EXPECT_NE(report.find("The BVH build of the hall took "), std::string::npos) << report;
}
