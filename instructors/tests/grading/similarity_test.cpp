// Instructors only. The plagiarism check across years (grader/similarity.h) and its pages
// (grader/similarity_html.h) on real solutions of this sheet. The archive holds
// correct_stack_style.cpp as last year's submission (twice: one student's file in two
// years' folders) and the reference as published. This year's batch holds
//   disguised.cpp     last year's file with its helpers and locals renamed and laid out
//                     anew by clang-format-14 in GNU style
//   correct_minimal_style.cpp, correct_float_style.cpp
//                     two solutions written independently of it and of each other
//   skeleton.cpp      the skeleton as handed out, unchanged
// The disguise is made here, from the committed files, so that it follows them.
#include "similarity.h"
#include "similarity_html.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using grade::SimilarityReport;

namespace {

const fs::path submissions_dir = CGLIB_SUBMISSIONS_DIR;
const fs::path reference = CGLIB_REFERENCE_SOURCE;
const fs::path skeleton = CGLIB_SKELETON_SOURCE;
const fs::path scratch = fs::path(CGLIB_SIMILARITY_SCRATCH_DIR) / "similarity_across_years";

// The default threshold of the check, which the expectations are set against.
const int threshold = grade::SimilaritySettings().threshold_percent;
// Any two solutions of the sheet share its idioms: the unit impulse for sigma 0, loops over
// pixels with an accumulator, the DFT's early return for an empty image. sim finds them as
// short runs of a few lines each, and they add up to a share that stays at least this far
// below the threshold between independent solutions and last year's file ...
constexpr int honest_margin = 5;
// ... except against the reference, the file that solves each task the most plainly:
// correct_float_style.cpp opens the 2D kernel, the filter loops and the DFT as the reference
// does and comes closer, below the threshold but with less room. What tells such a pair
// from a copy is the length of the runs: an honest pair's longest run is a few lines, less
// than this fraction of the file's own code; a copy's longest run is most of it.
constexpr double idiom_fraction = 0.1;
// A renamed and reformatted copy loses little: sim compares tokens, not names or layout.
constexpr int disguised_at_least = 90;

std::string read_text(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in)
        throw std::runtime_error(path.string() + ": cannot read the file");
    return text.str();
}

void write_text(const fs::path& path, const std::string& text)
{
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out)
        throw std::runtime_error(path.string() + ": cannot write the file");
}

// What a student hiding a copy renames: the helper functions and the locals, whole words
// only (the sheet's names and the framework's stay, or the file would not compile).
const std::vector<std::pair<std::string, std::string>> renames = {
    { "gaussian", "bell_curve" },
    { "normalised", "to_unit_sum" },
    { "wrapped", "wrap_coordinate" },
    { "box_of_range", "bounds_of_triangles" },
    { "dft_strided", "transform_line" },
    { "dft_2d", "transform_grid" },
    { "half", "radius" },
    { "tmp", "horizontal" },
    { "stack", "pending" },
    { "found", "hit_any" },
    { "twiddle", "roots" },
    { "acc", "sum" },
    { "limit", "t_far" },
};

std::string renamed(std::string text)
{
    for (const auto& [from, to] : renames)
        text = std::regex_replace(text, std::regex("\\b" + from + "\\b"), to);
    return text;
}

// `file` laid out anew in another style (GNU: two-space indents, braces on their own lines,
// a space before each parenthesis, shorter lines); empty with `why` set when clang-format-14
// cannot run.
std::string reformatted(const fs::path& file, std::string* why)
{
    const std::string program = grade::find_program("clang-format-14");
    if (program.empty()) {
        *why = "clang-format-14 is missing (Debian package clang-format-14), which makes the disguised copy";
        return {};
    }
    const std::string command
        = program + " --style='{BasedOnStyle: GNU, ColumnLimit: 70}' '" + file.string() + "' 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) {
        *why = "cannot start " + command;
        return {};
    }
    std::string output;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
        output.append(buffer, n);
    if (pclose(pipe) != 0) {
        *why = command + " failed: " + output;
        return {};
    }
    return output;
}

