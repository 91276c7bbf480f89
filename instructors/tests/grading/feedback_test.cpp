// Instructors only. The feedback to students (grader/feedback.h) on results made here by
// hand, as grade_submission makes them: a submission that does not compile, one that
// crashes in 2b, one whose 2a hangs, and one that loses two checks of 1b. Each document must
// name every lost check with its points, the points table's sentence of what it tests and
// what was expected and found, say what an abnormal end means, give the right totals and
// whether it passes, and tell nothing of the grader's folders. The files: one per student,
// named by the id or the file's stem, never two students in one file.
#include "feedback.h"
#include "gtest_output.h"
#include "points.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string number(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

// A submission that earns every point, as grade_submission reports it.
grade::SubmissionResult full_marks(const std::string& file)
{
    grade::SubmissionResult result;
    result.file = file;
    result.compiled = true;
    result.work_folder = "/srv/course/instructors/grade-work/" + file;
    result.isolation = "bubblewrap sandbox";
    result.build_seconds = 0.25;
    for (const grading::Task& task : grading::tasks()) {
        grade::TaskResult t;
        t.task = task.name;
        t.points = t.max = task.points;
        result.tasks.push_back(t);
        result.total += task.points;
    }
    result.sheet_total = result.total;
    result.passed = true;
    return result;
}

grade::TaskResult& task(grade::SubmissionResult& result, const std::string& id)
{
    for (grade::TaskResult& t : result.tasks)
        if (t.task == id)
            return t;
    throw std::logic_error("no task " + id);
}

// `test` fails with `reason`, as run_task records it.
void lose(grade::SubmissionResult& result, const std::string& test, const std::string& reason)
{
    for (const grading::Check& check : grading::checks())
        if (test == check.test) {
            grade::TaskResult& t = task(result, check.task);
            t.lost.push_back({ test, check.points, false, reason });
            t.points -= check.points;
            result.total -= check.points;
            result.sheet_total -= check.points;
            const std::string finding = "task " + t.task + ": " + test + " (-" + number(check.points) + "): " + reason;
            result.findings.push_back(finding);
            return;
        }
    throw std::logic_error(test + " is not in the points table");
}

// The run of `id` ended abnormally in its first test: every check lost, the task 0.
void end_abnormally(grade::SubmissionResult& result, const std::string& id, const std::string& abnormal, bool crash)
{
    grade::TaskResult& t = task(result, id);
    result.findings.push_back("task " + id + ": " + abnormal);
    for (const grading::Check& check : grading::checks_of(id)) {
        t.lost.push_back({ check.test, check.points, false, abnormal });
        result.findings.push_back("task " + id + ": " + check.test + " (-" + number(check.points) + "): " + abnormal);
    }
    result.total -= t.points;
    t.points = 0.0;
    t.abnormal = abnormal;
    t.crashed = crash;
    result.sheet_total = crash ? 0.0 : result.total;
    if (crash)
        result.findings.push_back("the submission crashes (the sheet's rule: 0 points)");
    result.passed = result.sheet_total >= grade::pass_share * 20.0;
}

const char* what_of(const std::string& test)
{
    for (const grading::Check& check : grading::checks())
        if (test == check.test)
            return check.what;
    return "";
}

// Every lost check of `result` appears in `text` with its name, points and `what`.
void expect_every_lost_check(const std::string& text, const grade::SubmissionResult& result)
{
    for (const grade::TaskResult& t : result.tasks)
        for (const grade::LostCheck& lost : t.lost) {
            const std::string entry = "- **" + lost.test + "** (" + number(lost.points) + " point";
            const size_t at = text.find(entry);
            ASSERT_NE(at, std::string::npos) << lost.test << " is missing:\n" << text;
            const size_t next = text.find("\n- **", at + 1);
            const std::string item = text.substr(at, next == std::string::npos ? std::string::npos : next - at);
            EXPECT_NE(item.find(what_of(lost.test)), std::string::npos) << lost.test << ": no what:\n" << item;
            EXPECT_NE(item.find("Expected and found: "), std::string::npos) << lost.test << ":\n" << item;
        }
}

