// run_sandboxed's caller side: limits, bubblewrap's command line and check, output, clock and
// outcome. The monitor process and the program's side of the fork: sandbox_monitor.cpp.
#include "sandboxed_run.h"

#include "sandbox_monitor.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <tuple>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace grade {
namespace {

using Clock = std::chrono::steady_clock;
using namespace monitor;

// The PATH of every run, and where a bare program name is looked up.
constexpr const char* sandbox_path = "/usr/local/bin:/usr/bin:/bin";

// Processes bubblewrap adds to the program's: its own and the pid namespace's init.
constexpr int bwrap_processes = 2;

// How long output is still read after the program ended, while the monitor ends what it
// left behind (which may hold the pipe open).
constexpr auto drain_grace = std::chrono::seconds(1);

// How long a killed program may take to end before the caller's side gives up on it.
constexpr auto kill_patience = std::chrono::seconds(5);

// How often the caller's side looks at the clock and the child while nothing is printed.
constexpr int poll_interval_ms = 20;

std::string errno_text(int error)
{
    return std::generic_category().message(error);
}

std::string seconds_text(double seconds)
{
    std::ostringstream out;
    out << seconds;
    return out.str();
}

std::string signal_name(int signal)
{
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 32))
    if (const char* name = sigabbrev_np(signal))
        return std::string("SIG") + name;
#endif
    return "signal " + std::to_string(signal);
}

// Tasks (processes and threads) that `uid` runs now; RLIMIT_NPROC counts them all.
long tasks_of_user(uid_t uid)
{
    long tasks = 0;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator("/proc", error)) {
        const std::string name = entry.path().filename().string();
        if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos)
            continue;
        std::ifstream status(entry.path() / "status");
        std::string line;
        bool mine = false;
        while (std::getline(status, line)) {
            if (line.rfind("Uid:", 0) == 0) {
                std::istringstream fields(line.substr(4));
                unsigned long real = 0;
                mine = (fields >> real) && real == uid;
            } else if (mine && line.rfind("Threads:", 0) == 0) {
                tasks += std::strtol(line.c_str() + 8, nullptr, 10);
                break;
            }
        }
    }
    return tasks;
}

std::string child_failure_text(const ChildFailure& failure, const std::string& program, const std::string& scratch)
{
    const std::string reason = errno_text(failure.error);
    switch (failure.step) {
    case ChildStep::Redirect:
        return "cannot redirect the output: " + reason;
    case ChildStep::Limit:
        return "cannot set the resource limits: " + reason;
    case ChildStep::User:
        return "cannot switch to the sandbox user: " + reason;
    case ChildStep::WorkingDir:
        return scratch + ": cannot enter the scratch folder: " + reason;
    case ChildStep::Exec:
        return program + ": cannot execute: " + reason;
    }
    return reason;
}

rlimit limit_of(rlim_t value)
{
    return rlimit { value, value };
}

struct Execution {
    std::vector<std::string> argv;
    std::string program; // resolved argv[0]
    std::filesystem::path scratch;
    bool bubblewrap = false;
};

std::vector<std::string> bwrap_arguments(
    const SandboxSettings& settings, const RunLimits& limits, const Execution& execution)
{
    const std::string scratch = execution.scratch.string();
    std::vector<std::string> args = { settings.bwrap_program,
        // A user namespace: bubblewrap then needs no privileges,
        // and the program has none that its user lacks.
        "--unshare-user", "--unshare-pid", "--unshare-net", "--unshare-ipc", "--unshare-uts", "--unshare-cgroup-try",
        "--disable-userns",
        // The pid namespace dies with bubblewrap.
        "--die-with-parent",
        // No access to the caller's terminal (TIOCSTI).
        "--new-session", "--ro-bind", "/", "/", "--dev", "/dev" };
    // /tmp and /dev/shm are memory; without a size each could take half of it.
    const auto sized_tmpfs = [&](const std::string& path) {
        if (limits.file_bytes > 0)
            args.insert(args.end(), { "--size", std::to_string(limits.file_bytes) });
        args.insert(args.end(), { "--tmpfs", path });
    };
    sized_tmpfs("/dev/shm");
    args.insert(args.end(), { "--remount-ro", "/dev", "--proc", "/proc" });
    sized_tmpfs("/tmp");
    // What the program reads from under /tmp, read-only again above the empty /tmp (and
    // below the hidden folders, which may lie inside it).
    std::vector<std::filesystem::path> readable = settings.readable_paths;
    readable.push_back(std::filesystem::path(execution.program).parent_path());
    for (const auto& path : readable) {
        const std::filesystem::path absolute = std::filesystem::absolute(path).lexically_normal();
        const std::string text = absolute.string();
        if (text.rfind("/tmp/", 0) == 0 && std::filesystem::is_directory(absolute))
            args.insert(args.end(), { "--ro-bind", text, text });
    }
    for (const auto& hidden : settings.hidden_paths)
        args.insert(args.end(), { "--size", "4096", "--tmpfs", std::filesystem::absolute(hidden).string() });
    args.insert(args.end(), { "--bind", scratch, scratch, "--chdir", scratch, "--", execution.program });
    args.insert(args.end(), execution.argv.begin() + 1, execution.argv.end());
    return args;
}