// The folders and files of the comparison, made once for each test in a folder of its own:
// ctest runs the tests as processes side by side.
struct Inputs {
    fs::path root;
    fs::path archive_dir = root / "archive";
    fs::path last_year = archive_dir / "2023" / "correct_stack_style.cpp";
    fs::path year_before = archive_dir / "2022" / "correct_stack_style.cpp";
    fs::path published = archive_dir / "reference" / "exercise_04.cpp";
    fs::path batch_dir = root / "batch";
    fs::path disguised = batch_dir / "disguised.cpp";
    fs::path minimal = batch_dir / "correct_minimal_style.cpp";
    fs::path float_style = batch_dir / "correct_float_style.cpp";
    fs::path untouched = batch_dir / "skeleton.cpp";
    std::vector<fs::path> batch = { disguised, minimal, float_style, untouched };
    std::vector<fs::path> honest = { minimal, float_style };
    std::string error;

    explicit Inputs(const fs::path& folder)
        : root(folder)
    {
        fs::remove_all(root);
        const std::string stack_style = read_text(submissions_dir / "correct_stack_style.cpp");
        write_text(last_year, stack_style);
        write_text(year_before, stack_style);
        write_text(published, read_text(reference));
        write_text(batch_dir / "renamed.txt", renamed(stack_style));
        write_text(disguised, reformatted(batch_dir / "renamed.txt", &error));
        fs::remove(batch_dir / "renamed.txt");
        write_text(minimal, read_text(submissions_dir / "correct_minimal_style.cpp"));
        write_text(float_style, read_text(submissions_dir / "correct_float_style.cpp"));
        write_text(untouched, read_text(skeleton));
    }
};

// The inputs of the test that runs.
const Inputs& inputs()
{
    static std::map<std::string, std::unique_ptr<Inputs>> made;
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::unique_ptr<Inputs>& in = made[test];
    if (!in)
        in = std::make_unique<Inputs>(scratch / test);
    return *in;
}

grade::SimilaritySettings settings_for(int threshold_percent)
{
    grade::SimilaritySettings settings;
    settings.threshold_percent = threshold_percent;
    settings.work_dir = inputs().root / "work" / ("threshold_" + std::to_string(threshold_percent));
    fs::remove_all(settings.work_dir);
    fs::create_directories(settings.work_dir);
    // Neither the default sandbox user nor the one of tests/similarity_test.cpp, which may
    // run beside this one.
    settings.sandbox.sandbox_uid = settings.sandbox.sandbox_gid = 99951;
    return settings;
}

// Every test needs sim: without it the check reports nothing, which must not pass as "no
// copies".
::testing::AssertionResult sim_installed()
{
    if (grade::find_program("sim_c++").empty())
        return ::testing::AssertionFailure() << "sim_c++ is missing: install the Debian package similarity-tester";
    return ::testing::AssertionSuccess();
}

// The comparison of the batch with the archive at the given threshold.
SimilarityReport compare(int threshold_percent = threshold)
{
    return grade::find_similar_submissions(
        inputs().batch, skeleton, settings_for(threshold_percent), grade::archive_files(inputs().archive_dir));
}

std::size_t longest_run(const grade::SimilarPair& pair)
{
    std::size_t longest = 0;
    for (const grade::SharedRun& run : pair.runs)
        longest = std::max(longest, run.tokens);
    return longest;
}

std::string listing(const SimilarityReport& report)
{
    std::ostringstream out;
    out << report.note << "; pairs:";
    for (const auto& pair : report.pairs)
        out << "\n  " << pair.file_a.string() << " consists for " << pair.percent << " % of " << pair.file_b.string()
            << (pair.archived ? " (archived)" : "") << " (" << pair.tokens_a << " and " << pair.tokens_b
            << " tokens of own code, " << pair.runs.size() << " runs, the longest " << longest_run(pair) << " tokens)";
    return out.str();
}

