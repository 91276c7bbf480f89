// run_sandboxed's processes, against sandbox_probe: a run ends whole, with what its program
// left behind, also when its caller dies at any moment; it holds no descriptor of its caller;
// and runs at the same time keep apart.
#include "sandboxed_run.h"

#include "sandboxed_run_test.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using namespace grade_test;
using grade::Isolation;
using Outcome = RunResult::Outcome;

namespace {

// The running processes' argument vectors by pid; zombies have none. A process that execs
// has none for a moment either (the kernel sets the new one up after dropping the old), so
// a scan can miss a process between two programs: wait only for a process's final program.
std::vector<std::pair<int, std::vector<std::string>>> running_processes()
{
    std::vector<std::pair<int, std::vector<std::string>>> found;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator("/proc", error)) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos || std::stoi(name) == getpid())
            continue;
        // Read with read(2): a process that exits meanwhile makes the read fail with ESRCH,
        // which std::filebuf would throw as an exception.
        std::string cmdline;
        const int fd = open((entry.path() / "cmdline").c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0)
            continue;
        char buffer[4096];
        for (ssize_t got; (got = read(fd, buffer, sizeof buffer)) > 0;)
            cmdline.append(buffer, size_t(got));
        close(fd);
        std::vector<std::string> argv;
        for (std::size_t begin = 0; begin < cmdline.size();) {
            const std::size_t end = std::min(cmdline.find('\0', begin), cmdline.size());
            argv.push_back(cmdline.substr(begin, end - begin));
            begin = end + 1;
        }
        if (!argv.empty())
            found.emplace_back(std::stoi(name), std::move(argv));
    }
    return found;
}

// Pids of running processes one of whose arguments contains `marker`.
std::vector<int> processes_with(const std::string& marker)
{
    std::vector<int> found;
    for (const auto& [pid, argv] : running_processes())
        if (std::any_of(argv.begin(), argv.end(),
                [&](const std::string& arg) { return arg.find(marker) != std::string::npos; }))
            found.push_back(pid);
    return found;
}

// Whether a process runs exactly `argv`.
bool process_running(const std::vector<std::string>& argv)
{
    const auto processes = running_processes();
    return std::any_of(processes.begin(), processes.end(), [&](const auto& process) { return process.second == argv; });
}

// Killed processes may take a moment to disappear, long on a loaded machine: up to 10 s.
std::vector<int> leftovers(const std::string& marker)
{
    std::vector<int> found = processes_with(marker);
    for (int round = 0; round < 200 && !found.empty(); ++round) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        found = processes_with(marker);
    }
    return found;
}

std::string unique_marker(const std::string& test)
{
    return "sandbox-probe-marker-" + test + "-" + std::to_string(getpid());
}

} // namespace

TEST(SandboxedRun, BoundsAForkStormAndLeavesNoProcessBehind)
{
    const SandboxSettings settings = settings_for("BoundsAForkStormAndLeavesNoProcessBehind", 4);
    RunLimits limits = small_limits();
    limits.wall_seconds = 2;
    const std::string marker = unique_marker("fork-storm");
    const RunResult storm = grade::run_sandboxed({ probe, "fork-storm", marker }, settings, limits);
    EXPECT_EQ(storm.outcome, Outcome::WallTimeLimit) << summary(storm);

    // The probe says how many of its processes ran when fork first failed.
    const std::string failed = "fork failed at ";
    const auto at = storm.output.find(failed);
    ASSERT_NE(at, std::string::npos) << "the process limit never stopped the storm; " << summary(storm);
    const int processes = std::stoi(storm.output.substr(at + failed.size()));
    std::cout << "fork storm: fork failed at " << processes << " processes (limit " << limits.max_processes << "), run "
              << storm.describe() << " after " << storm.wall_seconds << " s\n";
    EXPECT_LE(processes, limits.max_processes) << summary(storm);
    EXPECT_GE(processes, limits.max_processes / 2) << "the limit struck far too early; " << summary(storm);

    const std::vector<int> left = leftovers(marker);
    EXPECT_TRUE(left.empty()) << left.size() << " probe processes still run, e.g. pid " << left.front();

    // The storm leaves nothing that stops the next run.
    const RunResult next = grade::run_sandboxed({ probe, "exit", "0" }, settings, small_limits());
    EXPECT_EQ(next.outcome, Outcome::Exited) << summary(next);
    EXPECT_EQ(next.exit_code, 0) << summary(next);
}

