// find_similar_submissions on a practice sheet (tests/data/similarity): skeleton.cpp with five
// functions to fill in, and submissions:
//   alice  her own solution
//   bob    his own solution; shares only the skeleton with alice
//   carol  alice's file with every name she chose renamed, the helper functions in another
//          order and other comments
//   erin   alice's box blur and its helpers, renamed; her own code for the other tasks
//   dave   an unrelated program, not built on the skeleton
#include "similarity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using grade::SimilarityReport;

namespace {

const fs::path data = fs::path(GRADE_TEST_DATA_DIR) / "similarity";
const fs::path skeleton = data / "skeleton.cpp";

fs::path submission(const std::string& name)
{
    return data / ("submission_" + name + ".cpp");
}

const std::vector<fs::path> everyone
    = { submission("alice"), submission("bob"), submission("carol"), submission("dave"), submission("erin") };

std::string listing(const SimilarityReport& report)
{
    std::ostringstream out;
    out << report.note << "; pairs:";
    for (const auto& pair : report.pairs)
        out << "\n  " << pair.file_a.filename().string() << " consists for " << pair.percent << " % of "
            << pair.file_b.filename().string() << " (" << pair.tokens_a << " and " << pair.tokens_b
            << " tokens of own code)";
    return out.str();
}

// The reported percentage for the pair {a, b}, or -1 when it is not reported.
int reported(const SimilarityReport& report, const std::string& a, const std::string& b)
{
    for (const auto& pair : report.pairs)
        if ((pair.file_a == submission(a) && pair.file_b == submission(b))
            || (pair.file_a == submission(b) && pair.file_b == submission(a)))
            return pair.percent;
    return -1;
}

grade::SimilaritySettings settings_for(const std::string& test)
{
    grade::SimilaritySettings settings;
    settings.work_dir = fs::path(GRADE_TEST_SCRATCH_DIR) / "similarity" / test;
    fs::remove_all(settings.work_dir);
    fs::create_directories(settings.work_dir);
    // Not the default sandbox user, which the sandbox tests running beside may use.
    settings.sandbox.sandbox_uid = settings.sandbox.sandbox_gid = 99950;
    return settings;
}

bool sim_installed()
{
    return !grade::find_program("sim_c++").empty();
}

} // namespace

TEST(Similarity, ReportsTheCopyAndNothingElse)
{
    if (!sim_installed())
        GTEST_SKIP() << "sim_c++ is not installed (Debian package similarity-tester)";
    const SimilarityReport report
        = grade::find_similar_submissions(everyone, skeleton, settings_for("ReportsTheCopyAndNothingElse"));
    std::cout << listing(report) << "\n";
    ASSERT_TRUE(report.checked) << report.note;
    // Renamed variables and reordered helpers do not hide a whole copy.
    EXPECT_GE(reported(report, "alice", "carol"), 90) << listing(report);
    // Erin copied one of five functions: reported, below the whole copy.
    EXPECT_GE(reported(report, "erin", "alice"), 30) << listing(report);
    EXPECT_GE(reported(report, "erin", "carol"), 30) << listing(report);
    EXPECT_LT(reported(report, "erin", "alice"), reported(report, "alice", "carol")) << listing(report);
    // The skeleton alone makes no pair.
    EXPECT_EQ(reported(report, "alice", "bob"), -1) << listing(report);
    EXPECT_EQ(reported(report, "bob", "carol"), -1) << listing(report);
    EXPECT_EQ(reported(report, "bob", "erin"), -1) << listing(report);
    for (const char* other : { "alice", "bob", "carol", "erin" })
        EXPECT_EQ(reported(report, "dave", other), -1) << listing(report);
    EXPECT_EQ(report.pairs.size(), 3u) << listing(report);
}

