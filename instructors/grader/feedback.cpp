// Feedback for students (see feedback.h).
//
// Sections: words for the findings · the document · the files
#include "feedback.h"

#include "atomic_write.h"

#include "points.h" // tests/grading/points.h

#include <algorithm>
#include <cstdio>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace grade {
namespace fs = std::filesystem;

namespace {

std::string number(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string points_word(double value)
{
    return number(value) + (value == 1.0 ? " point" : " points");
}

bool starts_with(const std::string& text, const std::string& prefix)
{
    return text.compare(0, prefix.size(), prefix) == 0;
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

std::string collapse_spaces(const std::string& text)
{
    std::string out;
    for (const char c : text) {
        const bool space = c == ' ' || c == '\t' || c == '\n' || c == '\r';
        if (space && (out.empty() || out.back() == ' '))
            continue;
        out += space ? ' ' : c;
    }
    while (!out.empty() && out.back() == ' ')
        out.pop_back();
    return out;
}

// Text as a Markdown code span: as many backticks around it as it never has in a row.
std::string code(const std::string& text)
{
    size_t longest = 0, run = 0;
    for (const char c : text) {
        run = c == '`' ? run + 1 : 0;
        longest = std::max(longest, run);
    }
    const std::string ticks(longest + 1, '`');
    const bool pad = !text.empty() && (text.front() == '`' || text.back() == '`');
    return ticks + (pad ? " " : "") + text + (pad ? " " : "") + ticks;
}

// The task's name in the feedback: the sheet's numbering and its terms.
std::string task_title(const std::string& task)
{
    static const std::map<std::string, std::string> titles = {
        { "1a", "1a Gaussian kernels (Gauß-Filterkernel)" },
        { "1b", "1b 2D filter (Image::filter)" },
        { "1c", "1c separable filter (separierbar, Image::filter_separable)" },
        { "2a", "2a BVH build (Object Median Split)" },
        { "2b", "2b BVH traversal (intersect_recursive)" },
        { "bonus", "3 Fourier transform (bonus)" },
    };
    const auto found = titles.find(task);
    return found != titles.end() ? found->second : task;
}

const grading::Check* table_entry(const std::string& test)
{
    for (const grading::Check& check : grading::checks())
        if (test == check.test)
            return &check;
    return nullptr;
}

// Whether `test` is one of the sheet's tests, which students run themselves.
bool is_sheet_test(const std::string& test)
{
    const std::string suite = test.substr(0, test.find('.'));
    for (const grading::Task& task : grading::tasks())
        if (suite == task.sheet_suite)
            return true;
    return false;
}

double practical_points_of_the_table()
{
    double sum = 0.0;
    for (const grading::Task& task : grading::tasks())
        if (std::string(task.name) != "bonus")
            sum += task.points;
    return sum;
}

} // namespace

// =========================================================================================
// Words for the findings
// =========================================================================================

std::string readable_reason(const std::string& reason)
{
    const std::string text = collapse_spaces(reason);
    // An exception: C++ exception with description "..." thrown in the test body.
    static const std::regex exception(R"re(^C\+\+ exception with description "(.*)" thrown in (.*)\.$)re");
    std::smatch match;
    if (std::regex_match(text, match, exception))
        return "your code threw an exception: " + match[1].str();
    // A comparison: "Expected: (A) <= (B), actual: X vs Y CONTEXT".
    static const std::regex comparison(
        R"re(^Expected: \((.*)\) (<=|<|>=|>|==|!=) \((.*)\), actual: (\S+) vs (\S+) ?(.*)$)re");
    if (std::regex_match(text, match, comparison)) {
        static const std::map<std::string, std::string> words = {
            { "<=", "at most" },
            { "<", "less than" },
            { ">=", "at least" },
            { ">", "more than" },
            { "==", "" },
            { "!=", "other than" },
        };
        const std::string word = words.at(match[2].str());
        const std::string values
            = "expected " + (word.empty() ? "" : word + " ") + match[5].str() + ", found " + match[4].str();
        return match[6].length() ? match[6].str() + " (" + values + ")" : values;
    }
    return text;
}

std::string explain_abnormal(const std::string& abnormal)
{
    // Where it happened: "... in Suite.Test" at the end.
    std::string what = abnormal, where;
    static const std::regex in_test(R"re(^(.*) in ([A-Za-z0-9_]+\.[A-Za-z0-9_]+)$)re");
    std::smatch match;
    if (std::regex_match(abnormal, match, in_test)) {
        what = match[1].str();
        where = " It happened in the test " + match[2].str() + ".";
    }
    std::string meaning;
    static const std::regex asan(R"re(AddressSanitizer found a (\S+))re");
    static const std::regex seconds(R"re((\d+(\.\d+)?) s)re");
    if (std::regex_search(what, match, asan)) {
        // AddressSanitizer's word after "ERROR: AddressSanitizer: ": the finding's name and what it means.
        static const std::map<std::string, std::pair<std::string, std::string>> kinds = {
            { "heap-buffer-overflow",
                { "heap-buffer-overflow",
                    "reading or writing outside an array on the heap (an index out of range of a std::vector?)" } },
            { "stack-buffer-overflow",
                { "stack-buffer-overflow", "reading or writing outside a local array (an index out of range?)" } },
            { "global-buffer-overflow",
                { "global-buffer-overflow", "reading or writing outside a global or static array" } },
            { "container-overflow",
                { "container-overflow", "reading or writing past the end of a std::vector's elements" } },
            { "stack-overflow",
                { "stack-overflow", "the stack ran out, in a recursion that does not end or goes far too deep" } },
            { "heap-use-after-free",
                { "heap-use-after-free",
                    "using memory after it was freed (a reference or pointer into a std::vector kept across "
                    "push_back, the sheet's Hinweis?)" } },
            { "stack-use-after-return",
                { "stack-use-after-return", "using a local variable after its function returned" } },
            { "stack-use-after-scope", { "stack-use-after-scope", "using a local variable after its block ended" } },
            { "SEGV",
                { "SEGV",
                    "an access to an invalid address (a null or dangling pointer, or an index far out of "
                    "range?)" } },
            { "attempting", { "double-free", "memory freed twice, or freed that was never allocated" } },
            { "alloc-dealloc-mismatch",
                { "alloc-dealloc-mismatch", "memory freed in another way than it was allocated (new[] and delete?)" } },
            { "requested",
                { "allocation-size-too-big",
                    "an allocation of an impossible size (a negative or overflowing size?)" } },
            { "allocation-size-too-big",
                { "allocation-size-too-big",
                    "an allocation of an impossible size (a negative or overflowing size?)" } },
            { "hard", { "out-of-memory", "more memory than allowed (an allocation in a loop that does not end?)" } },
            { "out", { "out-of-memory", "more memory than allowed (an allocation in a loop that does not end?)" } },
            { "allocator",
                { "out-of-memory", "more memory than allowed (an allocation in a loop that does not end?)" } },
        };
        const auto found = kinds.find(match[1].str());
        meaning = "AddressSanitizer, which checks every memory access in the graded build, found a "
            + (found != kinds.end() ? found->second.first + ": " + found->second.second
                                    : match[1].str() + " (a memory error)")
            + ".";
    } else if (contains(what, "SIGSEGV") || contains(what, "SIGBUS")) {
        meaning = "The program crashed with an invalid memory access (a null or dangling pointer, or an index far "
                  "out of range?).";
    } else if (contains(what, "SIGFPE")) {
        meaning = "The program crashed in an arithmetic error (an integer division by zero?).";
    } else if (contains(what, "SIGABRT")) {
        meaning = "The program aborted (a failed assert, an exception nobody caught, or std::terminate).";
    } else if (starts_with(what, "crashed")) {
        meaning = "The program crashed (" + what + ").";
    } else if (starts_with(what, "killed after") && std::regex_search(what, match, seconds)) {
        meaning = "The tests of this task were stopped after " + match[1].str() + " s; an endless loop?";
    } else if (starts_with(what, "exceeded the CPU time limit") && std::regex_search(what, match, seconds)) {
        meaning = "The tests of this task used more than " + match[1].str()
            + " s of computing time and were stopped; an endless loop, or a far too slow algorithm?";
    } else if (starts_with(what, "ran out of memory")) {
        meaning = "The tests of this task used more memory than allowed (" + what
            + "); an allocation in a loop that does not end?";
    } else if (starts_with(what, "printed more than")) {
        meaning = "The tests of this task " + what + " of output and were stopped; printing inside a loop?";
    } else if (starts_with(what, "tried to write a file larger than")) {
        meaning = "The tests of this task " + what + " and were stopped.";
    } else if (starts_with(what, "was ended by")) {
        meaning = "The program " + what + " before its tests had finished.";
    } else if (starts_with(what, "ended early")) {
        meaning = "The test program ended before all its tests had run (" + what
            + "); does your code call exit() or std::exit?";
    } else if (starts_with(what, "could not start")) {
        meaning = "The tests of this task could not be started (" + what
            + "). This is a problem of the grading, not of your code: please tell your tutor.";
    } else {
        meaning = "The tests of this task did not end normally: " + what + ".";
    }
    return meaning + where;
}

// =========================================================================================
// The document
// =========================================================================================

namespace {

void write_lost_check(std::ostringstream& out, const LostCheck& lost, const TaskResult& task)
{
    const grading::Check* entry = table_entry(lost.test);
    out << "- **" << lost.test << "** (" << points_word(lost.points)
        << (is_sheet_test(lost.test) ? "" : "; a further check when grading, not among the sheet's tests") << ")\n";
    out << "  - What it tests: "
        << (entry && entry->what && *entry->what ? entry->what : "(no description in the points table)") << "\n";
    if (!task.abnormal.empty() && lost.reason == task.abnormal) {
        out << "  - Expected and found: not judged, the run of this task ended before (see above).\n";
    } else {
        out << "  - Expected and found: " << code(readable_reason(lost.reason)) << "\n";
    }
    if (lost.gate)
        out << "  - This check is a rule of the sheet: when it fails, the task earns no points (0 of "
            << number(task.max) << ").\n";
}

} // namespace

std::string student_feedback(const SubmissionResult& result)
{
    std::ostringstream out;
    const std::string name = fs::path(result.file).filename().string();
    const double practical = practical_points_of_the_table();
    const double needed = pass_share * practical;
    double bonus = 0.0;
    for (const grading::Task& task : grading::tasks())
        if (std::string(task.name) == "bonus")
            bonus = task.points;

    out << "# Exercise sheet 4: feedback on " << code(name) << "\n\n";
    out << "**" << points_word(result.sheet_total)
        << " by the sheet's rules: " << (result.passed ? "passed" : "not passed")
        << ".** To pass, a submission needs 60 % of the " << number(practical)
        << " points of the practical tasks, that is " << number(needed)
        << " points; the bonus points count towards them.\n\n";

    bool crashed = false;
    for (const TaskResult& task : result.tasks)
        crashed = crashed || task.crashed;
    if (!result.compiled) {
        const bool unreadable = !starts_with(result.compile_error, "does not");
        out << (unreadable ? "**Your file could not be read** for grading, so it gets 0 points: "
                           : "**Your file did not compile** (or did not link with the framework), and the sheet "
                             "says that such a submission gets 0 points. None of the tests could run. The "
                             "first error: ")
            << code(result.compile_error) << "\n\n"
            << "Build it in build/ with `cmake .. && make` before you hand it in, and do not change the "
               "declarations of the framework's headers.\n\n";
    } else if (crashed) {
        out << "**Your submission crashed**, and the sheet says that a submission that crashes gets 0 points. "
            << "Its tasks' points add up to " << number(result.total)
            << ", but by the sheet's rules it gets 0; the task where it crashed is explained below.\n\n";
    }

    out << "| task | points | of |\n| --- | ---: | ---: |\n";
    double max = 0.0;
    for (const TaskResult& task : result.tasks) {
        out << "| " << task_title(task.task) << " | " << number(task.points) << " | " << number(task.max) << " |\n";
        max += task.max;
    }
    out << "| **total** | **" << number(result.total) << "** | " << number(max - bonus) << " + " << number(bonus)
        << " bonus |\n";
    out << "| **by the sheet's rules** | **" << number(result.sheet_total) << "** | "
        << (result.passed ? "passed" : "not passed") << " |\n\n";
    if (result.build_seconds >= 0.0)
        out << "Your BVH build of the Sponza-sized scene took " << number(result.build_seconds)
            << " s (the sheet allows 2 minutes).\n\n";

    bool any = false;
    for (const TaskResult& task : result.tasks) {
        if (task.lost.empty() && task.abnormal.empty())
            continue;
        if (!any)
            out << "## Where points were lost\n\n";
        any = true;
        out << "### " << task_title(task.task) << ": " << number(task.points) << " of " << number(task.max) << "\n\n";
        if (!task.abnormal.empty())
            out << explain_abnormal(task.abnormal) << " (" << code(task.abnormal) << ")\n\n"
                << "A run that does not end normally costs the whole task, also the checks that had passed before it"
                << (task.crashed ? "; and a crash costs the whole submission (the sheet's rule)." : ".") << "\n\n";
        for (const LostCheck& lost : task.lost)
            write_lost_check(out, lost, task);
        out << "\n";
    }
    if (!any && result.compiled)
        out << "No check failed. Well done.\n\n";
    out << "Each task is graded on its own: a mistake costs points in its task only. The sheet's tests (suites "
           "Task1a ... Bonus) are in your framework: `ctest` in build/ runs them, `ctest -L task1a` those of one "
           "task.\n";
    return out.str();
}

// =========================================================================================
// The files
// =========================================================================================

std::vector<std::string> feedback_file_names(
    const std::vector<SubmissionResult>& results, const std::vector<std::string>& ids)
{
    if (!ids.empty() && ids.size() != results.size())
        throw std::invalid_argument("feedback: " + std::to_string(ids.size()) + " student ids for "
            + std::to_string(results.size()) + " submissions");
    std::vector<std::string> names;
    std::map<std::string, size_t> owner;
    for (size_t i = 0; i < results.size(); ++i) {
        const std::string id = !ids.empty() && !ids[i].empty() ? ids[i] : fs::path(results[i].file).stem().string();
        std::string safe;
        for (const char c : id) {
            const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')
                || std::string("._-+@").find(c) != std::string::npos;
            safe += ok ? c : '_';
        }
        if (safe.empty() || safe.front() == '.')
            safe = "_" + safe;
        const std::string name = safe + ".md";
        const auto [at, added] = owner.emplace(name, i);
        if (!added)
            throw std::runtime_error("feedback: " + results[at->second].file + " and " + results[i].file
                + " would both be written to " + name + " (give each submission its own student id)");
        names.push_back(name);
    }
    return names;
}

void write_feedback(
    const std::vector<SubmissionResult>& results, const fs::path& dir, const std::vector<std::string>& ids)
{
    const std::vector<std::string> names = feedback_file_names(results, ids); // throws before any file
    std::error_code error;
    fs::create_directories(dir, error);
    if (error)
        throw std::runtime_error("feedback: cannot make " + dir.string() + ": " + error.message());
    for (size_t i = 0; i < results.size(); ++i) {
        write_atomically(dir / names[i], student_feedback(results[i]));
    }
}

} // namespace grade