// The reported percentage for the pair {a, b}, or -1 when it is not reported.
int reported(const SimilarityReport& report, const fs::path& a, const fs::path& b)
{
    for (const auto& pair : report.pairs)
        if ((pair.file_a == a && pair.file_b == b) || (pair.file_a == b && pair.file_b == a))
            return pair.percent;
    return -1;
}

const grade::SimilarPair* find_pair(const SimilarityReport& report, const fs::path& a, const fs::path& b)
{
    for (const auto& pair : report.pairs)
        if (pair.file_a == a && pair.file_b == b)
            return &pair;
    return nullptr;
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

// Whether `code` (escaped) is on a page's line that a run highlights, in the column whose
// heading names `file`.
bool highlighted(const std::string& html, const fs::path& file, const std::string& code)
{
    const std::size_t column = html.find("<h2>" + file.string() + "</h2>");
    if (column == std::string::npos)
        return false;
    const std::size_t end = html.find("<div class=\"column\">", column);
    const std::size_t at = html.find(code, column);
    if (at == std::string::npos || at > end)
        return false;
    const std::string highlighted_line = "<div class=\"l r";
    const std::size_t line = html.rfind("<div class=\"l", at);
    return line != std::string::npos && html.compare(line, highlighted_line.size(), highlighted_line) == 0;
}

} // namespace

TEST(SimilarityAcrossYears, TheDisguiseIsReal)
{
    ASSERT_TRUE(inputs().error.empty()) << inputs().error;
    const std::string original = read_text(inputs().last_year), disguised = read_text(inputs().disguised);
    for (const auto& [from, to] : renames) {
        EXPECT_TRUE(contains(original, from)) << from << " is not in " << inputs().last_year;
        EXPECT_FALSE(std::regex_search(disguised, std::regex("\\b" + from + "\\b")))
            << from << " is still in " << inputs().disguised;
    }
    // Another layout: hardly a line of code is as it was.
    std::istringstream lines(disguised);
    std::string line;
    std::size_t kept = 0, code = 0;
    while (std::getline(lines, line)) {
        if (line.empty() || line.rfind("//", 0) == 0 || line.rfind("#", 0) == 0)
            continue;
        ++code;
        kept += contains(original, "\n" + line + "\n");
    }
    EXPECT_LT(kept * 4, code) << kept << " of " << code << " lines of " << inputs().disguised << " are as in "
                              << inputs().last_year;
}

TEST(SimilarityAcrossYears, LastYearsFileDisguisedIsReported)
{
    ASSERT_TRUE(sim_installed());
    ASSERT_TRUE(inputs().error.empty()) << inputs().error;
    const SimilarityReport report = compare();
    std::cout << listing(report) << "\n";
    ASSERT_TRUE(report.checked) << report.note;
    for (const fs::path& archived : { inputs().last_year, inputs().year_before }) {
        const grade::SimilarPair* pair = find_pair(report, inputs().disguised, archived);
        ASSERT_NE(pair, nullptr) << inputs().disguised << " against " << archived << " is not reported; "
                                 << listing(report);
        EXPECT_TRUE(pair->archived) << listing(report);
        EXPECT_GE(pair->percent, disguised_at_least) << listing(report);
        EXPECT_FALSE(pair->runs.empty()) << listing(report);
    }
}