TEST(SandboxedRun, KillsWhatAProgramLeftBehindWhenItExits)
{
    const std::string marker = unique_marker("leave-child");
    const RunResult result = grade::run_sandboxed(
        { probe, "leave-child", marker }, settings_for("KillsWhatAProgramLeftBehindWhenItExits", 5), small_limits());
    EXPECT_EQ(result.outcome, Outcome::Exited) << summary(result);
    EXPECT_EQ(result.exit_code, 0) << summary(result);
    EXPECT_NE(result.output.find("left a child behind"), std::string::npos) << summary(result);
    // It returns without waiting for the child (which holds the output pipe) to end by itself.
    EXPECT_LT(result.wall_seconds, 2.0) << summary(result);
    const std::vector<int> left = leftovers(marker);
    EXPECT_TRUE(left.empty()) << "the child the probe left, pid " << left.front() << ", still runs";
}

TEST(SandboxedRun, TheRunDiesWithItsCaller)
{
    for (const Isolation isolation : { Isolation::Automatic, Isolation::LimitsOnly }) {
        const bool limits_only = isolation == Isolation::LimitsOnly;
        SandboxSettings settings = settings_for("TheRunDiesWithItsCaller", 18);
        settings.isolation = isolation;
        const std::string marker = unique_marker(limits_only ? "orphaned-unsandboxed" : "orphaned");
        // A caller that is killed while its program runs (the probe leaves a child, then sleeps).
        const pid_t caller = fork();
        ASSERT_GE(caller, 0);
        if (caller == 0) {
            RunLimits limits = small_limits();
            limits.wall_seconds = 60;
            grade::run_sandboxed(
                { "sh", "-c", probe + " leave-child " + marker + "; exec " + probe + " sleep " + marker }, settings,
                limits);
            _exit(0);
        }
        // Killed once the sleeping probe runs: the shell before it carries the same words in
        // its command line, but vanishes from a scan while it execs the probe. Starting
        // bubblewrap, sh and the probe takes tens of milliseconds, seconds on a loaded
        // machine: up to 20 s.
        const std::vector<std::string> sleeper = { probe, "sleep", marker };
        for (int round = 0; round < 1000 && !process_running(sleeper); ++round)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        EXPECT_TRUE(process_running(sleeper)) << "the probe never started";
        kill(caller, SIGKILL);
        waitpid(caller, nullptr, 0);
        const std::vector<int> left = leftovers(marker);
        EXPECT_TRUE(left.empty()) << left.size() << " processes outlived their caller"
                                  << (limits_only ? " without" : " in") << " the sandbox, e.g. pid " << left.front();
    }
}