void expect_contains(const std::string& text, const std::string& part)
{
    EXPECT_NE(text.find(part), std::string::npos) << "missing \"" << part << "\" in:\n" << text;
}

void expect_nothing_of_the_grader(const std::string& text, const grade::SubmissionResult& result)
{
    EXPECT_EQ(text.find("instructors"), std::string::npos) << text;
    EXPECT_EQ(text.find(result.work_folder), std::string::npos) << text;
    EXPECT_EQ(text.find("SOLUTION"), std::string::npos) << text;
}

std::string read(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

} // namespace

TEST(Feedback, CompileErrorGivesZeroInPlainWords)
{
    grade::SubmissionResult result = full_marks("/uploads/mueller/exercise_04.cpp");
    result.compiled = false;
    result.build_seconds = -1.0;
    result.compile_error = "does not compile: exercise_04.cpp:57:5: error: 'kernel_sum' was not declared in this scope";
    result.findings = { result.compile_error + " (the sheet's rule: 0 points)" };
    for (grade::TaskResult& t : result.tasks)
        t.points = 0.0;
    result.total = result.sheet_total = 0.0;
    result.passed = false;
    const std::string text = grade::student_feedback(result);
    expect_contains(text, "# Exercise sheet 4: feedback on `exercise_04.cpp`");
    expect_contains(text, "**0 points by the sheet's rules: not passed.**");
    expect_contains(text, "**Your file did not compile**");
    expect_contains(text, "gets 0 points");
    expect_contains(text, result.compile_error);
    expect_contains(text, "| 2a BVH build (Object Median Split) | 0 | 6 |");
    expect_contains(text, "| **total** | **0** | 20 + 8 bonus |");
    EXPECT_EQ(text.find("Well done"), std::string::npos) << text;
    EXPECT_EQ(text.find("/uploads/"), std::string::npos) << "only the file's name:\n" << text;
    expect_nothing_of_the_grader(text, result);
}

TEST(Feedback, CrashCostsTheSubmissionAndIsExplained)
{
    grade::SubmissionResult result = full_marks("crash.cpp");
    const std::string abnormal
        = "crashed: AddressSanitizer found a stack-overflow in Task2b.FindsTheNearestHitOfEveryRay";
    end_abnormally(result, "2b", abnormal, true);
    ASSERT_EQ(result.total, 22.0);
    const std::string text = grade::student_feedback(result);
    expect_contains(text, "**0 points by the sheet's rules: not passed.**");
    expect_contains(text, "**Your submission crashed**");
    expect_contains(text, "add up to 22, but by the sheet's rules it gets 0");
    expect_contains(text, "### 2b BVH traversal (intersect_recursive): 0 of 6");
    expect_contains(text, "found a stack-overflow: the stack ran out, in a recursion that does not end");
    expect_contains(text, "It happened in the test Task2b.FindsTheNearestHitOfEveryRay.");
    expect_contains(text, abnormal);
    expect_contains(text, "a crash costs the whole submission");
    expect_contains(text, "| **total** | **22** | 20 + 8 bonus |");
    expect_contains(text, "| **by the sheet's rules** | **0** | not passed |");
    expect_every_lost_check(text, result);
    // A further check is marked as such; the sheet's tests are not.
    expect_contains(text, "- **Grade2b.NearerChildFirst** (1 point; a further check when grading");
    expect_contains(text, "- **Task2b.FindsOnlyHitsWithinTheRayInterval** (0.5 points)\n");
    expect_nothing_of_the_grader(text, result);
}

TEST(Feedback, HangCostsItsTaskOnly)
{
    grade::SubmissionResult result = full_marks("hang.cpp");
    const std::string abnormal = "killed after 180 s wall time in Task2a.NodeBoxIsTheSmallestPaddedBoxOfItsTriangles";
    end_abnormally(result, "2a", abnormal, false);
    const std::string text = grade::student_feedback(result);
    expect_contains(text, "**22 points by the sheet's rules: passed.**");
    expect_contains(text, "The tests of this task were stopped after 180 s; an endless loop?");
    expect_contains(text, abnormal);
    expect_contains(text, "### 2a BVH build (Object Median Split): 0 of 6");
    expect_contains(text, "not judged, the run of this task ended before");
    EXPECT_EQ(text.find("Your submission crashed"), std::string::npos) << text;
    EXPECT_EQ(text.find("costs the whole submission"), std::string::npos) << text;
    expect_every_lost_check(text, result);
    EXPECT_EQ(grading::checks_of("2a").size(), 16u);
    for (const grading::Check& check : grading::checks_of("2a"))
        expect_contains(text, std::string("- **") + check.test + "**");
    expect_nothing_of_the_grader(text, result);
}

