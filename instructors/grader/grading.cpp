// Grading one submission (see grading.h).
//
// Sections: the sheet's tasks · steps run in the sandbox · compiling and linking · running
// a task's tests · grade_submission
#include "grading.h"

#include "gtest_output.h"
#include "points.h" // tests/grading/points.h

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace grade {
namespace fs = std::filesystem;

// =========================================================================================
// The sheet's tasks
// =========================================================================================

const std::vector<Task>& sheet_tasks()
{
    // The ids and points are the points table's (tests/grading/points.h); only the titles
    // are the report's.
    static const std::vector<Task> tasks = [] {
        const std::map<std::string, std::string> titles = {
            { "1a", "1a Gaussian kernels" },
            { "1b", "1b 2D filter" },
            { "1c", "1c separable filter" },
            { "2a", "2a BVH build" },
            { "2b", "2b BVH traversal" },
            { "bonus", "3 Fourier (bonus)" },
        };
        std::vector<Task> result;
        for (const grading::Task& task : grading::tasks())
            result.push_back({ task.name, titles.at(task.name), task.points });
        return result;
    }();
    return tasks;
}

double practical_points()
{
    double sum = 0.0;
    for (const Task& task : sheet_tasks())
        if (task.id != "bonus")
            sum += task.points;
    return sum;
}

namespace {

std::string points_text(double points)
{
    std::ostringstream text;
    text << points;
    return text.str();
}

// =========================================================================================
// Steps run in the sandbox
// =========================================================================================

// One step (compile, link, a task's tests) in `dir`, with the reference and the other
// submissions out of sight.
RunResult run_step(const std::vector<std::string>& argv, const fs::path& dir, const GradeSettings& settings,
    const RunLimits& limits, const std::vector<std::string>& environment = {})
{
    SandboxSettings sandbox = settings.sandbox;
    sandbox.scratch_dir = dir;
    for (const std::string& hidden : settings.recipe.hidden)
        sandbox.hidden_paths.push_back(hidden);
    for (const std::string& readable : settings.recipe.readable)
        sandbox.readable_paths.push_back(readable);
    // The other submissions' folders too; the scratch folder, inside, stays.
    sandbox.hidden_paths.push_back(settings.work_dir);
    sandbox.environment.insert(sandbox.environment.end(), environment.begin(), environment.end());
    return run_sandboxed(argv, sandbox, limits);
}

// The first line of a compiler's or linker's output that says what is wrong: an
// "undefined reference", else one that says "error" (but not the linker driver's summary
// "ld returned 1 exit status"), else the first line.
std::string first_error(const std::string& output)
{
    std::istringstream in(output);
    std::string line, first, error;
    while (std::getline(in, line)) {
        if (first.empty() && !line.empty())
            first = line;
        if (line.find("undefined reference") != std::string::npos)
            return line;
        if (error.empty() && line.find("error") != std::string::npos && line.find("ld returned") == std::string::npos)
            error = line;
    }
    return !error.empty() ? error : first.empty() ? "no output" : first;
}

// =========================================================================================
// Compiling and linking
// =========================================================================================

// A step that could not start, or a compiler driver that could not start its own parts
// (its message begins with its name, which a submission's text cannot do), is the machine's
// trouble (out of processes or memory), not the submission's: grading stops with an error
// instead of giving 0 points, and the next run grades the file again.
void require_it_ran(const RunResult& run, const std::string& step, const std::string& compiler)
{
    std::string trouble = run.outcome == RunResult::Outcome::CouldNotStart ? run.error : std::string();
    const std::string driver = fs::path(compiler).filename().string() + ": ";
    std::istringstream in(run.output);
    for (std::string line; trouble.empty() && std::getline(in, line);)
        if (line.rfind(driver, 0) == 0
            && (line.find("cannot execute") != std::string::npos || line.find("fork") != std::string::npos
                || line.find("Resource temporarily unavailable") != std::string::npos))
            trouble = line;
    if (!trouble.empty())
        throw std::runtime_error(step + " could not run here: " + trouble);
}

// Compiles the submission (dir/exercise_04.cpp) into `object` and links `program`; empty on
// success, else the reason.
std::string build(const fs::path& dir, const GradeSettings& settings, bool sanitized, const std::string& object,
    const std::string& program)
{
    const Recipe& recipe = settings.recipe;
    std::vector<std::string> compile = { recipe.compiler };
    compile.insert(compile.end(), recipe.compile_flags.begin(), recipe.compile_flags.end());
    if (sanitized)
        compile.insert(compile.end(), { "-fsanitize=address", "-fno-omit-frame-pointer", "-g1" });
    compile.insert(compile.end(), { "-c", "exercise_04.cpp", "-o", object });
    const RunResult compiled = run_step(compile, dir, settings, settings.compile_limits);
    require_it_ran(compiled, "the compiler", recipe.compiler);
    if (compiled.outcome != RunResult::Outcome::Exited || compiled.exit_code != 0)
        return "does not compile: "
            + (compiled.outcome == RunResult::Outcome::Exited ? first_error(compiled.output) : compiled.describe());

    std::vector<std::string> link = { recipe.compiler };
    if (sanitized)
        link.push_back("-fsanitize=address");
    link.insert(link.end(), recipe.objects.begin(), recipe.objects.end());
    link.push_back(object);
    link.insert(link.end(), recipe.link_items.begin(), recipe.link_items.end());
    link.insert(link.end(), { "-o", program });
    const RunResult linked = run_step(link, dir, settings, settings.compile_limits);
    require_it_ran(linked, "the linker", recipe.compiler);
    if (linked.outcome != RunResult::Outcome::Exited || linked.exit_code != 0)
        return "does not link with the framework (are the sheet's declarations unchanged?): "
            + (linked.outcome == RunResult::Outcome::Exited ? first_error(linked.output) : linked.describe());
    return {};
}

// =========================================================================================
// Running a task's tests
// =========================================================================================

// Why a run of a task's tests did not end normally, or empty; sets *crashed for a crash or a
// memory error.
std::string abnormal_end(const RunResult& run, const TestRun& tests, bool* crashed)
{
    const std::string where = tests.running.empty() ? std::string() : " in " + tests.running;
    if (run.output.find("ERROR: AddressSanitizer") != std::string::npos) {
        *crashed = true;
        const size_t at = run.output.find("ERROR: AddressSanitizer: ");
        std::string kind = run.output.substr(at + 25, run.output.find(' ', at + 25) - (at + 25));
        return "crashed: AddressSanitizer found a " + kind + where;
    }
    switch (run.outcome) {
    case RunResult::Outcome::Signaled:
        *crashed = true;
        return run.describe() + where;
    case RunResult::Outcome::Exited:
        return tests.finished ? std::string() : "ended early (" + run.describe() + ")" + where;
    default:
        return run.describe() + where; // time, memory, output and file limits
    }
}

// Runs the checks of `task` in `program` and scores them.
TaskResult run_task(const Task& task, const std::vector<Check>& checks, const fs::path& dir,
    const GradeSettings& settings, double* build_seconds)
{
    TaskResult result;
    result.task = task.id;
    result.max = task.points;
    std::vector<const Check*> mine;
    for (const Check& check : checks)
        if (check.task == task.id)
            mine.push_back(&check);

    // Two runs: the checks under AddressSanitizer, then the hall-sized ones in the plain
    // build with the timed build among them.
    std::map<std::string, TestOutcome> outcome;
    std::string abnormal;
    const auto run_filter = [&](const std::string& filter, const std::string& binary, const RunLimits& limits,
                                const std::vector<std::string>& environment) {
        const RunResult run = run_step({ (dir / binary).string(), "--gtest_color=no", "--gtest_filter=" + filter }, dir,
            settings, limits, environment);
        if (run.outcome == RunResult::Outcome::CouldNotStart)
            throw std::runtime_error("the tests of task " + task.id + " could not start here: " + run.error);
        const TestRun tests = parse_test_output(run.output);
        for (const TestOutcome& test : tests.tests)
            outcome[test.name] = test;
        const std::string end = abnormal_end(run, tests, &result.crashed);
        if (!end.empty() && abnormal.empty())
            abnormal = end;
    };
    const auto plain = [&](const Check* check) {
        return std::find(settings.plain_checks.begin(), settings.plain_checks.end(), check->test)
            != settings.plain_checks.end();
    };
    std::string filter, plain_filter;
    for (const Check* check : mine) {
        std::string& list = plain(check) ? plain_filter : filter;
        list += (list.empty() ? "" : ":") + check->test;
    }
    if (!filter.empty()) {
        RunLimits limits = settings.test_limits;
        // AddressSanitizer reserves terabytes of address space: its own limit replaces the
        // sandbox's, and leaks are not crashes.
        limits.memory_bytes = 0;
        run_filter(filter, "graded_asan", limits,
            { "ASAN_OPTIONS=detect_leaks=0:hard_rss_limit_mb=" + std::to_string(settings.test_limits.memory_bytes >> 20)
                + ":allocator_may_return_null=0" });
    }
    if (!plain_filter.empty() && !result.crashed) {
        // The timed build decides by its own CPU time; the limits here only end a build that
        // runs far past it (loading the scene and the checks of the tree come on top).
        RunLimits limits = settings.test_limits;
        limits.cpu_seconds = settings.build_seconds + settings.test_limits.cpu_seconds;
        limits.wall_seconds = wall_seconds_for(limits.cpu_seconds);
        const fs::path time_file = dir / "build_seconds.txt";
        run_filter(plain_filter, "graded", limits,
            { "CGLIB_GRADE_BUILD_SECONDS=" + points_text(settings.build_seconds),
                "CGLIB_GRADE_BUILD_TIME_FILE=" + time_file.string() });
        std::ifstream in(time_file);
        double seconds = -1.0;
        if (in >> seconds && seconds >= 0.0)
            *build_seconds = seconds;
    }

    double points = 0.0;
    bool gate_failed = false;
    for (const Check* check : mine) {
        const auto found = outcome.find(check->test);
        if (found != outcome.end() && found->second.passed) {
            points += check->points;
            continue;
        }
        const std::string reason = found != outcome.end() ? failure_reason(found->second.message)
                                                          : (abnormal.empty() ? "did not run" : abnormal);
        result.lost.push_back({ check->test, check->points, check->gate, reason });
        gate_failed = gate_failed || check->gate;
    }
    result.abnormal = abnormal;
    if (!abnormal.empty())
        points = 0.0; // a crash, a hang or an allocation storm costs the whole task
    // Points come in eighths: their sums are exact, no rounding needed.
    result.points = gate_failed ? 0.0 : points;
    return result;
}

} // namespace

std::vector<std::string> task_findings(const TaskResult& task)
{
    std::vector<std::string> lines;
    if (!task.abnormal.empty())
        lines.push_back("task " + task.task + ": " + task.abnormal);
    for (const LostCheck& lost : task.lost)
        lines.push_back("task " + task.task + ": " + lost.test
            + (lost.gate ? ": " + lost.reason + " (the sheet's rule: no points for this task)"
                         : " (-" + points_text(lost.points) + "): " + lost.reason));
    return lines;
}

// =========================================================================================
// grade_submission
// =========================================================================================

SubmissionResult grade_submission(const fs::path& file, const GradeSettings& settings, const std::vector<Check>& checks)
{
    SubmissionResult result;
    result.file = file.string();
    std::error_code error;
    fs::create_directories(settings.work_dir, error);
    fs::path dir;
    for (int n = 0;; ++n) {
        dir = settings.work_dir / (file.stem().string() + (n ? "-" + std::to_string(n) : ""));
        if (fs::create_directory(dir, error))
            break;
        if (error || n > 1000)
            throw std::runtime_error(settings.work_dir.string() + ": cannot make a folder for " + file.string()
                + (error ? ": " + error.message() : std::string()));
    }
    result.work_folder = dir.string();
    for (const Task& task : sheet_tasks())
        result.tasks.push_back({ task.id, 0.0, task.points, {}, {}, false });
    fs::copy_file(file, dir / "exercise_04.cpp", error);
    if (error) {
        result.compile_error = file.string() + ": cannot read: " + error.message();
        result.findings.push_back(result.compile_error);
        return result;
    }
    result.isolation = check_sandbox([&] {
        SandboxSettings s = settings.sandbox;
        s.scratch_dir = dir;
        return s;
    }())
                           .note;

    // Built twice: with AddressSanitizer for the tests (a memory error is a crash, as the
    // sheet's rule means), and plainly for the timed build.
    std::string problem = build(dir, settings, true, "exercise_asan.o", "graded_asan");
    if (problem.empty())
        problem = build(dir, settings, false, "exercise.o", "graded");
    if (!problem.empty()) {
        result.compile_error = problem;
        result.findings.push_back(problem + " (the sheet's rule: 0 points)");
        return result;
    }
    result.compiled = true;

    bool crashed = false;
    for (size_t t = 0; t < sheet_tasks().size(); ++t) {
        result.tasks[t] = run_task(sheet_tasks()[t], checks, dir, settings, &result.build_seconds);
        crashed = crashed || result.tasks[t].crashed;
        result.total += result.tasks[t].points;
        for (const std::string& line : task_findings(result.tasks[t]))
            result.findings.push_back(line);
    }
    result.sheet_total = crashed ? 0.0 : result.total;
    if (crashed)
        result.findings.push_back("the submission crashes (the sheet's rule: 0 points)");
    result.passed = result.sheet_total >= pass_share * practical_points() - 1e-9;
    return result;
}

} // namespace grade