TEST(Similarity, PairsComeByPercentLargestFirst)
{
    if (!sim_installed())
        GTEST_SKIP() << "sim_c++ is not installed (Debian package similarity-tester)";
    const SimilarityReport report
        = grade::find_similar_submissions(everyone, skeleton, settings_for("PairsComeByPercentLargestFirst"));
    ASSERT_TRUE(report.checked) << report.note;
    ASSERT_GE(report.pairs.size(), 2u) << listing(report);
    for (std::size_t i = 1; i < report.pairs.size(); ++i)
        EXPECT_GE(report.pairs[i - 1].percent, report.pairs[i].percent) << "pair " << i << "; " << listing(report);
}

TEST(Similarity, WithoutTheSkeletonItsCodeMakesPairs)
{
    if (!sim_installed())
        GTEST_SKIP() << "sim_c++ is not installed (Debian package similarity-tester)";
    // What leaving out the skeleton is for: with it counted, alice and bob look alike.
    const SimilarityReport report
        = grade::find_similar_submissions(everyone, {}, settings_for("WithoutTheSkeletonItsCodeMakesPairs"));
    ASSERT_TRUE(report.checked) << report.note;
    EXPECT_GE(reported(report, "alice", "bob"), 50) << listing(report);
}

TEST(Similarity, TheOrderOfTheSubmissionsDoesNotMatter)
{
    if (!sim_installed())
        GTEST_SKIP() << "sim_c++ is not installed (Debian package similarity-tester)";
    const auto settings = settings_for("TheOrderOfTheSubmissionsDoesNotMatter");
    const SimilarityReport forward = grade::find_similar_submissions(everyone, skeleton, settings);
    const std::vector<fs::path> reversed(everyone.rbegin(), everyone.rend());
    const SimilarityReport backward = grade::find_similar_submissions(reversed, skeleton, settings);
    ASSERT_TRUE(forward.checked && backward.checked) << forward.note << " / " << backward.note;
    ASSERT_EQ(forward.pairs.size(), backward.pairs.size()) << listing(forward) << "\nreversed: " << listing(backward);
    for (const auto& pair : forward.pairs) {
        const std::string a = pair.file_a.stem().string().substr(std::string("submission_").size());
        const std::string b = pair.file_b.stem().string().substr(std::string("submission_").size());
        EXPECT_EQ(reported(backward, a, b), pair.percent) << a << " and " << b << "; reversed: " << listing(backward);
    }
}

TEST(Similarity, TwoUntouchedSkeletonsAreNotAPair)
{
    if (!sim_installed())
        GTEST_SKIP() << "sim_c++ is not installed (Debian package similarity-tester)";
    const SimilarityReport report = grade::find_similar_submissions(
        { skeleton, skeleton }, skeleton, settings_for("TwoUntouchedSkeletonsAreNotAPair"));
    ASSERT_TRUE(report.checked) << report.note;
    EXPECT_TRUE(report.pairs.empty()) << listing(report);
}

TEST(Similarity, AMissingTesterIsReportedNotThrown)
{
    grade::SimilaritySettings settings = settings_for("AMissingTesterIsReportedNotThrown");
    settings.sim_program = "/nonexistent/sim_c++";
    const SimilarityReport report = grade::find_similar_submissions(everyone, skeleton, settings);
    EXPECT_FALSE(report.checked);
    EXPECT_EQ(
        report.note, "/nonexistent/sim_c++ is not installed (Debian package similarity-tester): no plagiarism check");
    EXPECT_TRUE(report.pairs.empty());
}

TEST(Similarity, AnUnreadableSubmissionThrowsNamingIt)
{
    if (!sim_installed())
        GTEST_SKIP() << "sim_c++ is not installed (Debian package similarity-tester)";
    const fs::path missing = data / "submission_nobody.cpp";
    try {
        grade::find_similar_submissions(
            { submission("alice"), missing }, skeleton, settings_for("AnUnreadableSubmissionThrowsNamingIt"));
        FAIL() << "no exception for " << missing;
    } catch (const std::runtime_error& error) {
        EXPECT_EQ(std::string(error.what()), missing.string() + ": cannot read the file");
    }
}