TEST(Feedback, TwoLostChecksOf1bSayWhatTheyTestAndWhatWasFound)
{
    grade::SubmissionResult result = full_marks("/uploads/schmidt/abgabe.cpp");
    lose(result, "Task1b.MatchesTheReferenceOutputs",
        "asymmetric3 kernel (3x3), ZERO: pixel (6, 0) channel g is 0.13812...");
    lose(result, "Grade1b.AsymmetricKernelIsAppliedAsDocumented",
        "11x7 image, asymmetric 3x3 kernel, ZERO: pixel (0, 0) channel r is 0.25, expected 0.5");
    ASSERT_EQ(task(result, "1b").points, 1.375);
    const std::string text = grade::student_feedback(result);
    expect_contains(text, "feedback on `abgabe.cpp`");
    expect_contains(text, "**27.375 points by the sheet's rules: passed.**");
    expect_contains(text, "| 1b 2D filter (Image::filter) | 1.375 | 2 |");
    expect_contains(text, "| **total** | **27.375** | 20 + 8 bonus |");
    expect_contains(text, "### 1b 2D filter (Image::filter): 1.375 of 2");
    expect_contains(text, "- **Task1b.MatchesTheReferenceOutputs** (0.5 points)\n");
    expect_contains(text, "- **Grade1b.AsymmetricKernelIsAppliedAsDocumented** (0.125 points; a further check");
    expect_every_lost_check(text, result);
    expect_contains(text, "`asymmetric3 kernel (3x3), ZERO: pixel (6, 0) channel g is 0.13812...`");
    expect_contains(text, "`11x7 image, asymmetric 3x3 kernel, ZERO: pixel (0, 0) channel r is 0.25, expected 0.5`");
    EXPECT_EQ(text.find("### 1a"), std::string::npos) << "only tasks that lost points:\n" << text;
    expect_contains(text, "took 0.25 s (the sheet allows 2 minutes)");
    expect_nothing_of_the_grader(text, result);
}

TEST(Feedback, FullMarksSayNoCheckFailed)
{
    const grade::SubmissionResult result = full_marks("good.cpp");
    const std::string text = grade::student_feedback(result);
    expect_contains(text, "**28 points by the sheet's rules: passed.**");
    expect_contains(text, "No check failed.");
    EXPECT_EQ(text.find("## Where points were lost"), std::string::npos) << text;
}

TEST(Feedback, GateSaysTheTaskEarnsNothing)
{
    grade::SubmissionResult result = full_marks("slow.cpp");
    lose(result, "Grade2a.BuildsTheHallInTime",
        "hall.glb (262020 triangles): the median build took longer than the limit of 120 s");
    grade::TaskResult& t = task(result, "2a");
    t.lost.back().gate = true;
    result.total -= t.points;
    result.sheet_total -= t.points;
    t.points = 0.0;
    const std::string text = grade::student_feedback(result);
    expect_contains(text, "when it fails, the task earns no points (0 of 6)");
    expect_contains(text, "`hall.glb (262020 triangles): the median build took longer than the limit of 120 s`");
    expect_contains(text, "**22 points by the sheet's rules: passed.**");
}

TEST(Feedback, ReasonsInPlainWords)
{
    EXPECT_EQ(grade::readable_reason("C++ exception with description \"task 1b: Image::filter is not implemented yet\" "
                                     "thrown in the test body."),
        "your code threw an exception: task 1b: Image::filter is not implemented yet");
    EXPECT_EQ(grade::readable_reason("Expected: (double(tested)) <= (double(nearer) + allowance), actual: 168445 vs "
                                     "79400.5"),
        "expected at most 79400.5, found 168445");
    EXPECT_EQ(grade::readable_reason("sphere 12x24: the leaf node 3 holds 9 triangles, more than 8"),
        "sphere 12x24: the leaf node 3 holds 9 triangles, more than 8");
}