// The run itself, once the program and the scratch folder are known to exist.
RunResult execute(const Execution& execution, const SandboxSettings& settings, const RunLimits& limits)
{
    RunResult result;
    result.limits = limits;
    result.sandboxed = execution.bubblewrap;
    const auto could_not_start = [&](std::string why) {
        result.outcome = RunResult::Outcome::CouldNotStart;
        result.error = std::move(why);
        return result;
    };

    const bool root = geteuid() == 0;
    std::vector<std::string> args
        = execution.bubblewrap ? bwrap_arguments(settings, limits, execution) : execution.argv;
    const std::string exec_path = execution.bubblewrap ? settings.bwrap_program : execution.program;
    std::vector<std::string> env
        = { std::string("PATH=") + sandbox_path, "HOME=" + execution.scratch.string(), "TMPDIR=/tmp", "LANG=C.UTF-8" };
    env.insert(env.end(), settings.environment.begin(), settings.environment.end());

    ChildPlan plan;
    plan.path = exec_path.c_str();
    for (auto& arg : args)
        plan.argv.push_back(arg.data());
    plan.argv.push_back(nullptr);
    for (auto& var : env)
        plan.envp.push_back(var.data());
    plan.envp.push_back(nullptr);
    const std::string working_dir = execution.scratch.string();
    plan.working_dir = working_dir.c_str();
    plan.caller = getpid();
    plan.change_user = root;
    plan.uid = settings.sandbox_uid;
    plan.gid = settings.sandbox_gid;
    if (limits.cpu_seconds > 0) {
        // SIGXCPU at the soft limit; SIGKILL a second later if the program ignores it.
        const auto soft = rlim_t(std::ceil(limits.cpu_seconds));
        plan.limits.push_back({ RLIMIT_CPU, rlimit { soft, soft + 1 } });
    }
    if (limits.memory_bytes > 0)
        plan.limits.push_back({ RLIMIT_AS, limit_of(limits.memory_bytes) });
    if (limits.file_bytes > 0)
        plan.limits.push_back({ RLIMIT_FSIZE, limit_of(limits.file_bytes) });
    if (limits.max_processes > 0) {
        // Counted per user: as root the run has a user of its own; otherwise the caller's
        // processes count too and are added, and so is the monitor.
        long processes = limits.max_processes + (execution.bubblewrap ? bwrap_processes : 0);
        if (!root)
            processes += tasks_of_user(getuid()) + 1;
        plan.limits.push_back({ RLIMIT_NPROC, limit_of(rlim_t(processes)) });
    }
    plan.limits.push_back({ RLIMIT_CORE, limit_of(0) });

    // Each pipe's read end stays here, its write end goes to the child.
    int pipes[3][2] = { { -1, -1 }, { -1, -1 }, { -1, -1 } };
    const auto close_all = [&] {
        for (auto& pipe : pipes)
            for (int& fd : pipe)
                if (fd >= 0) {
                    close(fd);
                    fd = -1;
                }
    };
    for (auto& pipe : pipes)
        if (pipe2(pipe, O_CLOEXEC) != 0) {
            const int error = errno;
            close_all();
            return could_not_start(std::string("cannot create a pipe: ") + errno_text(error));
        }
    int& output_fd = pipes[0][0];
    int& error_fd = pipes[1][0];
    int& report_fd = pipes[2][0];
    plan.output_fd = pipes[0][1];
    plan.error_fd = pipes[1][1];
    plan.report_fd = pipes[2][1];
    plan.null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (plan.null_fd < 0) {
        const int error = errno;
        close_all();
        return could_not_start(std::string("cannot open /dev/null: ") + errno_text(error));
    }

    const Clock::time_point start = Clock::now();
    const pid_t monitor = fork();
    if (monitor == 0)
        run_monitor(plan);
    const int fork_error = errno;
    for (int* write_end : { &pipes[0][1], &pipes[1][1], &pipes[2][1], &plan.null_fd }) {
        close(*write_end);
        *write_end = -1;
    }
    if (monitor < 0) {
        close_all();
        return could_not_start(std::string("cannot fork: ") + errno_text(fork_error));
    }
    const auto end_monitor = [&](bool kill_it) {
        if (kill_it)
            kill(monitor, SIGKILL);
        while (waitpid(monitor, nullptr, 0) < 0 && errno == EINTR) { }
    };

    Report report {};
    if (!read_report(report_fd, &report) || report.kind != Report::Started || report.value < 0) {
        const int error = report.kind == Report::Started && report.value < 0 ? -report.value : EAGAIN;
        close_all();
        end_monitor(true);
        return could_not_start(std::string("cannot fork: ") + errno_text(error));
    }

    // The error pipe closes at exec, or carries the reason the program did not get there.
    ChildFailure failure {};
    ssize_t got;
    while ((got = read(error_fd, &failure, sizeof failure)) < 0 && errno == EINTR) { }
    if (got == ssize_t(sizeof failure)) {
        close_all();
        end_monitor(false);
        return could_not_start(child_failure_text(failure, execution.program, working_dir));
    }

    enum class Stop { None, WallTime, Output };
    Stop stop = Stop::None;
    Clock::time_point killed_at;
    bool ended = false, finished = false;
    int status = 0;
    Clock::time_point end = start;
    const auto stop_program = [&](Stop reason) {
        if (stop != Stop::None)
            return;
        stop = reason;
        killed_at = Clock::now();
        // The monitor kills it: only the monitor knows whether the program is reaped yet.
        kill(monitor, stop_signal);
    };
    const auto deadline = limits.wall_seconds > 0
        ? start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.wall_seconds))
        : Clock::time_point::max();

    char buffer[65536];
    for (;;) {
        const Clock::time_point now = Clock::now();
        if (!ended && now >= deadline)
            stop_program(Stop::WallTime);
        if (finished && output_fd < 0)
            break;
        if ((ended && now >= end + drain_grace) || (!ended && stop != Stop::None && now >= killed_at + kill_patience)) {
            // Processes that do not end when killed (stuck in the kernel), or that hold the
            // output open past the grace time: the run is over anyway.
            if (!ended) {
                end = now;
                result.error = "the program did not end when killed";
            }
            break;
        }

        pollfd fds[2] = { { report_fd, POLLIN, 0 }, { output_fd, POLLIN, 0 } };
        if (poll(fds, 2, poll_interval_ms) <= 0)
            continue;
        if (fds[0].revents != 0) {
            if (!read_report(report_fd, &report)) {
                close(report_fd);
                report_fd = -1;
                finished = true; // the monitor is gone without its last report
            } else if (report.kind == Report::Ended) {
                ended = true;
                end = Clock::now();
                status = report.value;
            } else if (report.kind == Report::Finished) {
                finished = true;
                result.cpu_seconds = 1e-6 * double(report.cpu_microseconds);
                result.peak_memory_bytes = std::size_t(report.peak_rss_kib) * 1024;
            }
        }
        if (fds[1].revents == 0)
            continue;
        const ssize_t count = read(output_fd, buffer, sizeof buffer);
        if (count < 0 && (errno == EINTR || errno == EAGAIN))
            continue;
        if (count <= 0) {
            close(output_fd);
            output_fd = -1;
            continue;
        }
        // Past the cap the output is still read, so that no writer blocks, and dropped.
        std::size_t keep = std::size_t(count);
        if (limits.output_bytes > 0)
            keep = std::min(keep, limits.output_bytes - std::min(limits.output_bytes, result.output.size()));
        result.output.append(buffer, keep);
        if (keep < std::size_t(count)) {
            result.output_truncated = true;
            if (!ended)
                stop_program(Stop::Output);
        }
    }
    close_all();
    // A monitor still waiting for processes is killed; the program dies with it.
    end_monitor(!finished);

    result.wall_seconds = std::chrono::duration<double>(end - start).count();
    if (result.output_truncated)
        result.output += "\n[output cut off after " + format_bytes(limits.output_bytes) + "]\n";

    using Outcome = RunResult::Outcome;
    if (ended && WIFEXITED(status)) {
        result.exit_code = WEXITSTATUS(status);
        if (execution.bubblewrap && result.exit_code > 128 && result.exit_code < 128 + NSIG) {
            result.signal = result.exit_code - 128;
            result.exit_code = -1;
        }
    } else if (ended && WIFSIGNALED(status)) {
        result.signal = WTERMSIG(status);
    }

    if (!ended && stop == Stop::None) {
        result.outcome = Outcome::CouldNotStart;
        result.error = "lost track of the program: the process watching it ended unexpectedly";
    } else if (stop == Stop::WallTime) {
        result.outcome = Outcome::WallTimeLimit;
    } else if (stop == Stop::Output) {
        result.outcome = Outcome::OutputLimit;
    } else if (result.signal == SIGXCPU
        || (result.signal == SIGKILL && limits.cpu_seconds > 0
            && result.cpu_seconds >= std::ceil(limits.cpu_seconds))) {
        result.outcome = Outcome::CpuTimeLimit;
    } else if (result.signal == SIGXFSZ) {
        result.outcome = Outcome::FileSizeLimit;
    } else if (limits.memory_bytes > 0 && (result.signal != 0 || result.exit_code != 0)
        && (result.output.find("std::bad_alloc") != std::string::npos
            || result.output.find(errno_text(ENOMEM)) != std::string::npos
            || double(result.peak_memory_bytes) >= 0.9 * double(limits.memory_bytes))) {
        // RLIMIT_AS makes allocations fail rather than kill: the program then ends by an
        // uncaught std::bad_alloc (libstdc++ names it), reports ENOMEM, or crashes at the limit.
        result.outcome = Outcome::OutOfMemory;
    } else if (result.signal != 0) {
        result.outcome = Outcome::Signaled;
    } else {
        result.outcome = Outcome::Exited;
    }
    return result;
}