TEST(SandboxedRun, TheRunDiesWithACallerKilledDuringItsSetup)
{
    // bubblewrap's --die-with-parent takes effect only after its setup; the monitor covers
    // the time before. Killed at several moments of the first few milliseconds.
    for (int delay_ms = 0; delay_ms <= 30; delay_ms += 3) {
        const std::string marker = unique_marker("early-" + std::to_string(delay_ms));
        const pid_t caller = fork();
        ASSERT_GE(caller, 0);
        if (caller == 0) {
            RunLimits limits = small_limits();
            limits.wall_seconds = 60;
            grade::run_sandboxed(
                { probe, "sleep", marker }, settings_for("TheRunDiesWithACallerKilledDuringItsSetup", 19), limits);
            _exit(0);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
        kill(caller, SIGKILL);
        waitpid(caller, nullptr, 0);
        const std::vector<int> left = leftovers(marker);
        EXPECT_TRUE(left.empty()) << left.size() << " processes outlived a caller killed after " << delay_ms
                                  << " ms, e.g. pid " << left.front();
    }
}

// A run whose program waits until the test creates `stop` in its scratch folder, in a
// thread of its own; `running` appears there once the program has started.
struct StoppableRun {
    SandboxSettings settings;
    RunResult result;
    std::atomic<bool> done { false };
    std::thread thread;

    StoppableRun(const std::string& test, unsigned user)
        : settings(settings_for(test, user))
    {
        RunLimits limits = small_limits();
        limits.cpu_seconds = limits.wall_seconds = 120;
        thread = std::thread([this, limits] {
            result = grade::run_sandboxed(
                { "sh", "-c", "touch running; while [ ! -e stop ]; do sleep 0.02; done; echo stopped" }, settings,
                limits);
            done = true;
        });
    }
    // Starting bubblewrap and sh takes tens of milliseconds, seconds on a loaded machine:
    // up to 20 s.
    bool wait_until_running() const
    {
        for (int round = 0; round < 1000 && !fs::exists(settings.scratch_dir / "running"); ++round)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        return fs::exists(settings.scratch_dir / "running");
    }
    void stop()
    {
        std::ofstream(settings.scratch_dir / "stop").put('\n');
        thread.join();
    }
};

TEST(SandboxedRun, ARunHoldsNoDescriptorOfItsCaller)
{
    // A pipe the caller has open when the run starts (close-on-exec, as careful code opens
    // every descriptor, and as another thread's run has its pipes open while it starts):
    // once the caller closes its writing end, the reader must see the end at once, which it
    // does not while a process of the run holds a copy of that end.
    int ends[2];
    ASSERT_EQ(pipe2(ends, O_CLOEXEC), 0);
    StoppableRun run("ARunHoldsNoDescriptorOfItsCaller", 22);
    ASSERT_TRUE(run.wait_until_running()) << "the program never started";
    close(ends[1]);
    pollfd reader { ends[0], POLLIN, 0 };
    EXPECT_EQ(poll(&reader, 1, 0), 1);
    EXPECT_NE(reader.revents & POLLHUP, 0) << "a process of the run holds the pipe's writing end";
    close(ends[0]);
    run.stop();
    EXPECT_EQ(run.result.outcome, Outcome::Exited) << summary(run.result);
}

TEST(SandboxedRun, RunsAtTheSameTimeDoNotDisturbEachOther)
{
    // A long run, and short runs beside it, each in a thread of this process, as a grader
    // grading several submissions at once runs them: every short run ends on its own, with
    // its own status, while the long one still runs; the long one ends as asked, with its
    // own output.
    StoppableRun long_run("RunsAtTheSameTimeDoNotDisturbEachOther", 24);
    ASSERT_TRUE(long_run.wait_until_running()) << "the long run never started";
    constexpr int short_runs = 4;
    std::vector<RunResult> results(short_runs);
    std::vector<std::thread> threads;
    for (int i = 0; i < short_runs; ++i)
        threads.emplace_back([&, i] {
            const SandboxSettings settings
                = settings_for("RunsAtTheSameTimeDoNotDisturbEachOther" + std::to_string(i), unsigned(25 + i));
            results[std::size_t(i)]
                = grade::run_sandboxed({ probe, "exit", std::to_string(10 + i) }, settings, small_limits());
        });
    for (std::thread& thread : threads)
        thread.join();
    for (int i = 0; i < short_runs; ++i) {
        EXPECT_EQ(results[std::size_t(i)].outcome, Outcome::Exited)
            << "short run " << i << ": " << summary(results[std::size_t(i)]);
        EXPECT_EQ(results[std::size_t(i)].exit_code, 10 + i)
            << "short run " << i << ": " << summary(results[std::size_t(i)]);
    }
    EXPECT_FALSE(long_run.done) << "the long run ended before it was asked to: " << summary(long_run.result);
    long_run.stop();
    EXPECT_EQ(long_run.result.outcome, Outcome::Exited) << summary(long_run.result);
    EXPECT_EQ(long_run.result.output, "stopped\n") << summary(long_run.result);
}

TEST(SandboxedRun, WithoutTheSandboxTheLimitsStillHold)
{
    SandboxSettings settings = settings_for("WithoutTheSandboxTheLimitsStillHold", 15);
    settings.isolation = Isolation::LimitsOnly;
    RunLimits limits = small_limits();
    limits.wall_seconds = 2;
    const std::string marker = unique_marker("unsandboxed-fork-storm");
    const RunResult storm = grade::run_sandboxed({ probe, "fork-storm", marker }, settings, limits);
    EXPECT_FALSE(storm.sandboxed);
    EXPECT_NE(storm.isolation_note.find("no sandbox"), std::string::npos) << storm.isolation_note;
    EXPECT_EQ(storm.outcome, Outcome::WallTimeLimit) << summary(storm);
    const std::string failed = "fork failed at ";
    const auto at = storm.output.find(failed);
    ASSERT_NE(at, std::string::npos) << "the process limit never stopped the storm; " << summary(storm);
    EXPECT_LE(std::stoi(storm.output.substr(at + failed.size())), limits.max_processes) << summary(storm);
    const std::vector<int> left = leftovers(marker);
    EXPECT_TRUE(left.empty()) << left.size() << " probe processes still run, e.g. pid " << left.front();

    const RunResult crash = grade::run_sandboxed({ probe, "segfault" }, settings, limits);
    EXPECT_EQ(crash.outcome, Outcome::Signaled) << summary(crash);
    EXPECT_EQ(crash.signal, SIGSEGV) << summary(crash);
}