TEST(SimilarityAcrossYears, HonestSolutionsStayBelowTheThreshold)
{
    ASSERT_TRUE(sim_installed());
    // Every percentage, not only the reported ones: the margin is checked, not just the
    // threshold.
    const SimilarityReport all = compare(1);
    std::cout << listing(all) << "\n";
    ASSERT_TRUE(all.checked) << all.note;
    const std::vector<fs::path> others
        = { inputs().disguised, inputs().last_year, inputs().year_before, inputs().minimal, inputs().float_style };
    for (const fs::path& honest : inputs().honest) {
        for (const fs::path& other : others) {
            if (other != honest) {
                EXPECT_LT(reported(all, honest, other), threshold - honest_margin)
                    << honest << " and " << other << "; " << listing(all);
            }
        }
        EXPECT_LT(reported(all, honest, inputs().published), threshold)
            << honest << " and " << inputs().published << "; " << listing(all);
    }
    // Last year's file itself (the disguised copy) is an independent solution beside the
    // reference.
    for (const auto& pair : all.pairs) {
        const bool copied = pair.file_a == inputs().disguised
            && (pair.file_b == inputs().last_year || pair.file_b == inputs().year_before);
        const double longest = double(longest_run(pair)) / double(std::max<std::size_t>(pair.tokens_a, 1));
        if (copied) {
            EXPECT_GT(longest, 0.5) << pair.file_a << " and " << pair.file_b << "; " << listing(all);
        } else {
            EXPECT_LT(longest, idiom_fraction)
                << pair.file_a << " and " << pair.file_b << " share a long run; " << listing(all);
        }
    }
    // At the default threshold only the disguised copy makes pairs.
    const SimilarityReport report = compare();
    ASSERT_TRUE(report.checked) << report.note;
    for (const auto& pair : report.pairs)
        EXPECT_EQ(pair.file_a, inputs().disguised) << listing(report);
}

TEST(SimilarityAcrossYears, TheSkeletonAloneScoresBelowTheThreshold)
{
    ASSERT_TRUE(sim_installed());
    const SimilarityReport all = compare(1);
    ASSERT_TRUE(all.checked) << all.note;
    for (const auto& pair : all.pairs)
        if (pair.file_a == inputs().untouched || pair.file_b == inputs().untouched) {
            EXPECT_LT(pair.percent, threshold) << listing(all);
        }
}

TEST(SimilarityAcrossYears, ArchivedFilesAreNotComparedWithEachOther)
{
    ASSERT_TRUE(sim_installed());
    // The two archived copies of last year's file would be a pair of 100 %.
    const SimilarityReport all = compare(1);
    ASSERT_TRUE(all.checked) << all.note;
    for (const auto& pair : all.pairs) {
        EXPECT_NE(std::find(inputs().batch.begin(), inputs().batch.end(), pair.file_a), inputs().batch.end())
            << pair.file_a << " is not of the batch; " << listing(all);
        const bool in_batch
            = std::find(inputs().batch.begin(), inputs().batch.end(), pair.file_b) != inputs().batch.end();
        EXPECT_EQ(pair.archived, !in_batch) << pair.file_b << "; " << listing(all);
    }
}

TEST(SimilarityAcrossYears, ASubmissionThatIsInTheArchiveIsNotComparedWithItself)
{
    ASSERT_TRUE(sim_installed());
    // Last year's file graded again, from the archive folder itself.
    const SimilarityReport report = grade::find_similar_submissions({ inputs().last_year, inputs().minimal }, skeleton,
        settings_for(threshold), grade::archive_files(inputs().archive_dir));
    ASSERT_TRUE(report.checked) << report.note;
    EXPECT_EQ(reported(report, inputs().last_year, inputs().last_year), -1) << listing(report);
    const grade::SimilarPair* pair = find_pair(report, inputs().last_year, inputs().year_before);
    ASSERT_NE(pair, nullptr) << listing(report);
    EXPECT_TRUE(pair->archived) << listing(report);
    EXPECT_EQ(pair->percent, 100) << listing(report);
    EXPECT_EQ(report.pairs.size(), 1u) << listing(report);
}