// A scratch folder for the bubblewrap check, removed when it goes out of scope.
struct TemporaryFolder {
    std::filesystem::path path;
    TemporaryFolder()
    {
        std::string pattern = (std::filesystem::temp_directory_path() / "grade-sandbox-check-XXXXXX").string();
        if (mkdtemp(pattern.data()))
            path = pattern;
    }
    ~TemporaryFolder()
    {
        std::error_code ignored;
        if (!path.empty())
            std::filesystem::remove_all(path, ignored);
    }
};

// The checks run_sandboxed and check_sandbox share: the scratch folder exists and belongs to
// the user the program runs as.
std::string prepare_scratch(
    const std::filesystem::path& scratch, const SandboxSettings& settings, std::filesystem::path* canonical)
{
    std::error_code error;
    if (scratch.empty())
        return "no scratch folder given";
    if (!std::filesystem::is_directory(scratch, error))
        return scratch.string() + ": the scratch folder does not exist";
    *canonical = std::filesystem::canonical(scratch, error);
    if (error)
        return scratch.string() + ": " + error.message();
    if (geteuid() == 0 && chown(canonical->c_str(), settings.sandbox_uid, settings.sandbox_gid) != 0)
        return canonical->string() + ": cannot hand the scratch folder to the sandbox user: " + errno_text(errno);
    return {};
}

} // namespace