// GoogleTest's failure messages as it prints them, read as the reports show them.
TEST(FailureReason, AnAssertionsMessageAfterTheTestsContext)
{
    EXPECT_EQ(
        grade::failure_reason("sheet_test.cpp:12: Failure\nValue of: check(bvh)\n  Actual: false (the leaf node 3 "
                              "holds 9 triangles, more than 8)\nExpected: true\nsphere 12x24\n"),
        "sphere 12x24: the leaf node 3 holds 9 triangles, more than 8");
    EXPECT_EQ(grade::failure_reason("a.cpp:3: Failure\nValue of: image_matches(what(kernel, mode), image.filter(kernel."
                                    "weights, kernel.size, mode), expected, tolerance)\n  Actual: false (ZERO: pixel "
                                    "(6, 0) channel g is 0.138, expected 0.198)\nExpected: true\n"),
        "ZERO: pixel (6, 0) channel g is 0.138, expected 0.198");
}

TEST(FailureReason, APlainConditionGivesItsExpression)
{
    EXPECT_EQ(
        grade::failure_reason("a.cpp:3: Failure\nValue of: result.empty()\n  Actual: false\nExpected: true\nZERO\n"),
        "ZERO: result.empty() is false, expected true");
}

TEST(FailureReason, AComparisonWithWordsOfItsOwnGivesTheWordsAlone)
{
    // The values may be measurements: the same file must get the same report.
    EXPECT_EQ(grade::failure_reason("a.cpp:3: Failure\nExpected: (seconds) <= (limit), actual: 131.5 vs 120\nhall.glb: "
                                    "the median build took longer than the limit of 120 s\n"),
        "hall.glb: the median build took longer than the limit of 120 s");
    EXPECT_EQ(grade::failure_reason("a.cpp:3: Failure\nExpected: (tested) <= (nearer), actual: 168445 vs 79400\n"),
        "Expected: (tested) <= (nearer), actual: 168445 vs 79400");
}

TEST(FailureReason, EqualityAndNearnessInWords)
{
    EXPECT_EQ(
        grade::failure_reason("a.cpp:3: Failure\nExpected equality of these values:\n  first_range\n    Which is: "
                              "2\n  nearer_range\n    Which is: 0\n"),
        "first_range is 2, nearer_range is 0");
    EXPECT_EQ(
        grade::failure_reason("a.cpp:3: Failure\nThe difference between k[i] and sheet[i] is 0.032, which exceeds "
                              "0.0005, where\nk[i] evaluates to 0.242,\nsheet[i] evaluates to 0.274, and\n0.0005 "
                              "evaluates to 0.0005.\nweight 0 is 0.242, the sheet's 0.274\n"),
        "weight 0 is 0.242, the sheet's 0.274");
    EXPECT_EQ(
        grade::failure_reason("a.cpp:3: Failure\nExpected equality of these values:\n  k\n    Which is: { 0, nan, 0 "
                              "}\n  (std::vector<float> { 0, 1, 0 })\n    Which is: { 0, 1, 0 }\nsize 3, sigma "
                              "1e-30\n"),
        "size 3, sigma 1e-30: k is { 0, nan, 0 }, (std::vector<float> { 0, 1, 0 }) is { 0, 1, 0 }");
    EXPECT_EQ(grade::failure_reason("a.cpp:3: Failure\nFailed\nhall.glb: the build threw: out of memory\n"),
        "hall.glb: the build threw: out of memory");
}

