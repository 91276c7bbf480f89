#include "gradescope.h"

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>

namespace grade {
namespace fs = std::filesystem;

std::string gradescope_results(const SubmissionResult& result, const std::vector<Check>& checks)
{
    using Json = nlohmann::ordered_json;
    // What gives the whole submission 0 by the sheet's rules.
    std::string all_zero;
    if (!result.compiled)
        all_zero = result.compile_error + " (the sheet's rule: 0 points)";
    else if (result.sheet_total == 0.0 && result.total > 0.0)
        all_zero = "the submission crashes (the sheet's rule: 0 points)";

    Json tests = Json::array();
    for (const TaskResult& task : result.tasks) {
        bool gate_failed = false;
        for (const LostCheck& lost : task.lost)
            gate_failed = gate_failed || lost.gate;
        for (const Check& check : checks) {
            if (check.task != task.task)
                continue;
            std::string output;
            for (const LostCheck& lost : task.lost)
                if (lost.test == check.test)
                    output = lost.reason;
            const bool passed = output.empty();
            if (!all_zero.empty())
                output = all_zero;
            else if (!task.abnormal.empty())
                output = "the task's tests " + task.abnormal + (passed ? "" : "; " + output);
            else if (gate_failed && passed)
                output = "the BVH build took longer than the sheet's limit: no points for task " + task.task;
            const bool scores = passed && all_zero.empty() && task.abnormal.empty() && !gate_failed;
            tests.push_back({ { "name", task.task + " " + check.test }, { "score", scores ? check.points : 0.0 },
                { "max_score", check.points }, { "output", output } });
        }
    }
    std::string summary;
    for (const std::string& finding : result.findings)
        summary += finding + "\n";
    const Json results = { { "score", result.sheet_total },
        { "output", summary.empty() ? std::string("All checks passed.") : summary }, { "tests", tests } };
    return results.dump(2) + "\n";
}

void write_gradescope_autograder(const fs::path& dir, const fs::path& source_dir)
{
    std::error_code error;
    fs::create_directories(dir, error);
    if (error)
        throw std::runtime_error(dir.string() + ": cannot make the folder: " + error.message());
    const fs::path zip = dir / "autograder.zip";
    const fs::path temporary = dir / "autograder.zip.tmp";
    const fs::path scripts = source_dir / "instructors" / "grader" / "gradescope";
    // git archive puts the files added with --add-file under the prefix given before them:
    // the scripts at the top, the tree under cglib/.
    const std::vector<std::string> args = { "git", "-C", source_dir.string(), "archive", "--format=zip",
        "--add-file=" + (scripts / "setup.sh").string(), "--add-file=" + (scripts / "run_autograder").string(),
        "--prefix=cglib/", "-o", temporary.string(), "HEAD" };
    std::vector<char*> argv;
    for (const std::string& arg : args)
        argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    const pid_t child = fork();
    if (child == 0) {
        execvp(argv[0], argv.data());
        _exit(127);
    }
    int status = 0;
    if (child < 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fs::remove(temporary, error);
        throw std::runtime_error(
            source_dir.string() + ": git archive failed (is it a git work tree with git installed?)");
    }
    fs::rename(temporary, zip);
}

} // namespace grade