std::string find_program(const std::string& name)
{
    const auto executable = [](const std::string& path) {
        struct stat info {
        };
        return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) && access(path.c_str(), X_OK) == 0;
    };
    if (name.find('/') != std::string::npos)
        return executable(name) ? std::filesystem::absolute(name).string() : std::string();
    std::istringstream dirs(sandbox_path);
    std::string dir;
    while (std::getline(dirs, dir, ':'))
        if (executable(dir + "/" + name))
            return dir + "/" + name;
    return {};
}

std::string format_bytes(std::size_t bytes)
{
    static const char* const units[] = { "KiB", "MiB", "GiB", "TiB" };
    if (bytes < 1024)
        return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
    double value = double(bytes) / 1024.0;
    int unit = 0;
    while (value >= 1024.0 && unit < 3) {
        value /= 1024.0;
        ++unit;
    }
    char text[32];
    if (value == std::floor(value))
        std::snprintf(text, sizeof text, "%.0f %s", value, units[unit]);
    else
        std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
    return text;
}

std::string RunResult::describe() const
{
    switch (outcome) {
    case Outcome::Exited:
        return "exited with status " + std::to_string(exit_code);
    case Outcome::Signaled:
        switch (signal) {
        case SIGSEGV:
        case SIGBUS:
        case SIGFPE:
        case SIGILL:
        case SIGABRT:
        case SIGTRAP:
        case SIGSYS:
            return "crashed (" + signal_name(signal) + ")";
        default:
            return "was ended by " + signal_name(signal);
        }
    case Outcome::CpuTimeLimit:
        return "exceeded the CPU time limit of " + seconds_text(std::ceil(limits.cpu_seconds)) + " s";
    case Outcome::WallTimeLimit:
        return "killed after " + seconds_text(limits.wall_seconds) + " s wall time";
    case Outcome::OutOfMemory:
        return "ran out of memory (limit " + format_bytes(limits.memory_bytes) + ")";
    case Outcome::OutputLimit:
        return "printed more than " + format_bytes(limits.output_bytes);
    case Outcome::FileSizeLimit:
        return "tried to write a file larger than " + format_bytes(limits.file_bytes);
    case Outcome::CouldNotStart:
        return "could not be started: " + error;
    }
    return "ended in an unknown way";
}