TEST(SimilarityAcrossYears, TheArchiveIsEveryCppFileUnderTheFolder)
{
    write_text(inputs().archive_dir / "2023" / "notes.txt", "not a submission\n");
    const std::vector<fs::path> files = grade::archive_files(inputs().archive_dir);
    fs::remove(inputs().archive_dir / "2023" / "notes.txt");
    EXPECT_EQ(files, (std::vector<fs::path> { inputs().year_before, inputs().last_year, inputs().published }));
    try {
        grade::archive_files(inputs().root / "no_archive");
        FAIL() << "no exception for " << inputs().root / "no_archive";
    } catch (const std::runtime_error& error) {
        EXPECT_EQ(
            std::string(error.what()), (inputs().root / "no_archive").string() + ": the archive folder does not exist");
    }
}

TEST(SimilarityAcrossYears, ThePageOfThePairShowsTheSharedPassages)
{
    ASSERT_TRUE(sim_installed());
    ASSERT_TRUE(inputs().error.empty()) << inputs().error;
    const SimilarityReport report = compare();
    ASSERT_TRUE(report.checked) << report.note;
    const fs::path folder = inputs().root / "pages";
    // A page of an earlier run with more pairs must not stay behind.
    write_text(folder / "pair_999.html", "stale");
    const std::vector<fs::path> pages = grade::write_similarity_pages(report, folder);
    ASSERT_EQ(pages.size(), report.pairs.size()) << listing(report);
    EXPECT_FALSE(fs::exists(folder / "pair_999.html"));

    const auto found = std::find_if(report.pairs.begin(), report.pairs.end(), [](const grade::SimilarPair& pair) {
        return pair.file_a == inputs().disguised && pair.file_b == inputs().last_year;
    });
    ASSERT_NE(found, report.pairs.end()) << listing(report);
    const grade::SimilarPair& pair = *found;
    const fs::path page = pages[static_cast<std::size_t>(found - report.pairs.begin())];
    ASSERT_TRUE(fs::is_regular_file(page)) << page << " for " << pair.file_a << " and " << pair.file_b;
    const std::string html = read_text(page);
    EXPECT_TRUE(contains(html, pair.file_a.string())) << page << " does not name " << pair.file_a;
    EXPECT_TRUE(contains(html, pair.file_b.string())) << page << " does not name " << pair.file_b;
    EXPECT_TRUE(contains(html, std::to_string(pair.percent) + " %")) << page;
    EXPECT_TRUE(contains(html, "from the archive")) << page;
    // Each run highlighted on both sides and linked to the other.
    for (std::size_t k = 1; k <= pair.runs.size(); ++k) {
        const std::string n = std::to_string(k);
        EXPECT_TRUE(contains(html, "id=\"a" + n + "\" href=\"#b" + n + "\"")) << "run " << n << " in " << page;
        EXPECT_TRUE(contains(html, "id=\"b" + n + "\" href=\"#a" + n + "\"")) << "run " << n << " in " << page;
    }
    EXPECT_TRUE(contains(html, "<div class=\"l r0")) << page;
    // A passage both files share, as the reader sees it: the stack of the traversal, escaped,
    // on a highlighted line of each side (renamed in the copy).
    EXPECT_TRUE(highlighted(html, pair.file_b, "std::vector&lt;std::pair&lt;int, float&gt;&gt; stack;")) << page;
    EXPECT_TRUE(highlighted(html, pair.file_a, "std::pair&lt;int, float&gt; &gt; pending;")) << page;
    EXPECT_FALSE(contains(html, "std::vector<std::pair")) << page << " is not escaped";
    EXPECT_FALSE(contains(html, "<script")) << page;

    const std::string index = read_text(folder / "index.html");
    EXPECT_TRUE(contains(index, "href=\"" + page.filename().string() + "\"")) << folder / "index.html";
    EXPECT_TRUE(contains(index, std::to_string(pair.percent) + " %")) << folder / "index.html";
    EXPECT_TRUE(contains(index, pair.file_a.string())) << folder / "index.html";
}
