// Grading one submission (instructors only): its file compiled alone and linked with the
// sheet's and the grading tests, each task's tests run in a process of their own inside the
// sandbox, and the sheet's points and rules applied.
#pragma once

#include "recipe.h"
#include "sandboxed_run.h"

#include <filesystem>
#include <string>
#include <vector>

namespace grade {

/// A task of the sheet and its points.
struct Task {
    std::string id; ///< "1a", "1b", "1c", "2a", "2b", "bonus"
    std::string title; ///< as the report names it
    double points;
};

/// The sheet's tasks, in its order: 1a 4, 1b 2, 1c 2, 2a 6, 2b 6, bonus 8.
const std::vector<Task>& sheet_tasks();
/// The points of the practical tasks (all but the bonus), and the share of them a
/// submission needs to pass: 60 %.
double practical_points();
constexpr double pass_share = 0.6;

/// One test and what it is worth: a failed check costs its points. A gate costs the whole
/// task (the sheet's 2-minute rule for the build).
struct Check {
    std::string test; ///< "Suite.Test"
    std::string task; ///< a Task::id
    double points = 0.0;
    bool gate = false;
};

/// The wall-clock limit that goes with a CPU-time limit. CPU time decides (a loop that does
/// not end is stopped by it, however busy the machine); wall time only stops a program that
/// waits instead of computing, with room for a machine that runs several jobs per core.
inline double wall_seconds_for(double cpu_seconds)
{
    return 3.0 * cpu_seconds + 30.0;
}

/// How submissions are graded.
struct GradeSettings {
    Recipe recipe;
    /// Where each submission gets a folder of its own.
    std::filesystem::path work_dir;
    /// The isolation of every step (its scratch folder is set per step).
    SandboxSettings sandbox;
    /// Limits of compiling and linking, and of each task's tests.
    RunLimits compile_limits;
    RunLimits test_limits;
    /// The sheet's limit for building the BVH of a Sponza-sized scene: 2 minutes.
    double build_seconds = 120.0;
    /// The test that times the build; it is a gate of its task.
    std::string build_time_check = "Grade2a.BuildsTheHallInTime";
    /// The tests of the hall's size: run in the plain build, after the timed build and on its
    /// tree, because AddressSanitizer would slow a slow but legal build past any fixed
    /// limit; the smaller tests look for memory errors.
    std::vector<std::string> plain_checks = { "Grade2a.BuildsTheHallInTime", "Grade2a.HallTreeKeepsEveryInvariant" };
};

/// A check that failed: what it cost and why (the first line of its failure message, or how
/// the run ended).
struct LostCheck {
    std::string test; ///< "Suite.Test"
    double points = 0.0; ///< what it was worth; a gate costs its whole task
    bool gate = false;
    std::string reason;
};

/// What one task earned.
struct TaskResult {
    std::string task;
    double points = 0.0, max = 0.0;
    /// The failed checks, in the points table's order.
    std::vector<LostCheck> lost;
    /// How the task's run ended when it did not end normally (a crash, a time or memory
    /// limit), else empty; such a run costs the whole task.
    std::string abnormal;
    bool crashed = false; ///< a crash or a memory error (the sheet: 0 points in all)
};

/// The report's lines for a task: how its run ended, then one line per failed check.
std::vector<std::string> task_findings(const TaskResult& task);

/// What one submission earned.
struct SubmissionResult {
    std::string file;
    bool compiled = false;
    std::string compile_error; ///< the compiler's first error, when it did not compile
    std::vector<TaskResult> tasks;
    double total = 0.0; ///< the tasks' points added up
    double sheet_total = 0.0; ///< by the sheet's rules: 0 if it does not compile or crashes
    bool passed = false; ///< sheet_total reaches pass_share of the practical points
    double build_seconds = -1.0; ///< the build of the hall (Sponza-sized) in seconds, when timed
    std::string isolation; ///< what isolated the runs
    std::string work_folder; ///< where it was built and run
    /// Every task's findings, and the sheet's rules where they applied.
    std::vector<std::string> findings;
};

/// Grades `file` with `checks` (every test of the tests' programs that counts). Never
/// throws for what the submission does; throws std::runtime_error when the grader itself
/// cannot work (no work folder, no compiler, a step that could not start for want of
/// processes or memory).
SubmissionResult grade_submission(
    const std::filesystem::path& file, const GradeSettings& settings, const std::vector<Check>& checks);

} // namespace grade