SandboxSupport check_sandbox(const SandboxSettings& settings)
{
    if (access(settings.bwrap_program.c_str(), X_OK) != 0)
        return { false,
            settings.bwrap_program
                + " is not installed (Debian package bubblewrap): resource limits only, "
                  "no sandbox" };

    static std::mutex mutex;
    static std::map<std::tuple<std::string, unsigned, unsigned>, SandboxSupport> known;
    const std::lock_guard<std::mutex> lock(mutex);
    const auto key = std::make_tuple(settings.bwrap_program, settings.sandbox_uid, settings.sandbox_gid);
    if (const auto found = known.find(key); found != known.end())
        return found->second;

    SandboxSupport support;
    TemporaryFolder folder;
    Execution execution;
    execution.argv = { "true" };
    execution.program = find_program("true");
    execution.bubblewrap = true;
    std::string problem = folder.path.empty() ? "cannot create a temporary folder" : std::string();
    if (problem.empty())
        problem = prepare_scratch(folder.path, settings, &execution.scratch);
    if (problem.empty() && execution.program.empty())
        problem = "no program 'true' to test it with";
    if (problem.empty()) {
        RunLimits limits;
        limits.wall_seconds = 10;
        limits.output_bytes = 4096;
        const RunResult probe = execute(execution, settings, limits);
        if (probe.outcome == RunResult::Outcome::Exited && probe.exit_code == 0) {
            support.bubblewrap = true;
            support.note = "inside bubblewrap: no network, read-only file system except the scratch folder, "
                           "own pid namespace";
        } else {
            // bubblewrap says why on its first line, e.g. "bwrap: No permissions to creating new namespace".
            std::string why = probe.output.substr(0, probe.output.find('\n'));
            problem = why.empty() ? probe.describe() : why;
        }
    }
    if (!support.bubblewrap)
        support.note = "bubblewrap cannot start a sandbox here (" + problem + "): resource limits only, no sandbox";
    known[key] = support;
    return support;
}

RunResult run_sandboxed(const std::vector<std::string>& argv, const SandboxSettings& settings, const RunLimits& limits)
{
    if (argv.empty() || argv.front().empty())
        throw std::invalid_argument("run_sandboxed: empty command line");
    Execution execution;
    execution.argv = argv;
    execution.program = find_program(argv.front());

    RunResult failed;
    failed.limits = limits;
    failed.outcome = RunResult::Outcome::CouldNotStart;
    if (execution.program.empty()) {
        failed.error = argv.front() + ": no such program";
        return failed;
    }
    if (std::string problem = prepare_scratch(settings.scratch_dir, settings, &execution.scratch); !problem.empty()) {
        failed.error = problem;
        return failed;
    }

    SandboxSupport support;
    if (settings.isolation == Isolation::Automatic)
        support = check_sandbox(settings);
    else
        support.note = "resource limits only, no sandbox (switched off)";
    execution.bubblewrap = support.bubblewrap;
    RunResult result = execute(execution, settings, limits);
    result.isolation_note = support.note;
    return result;
}

} // namespace grade