TEST(Feedback, AbnormalEndsInPlainWords)
{
    EXPECT_EQ(grade::explain_abnormal("crashed: AddressSanitizer found a heap-buffer-overflow in Task1b.X"),
        "AddressSanitizer, which checks every memory access in the graded build, found a heap-buffer-overflow: "
        "reading or writing outside an array on the heap (an index out of range of a std::vector?). It happened in "
        "the test Task1b.X.");
    EXPECT_NE(grade::explain_abnormal("crashed: AddressSanitizer found a attempting in Task1b.X").find("double-free"),
        std::string::npos);
    EXPECT_NE(
        grade::explain_abnormal("crashed: AddressSanitizer found a heap-use-after-free in Grade2a.Y").find("push_back"),
        std::string::npos);
    EXPECT_NE(
        grade::explain_abnormal("crashed (SIGSEGV) in Task2b.Z").find("invalid memory access"), std::string::npos);
    EXPECT_NE(grade::explain_abnormal("crashed (SIGFPE)").find("division by zero"), std::string::npos);
    EXPECT_EQ(grade::explain_abnormal("exceeded the CPU time limit of 180 s"),
        "The tests of this task used more than 180 s of computing time and were stopped; an endless loop, or a far "
        "too slow algorithm?");
    EXPECT_NE(grade::explain_abnormal("ran out of memory (limit 4 GiB)").find("4 GiB"), std::string::npos);
    EXPECT_NE(grade::explain_abnormal("ended early (exited with status 3)").find("exit()"), std::string::npos);
    EXPECT_NE(grade::explain_abnormal("could not start: no bwrap").find("not of your code"), std::string::npos);
    EXPECT_NE(grade::explain_abnormal("something new").find("something new"), std::string::npos);
}

TEST(Feedback, OneFilePerStudentNamedByIdOrStem)
{
    const std::filesystem::path dir = cglib_test::scratch_dir() / "feedback";
    std::vector<grade::SubmissionResult> results
        = { full_marks("/uploads/a/exercise_04.cpp"), full_marks("/uploads/b/exercise_04.cpp"), full_marks("c.cpp") };
    lose(results[1], "Task1b.EmptyImageGivesEmptyResult", "ZERO: result.empty() is false, expected true");
    grade::write_feedback(results, dir, { "s1001", "s/10 02", "" });
    EXPECT_EQ(read(dir / "s1001.md"), grade::student_feedback(results[0]));
    EXPECT_EQ(read(dir / "s_10_02.md"), grade::student_feedback(results[1]));
    EXPECT_EQ(read(dir / "c.md"), grade::student_feedback(results[2]));
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++files;
        EXPECT_EQ(entry.path().extension(), ".md") << entry.path() << ": a temporary file left behind";
    }
    EXPECT_EQ(files, 3);
    // Again: the earlier files are replaced.
    lose(results[0], "Task1a.IsSymmetricAboutTheCentre", "weights 0 and 2 differ");
    grade::write_feedback(results, dir, { "s1001", "s/10 02", "" });
    EXPECT_EQ(read(dir / "s1001.md"), grade::student_feedback(results[0]));
}

TEST(Feedback, TwoStudentsNeverShareAFile)
{
    const std::filesystem::path dir = cglib_test::scratch_dir() / "feedback";
    const std::vector<grade::SubmissionResult> results
        = { full_marks("/uploads/a/exercise_04.cpp"), full_marks("/uploads/b/exercise_04.cpp") };
    try {
        grade::write_feedback(results, dir); // both stems are exercise_04
        ADD_FAILURE() << "two submissions written to one file";
    } catch (const std::runtime_error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("/uploads/a/exercise_04.cpp"), std::string::npos) << message;
        EXPECT_NE(message.find("/uploads/b/exercise_04.cpp"), std::string::npos) << message;
        EXPECT_NE(message.find("exercise_04.md"), std::string::npos) << message;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "exercise_04.md")) << "nothing is written";
    EXPECT_THROW(grade::write_feedback(results, dir, { "x", "x" }), std::runtime_error);
    EXPECT_THROW(grade::write_feedback(results, dir, { "only one" }), std::invalid_argument);
    EXPECT_NO_THROW(grade::write_feedback(results, dir, { "s1", "s2" }));
    EXPECT_TRUE(std::filesystem::exists(dir / "s1.md"));
    EXPECT_TRUE(std::filesystem::exists(dir / "s2.md"));
}
