// run_sandboxed against sandbox_probe, a program that misbehaves on purpose: every limit
// ends its run within seconds, with the outcome and the reason a student would read.
#include "sandboxed_run.h"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using grade::Isolation;
using grade::RunLimits;
using grade::RunResult;
using grade::SandboxSettings;
using Outcome = RunResult::Outcome;

namespace {

const std::string probe = SANDBOX_PROBE_PATH;

// A fresh scratch folder per test, and a sandbox user of its own, so that tests running at
// the same time neither share a process budget nor kill each other's processes.
SandboxSettings settings_for(const std::string& test, unsigned user)
{
    const fs::path scratch = fs::path(GRADE_TEST_SCRATCH_DIR) / "sandboxed_run" / test;
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    SandboxSettings settings;
    settings.scratch_dir = scratch;
    settings.sandbox_uid = settings.sandbox_gid = 99900 + user;
    // The probe's folder stays readable also where the build lies under /tmp (which the
    // sandbox replaces by an empty one) and a shell, not the probe, is the program run.
    settings.readable_paths = { fs::path(probe).parent_path() };
    return settings;
}

// Small limits, so that each run that hits one ends within a few seconds.
RunLimits small_limits()
{
    RunLimits limits;
    limits.cpu_seconds = 5;
    limits.wall_seconds = 5;
    limits.memory_bytes = std::size_t(256) << 20;
    limits.output_bytes = std::size_t(64) << 10;
    limits.file_bytes = std::size_t(1) << 20;
    limits.max_processes = 32;
    return limits;
}

std::string summary(const RunResult& result)
{
    std::ostringstream out;
    out << "run " << result.describe() << " after " << result.wall_seconds << " s (cpu " << result.cpu_seconds
        << " s, peak " << result.peak_memory_bytes << " bytes, " << result.isolation_note << "); output:\n"
        << result.output.substr(0, 2000);
    return out.str();
}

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

bool sandboxed_here(const SandboxSettings& settings)
{
    return grade::check_sandbox(settings).bubblewrap;
}

} // namespace

TEST(SandboxedRun, ReportsTheIsolation)
{
    const SandboxSettings settings = settings_for("ReportsTheIsolation", 1);
    const grade::SandboxSupport support = grade::check_sandbox(settings);
    std::cout << "isolation here: " << support.note << "\n";
    RecordProperty("isolation", support.note);
    const RunResult result = grade::run_sandboxed({ probe, "exit", "0" }, settings, small_limits());
    EXPECT_EQ(result.sandboxed, support.bubblewrap) << summary(result);
    EXPECT_EQ(result.isolation_note, support.note) << summary(result);
    EXPECT_FALSE(support.note.empty());
}

TEST(SandboxedRun, ReportsTheExitStatus)
{
    const RunResult result
        = grade::run_sandboxed({ probe, "exit", "3" }, settings_for("ReportsTheExitStatus", 2), small_limits());
    EXPECT_EQ(result.outcome, Outcome::Exited) << summary(result);
    EXPECT_EQ(result.exit_code, 3) << summary(result);
    EXPECT_EQ(result.describe(), "exited with status 3");
}

TEST(SandboxedRun, AProgramUnderTmpStillRuns)
{
    // The sandbox replaces /tmp by an empty one; a program there (a build tree under /tmp)
    // must still be found and run, its folder readable again.
    const fs::path folder = fs::temp_directory_path() / ("cglib-sandbox-test-" + std::to_string(getpid()));
    fs::remove_all(folder);
    fs::create_directories(folder);
    const fs::path copy = folder / "probe";
    fs::copy_file(probe, copy);
    fs::permissions(copy,
        fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read
            | fs::perms::others_exec);
    fs::permissions(folder,
        fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read
            | fs::perms::others_exec);
    const RunResult result = grade::run_sandboxed(
        { copy.string(), "exit", "7" }, settings_for("AProgramUnderTmpStillRuns", 21), small_limits());
    fs::remove_all(folder);
    EXPECT_EQ(result.outcome, Outcome::Exited) << copy << ": " << summary(result);
    EXPECT_EQ(result.exit_code, 7) << copy << ": " << summary(result);
}

TEST(SandboxedRun, KillsASleeperAtTheWallTimeLimit)
{
    RunLimits limits = small_limits();
    limits.wall_seconds = 1;
    const RunResult result
        = grade::run_sandboxed({ probe, "sleep" }, settings_for("KillsASleeperAtTheWallTimeLimit", 3), limits);
    EXPECT_EQ(result.outcome, Outcome::WallTimeLimit) << summary(result);
    EXPECT_EQ(result.describe(), "killed after 1 s wall time");
    // Not before the limit, and not long after it (the caller's side looks every 20 ms).
    EXPECT_GE(result.wall_seconds, 1.0) << summary(result);
    EXPECT_LT(result.wall_seconds, 3.0) << summary(result);
}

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

TEST(SandboxedRun, AnAllocationStormRunsOutOfMemory)
{
    const RunLimits limits = small_limits();
    const RunResult result
        = grade::run_sandboxed({ probe, "allocate" }, settings_for("AnAllocationStormRunsOutOfMemory", 6), limits);
    EXPECT_EQ(result.outcome, Outcome::OutOfMemory) << summary(result);
    EXPECT_EQ(result.describe(), "ran out of memory (limit 256 MiB)");
    EXPECT_LE(result.peak_memory_bytes, limits.memory_bytes) << summary(result);
}

TEST(SandboxedRun, ASegfaultIsACrash)
{
    const RunResult result
        = grade::run_sandboxed({ probe, "segfault" }, settings_for("ASegfaultIsACrash", 7), small_limits());
    EXPECT_EQ(result.outcome, Outcome::Signaled) << summary(result);
    EXPECT_EQ(result.signal, SIGSEGV) << summary(result);
    EXPECT_EQ(result.describe(), "crashed (SIGSEGV)");
}

TEST(SandboxedRun, CapsEndlessOutput)
{
    const RunLimits limits = small_limits();
    const RunResult result = grade::run_sandboxed({ probe, "print" }, settings_for("CapsEndlessOutput", 8), limits);
    EXPECT_EQ(result.outcome, Outcome::OutputLimit) << summary(result);
    EXPECT_TRUE(result.output_truncated);
    EXPECT_EQ(result.describe(), "printed more than 64 KiB");
    EXPECT_EQ(result.output.rfind("line 0 of endless output\nline 1 of endless output\n", 0), 0u) << summary(result);
    const std::string mark = "\n[output cut off after 64 KiB]\n";
    ASSERT_EQ(result.output.size(), limits.output_bytes + mark.size());
    EXPECT_EQ(result.output.substr(limits.output_bytes), mark);
    // Stopped at the cap, not at the wall time limit.
    EXPECT_LT(result.wall_seconds, limits.wall_seconds) << summary(result);
}

TEST(SandboxedRun, StopsASpinnerAtTheCpuTimeLimit)
{
    RunLimits limits = small_limits();
    limits.cpu_seconds = 1;
    // On a busy machine the spinner gets a fraction of a core: plenty of wall time, so that
    // only the CPU limit can stop it.
    limits.wall_seconds = 20;
    const RunResult result
        = grade::run_sandboxed({ probe, "spin" }, settings_for("StopsASpinnerAtTheCpuTimeLimit", 9), limits);
    EXPECT_EQ(result.outcome, Outcome::CpuTimeLimit) << summary(result);
    EXPECT_EQ(result.describe(), "exceeded the CPU time limit of 1 s");
    // The CPU time reaches the caller (through bubblewrap, too). It may read below the limit
    // that stopped the program: RLIMIT_CPU compares the tick-sampled user + system time,
    // getrusage reports them scaled to the scheduler's exact run time, and ticks overcharge
    // a process that shares its core. On this machine under load: 0.86-1.0 s for the 1 s
    // limit, with or without bubblewrap.
    EXPECT_GT(result.cpu_seconds, 0.5) << summary(result);
}

TEST(SandboxedRun, StopsAFileAtTheFileSizeLimit)
{
    const RunResult result = grade::run_sandboxed(
        { probe, "big-file", "big.txt" }, settings_for("StopsAFileAtTheFileSizeLimit", 10), small_limits());
    EXPECT_EQ(result.outcome, Outcome::FileSizeLimit) << summary(result);
    EXPECT_EQ(result.describe(), "tried to write a file larger than 1 MiB");
}

TEST(SandboxedRun, TheScratchFolderIsWritable)
{
    const SandboxSettings settings = settings_for("TheScratchFolderIsWritable", 11);
    const RunResult result = grade::run_sandboxed({ probe, "write", "result.txt" }, settings, small_limits());
    EXPECT_EQ(result.outcome, Outcome::Exited) << summary(result);
    EXPECT_EQ(result.exit_code, 0) << summary(result);
    EXPECT_TRUE(fs::exists(settings.scratch_dir / "result.txt")) << summary(result);
}

TEST(SandboxedRun, WritingOutsideTheScratchFolderFails)
{
    const SandboxSettings settings = settings_for("WritingOutsideTheScratchFolderFails", 12);
    if (!sandboxed_here(settings))
        GTEST_SKIP() << "no bubblewrap sandbox here (" << grade::check_sandbox(settings).note
                     << "), so nothing keeps the program inside its scratch folder";
    // Beside the scratch folder, in a folder the sandbox user could write to were it not for
    // the read-only file system.
    const fs::path outside_dir = settings.scratch_dir.parent_path() / "outside";
    fs::create_directories(outside_dir);
    fs::permissions(outside_dir, fs::perms::all);
    const fs::path outside = outside_dir / ("written-" + std::to_string(getpid()) + ".txt");
    fs::remove(outside);
    const RunResult result = grade::run_sandboxed({ probe, "write", outside.string() }, settings, small_limits());
    EXPECT_EQ(result.outcome, Outcome::Exited) << summary(result);
    EXPECT_EQ(result.exit_code, 1) << summary(result);
    EXPECT_NE(result.output.find("Read-only file system"), std::string::npos) << summary(result);
    EXPECT_FALSE(fs::exists(outside)) << outside << " appeared; " << summary(result);

    // /tmp inside is the sandbox's own.
    const fs::path in_tmp = fs::path("/tmp") / ("sandbox-probe-" + std::to_string(getpid()) + ".txt");
    const RunResult tmp = grade::run_sandboxed({ probe, "write", in_tmp.string() }, settings, small_limits());
    EXPECT_EQ(tmp.exit_code, 0) << summary(tmp);
    EXPECT_FALSE(fs::exists(in_tmp)) << in_tmp << " appeared outside the sandbox";
}

TEST(SandboxedRun, HiddenFoldersLookEmpty)
{
    SandboxSettings settings = settings_for("HiddenFoldersLookEmpty", 13);
    if (!sandboxed_here(settings))
        GTEST_SKIP() << "no bubblewrap sandbox here (" << grade::check_sandbox(settings).note << ")";
    const fs::path secret_dir = settings.scratch_dir.parent_path() / "hidden";
    fs::create_directories(secret_dir);
    fs::permissions(secret_dir, fs::perms::all);
    std::ofstream(secret_dir / "solution.cpp") << "the reference solution\n";
    settings.hidden_paths = { secret_dir };
    const RunResult result
        = grade::run_sandboxed({ "sh", "-c", "ls -A " + secret_dir.string() + " | wc -l" }, settings, small_limits());
    EXPECT_EQ(result.outcome, Outcome::Exited) << summary(result);
    EXPECT_EQ(result.output, "0\n") << summary(result);
}

TEST(SandboxedRun, TheNetworkIsUnreachable)
{
    const SandboxSettings settings = settings_for("TheNetworkIsUnreachable", 14);
    if (!sandboxed_here(settings))
        GTEST_SKIP() << "no bubblewrap sandbox here (" << grade::check_sandbox(settings).note << ")";
    // A listener on this machine's loopback, which a program outside the sandbox reaches.
    const int listener = socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(listener, 0);
    sockaddr_in address {};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(bind(listener, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
    ASSERT_EQ(listen(listener, 4), 0);
    socklen_t length = sizeof address;
    ASSERT_EQ(getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length), 0);
    const std::string port = std::to_string(ntohs(address.sin_port));

    SandboxSettings unsandboxed = settings;
    unsandboxed.isolation = Isolation::LimitsOnly;
    const RunResult outside = grade::run_sandboxed({ probe, "connect", port }, unsandboxed, small_limits());
    EXPECT_EQ(outside.exit_code, 0) << "the listener is not reachable even without the sandbox; " << summary(outside);
    const RunResult inside = grade::run_sandboxed({ probe, "connect", port }, settings, small_limits());
    EXPECT_EQ(inside.outcome, Outcome::Exited) << summary(inside);
    EXPECT_EQ(inside.exit_code, 1) << "the sandbox reached 127.0.0.1:" << port << "; " << summary(inside);
    close(listener);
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

TEST(SandboxedRun, FallsBackToTheLimitsWhenBubblewrapCannotStart)
{
    // A "bubblewrap" that fails, as bwrap does where user namespaces are not allowed.
    SandboxSettings settings = settings_for("FallsBackToTheLimitsWhenBubblewrapCannotStart", 20);
    settings.bwrap_program = grade::find_program("false");
    ASSERT_FALSE(settings.bwrap_program.empty());
    EXPECT_FALSE(grade::check_sandbox(settings).bubblewrap);
    const RunResult result = grade::run_sandboxed({ probe, "exit", "3" }, settings, small_limits());
    EXPECT_EQ(result.outcome, Outcome::Exited) << summary(result);
    EXPECT_EQ(result.exit_code, 3) << summary(result);
    EXPECT_FALSE(result.sandboxed);
    EXPECT_EQ(result.isolation_note,
        "bubblewrap cannot start a sandbox here (exited with status 1): resource limits only, no sandbox");

    settings.bwrap_program = "/nonexistent/bwrap";
    const RunResult without = grade::run_sandboxed({ probe, "exit", "0" }, settings, small_limits());
    EXPECT_EQ(without.exit_code, 0) << summary(without);
    EXPECT_FALSE(without.sandboxed);
    EXPECT_EQ(without.isolation_note,
        "/nonexistent/bwrap is not installed (Debian package bubblewrap): resource limits only, no sandbox");
}

TEST(SandboxedRun, AMissingProgramCouldNotStart)
{
    const SandboxSettings settings = settings_for("AMissingProgramCouldNotStart", 16);
    const RunResult result = grade::run_sandboxed({ "/nonexistent/program" }, settings, small_limits());
    EXPECT_EQ(result.outcome, Outcome::CouldNotStart);
    EXPECT_EQ(result.describe(), "could not be started: /nonexistent/program: no such program");
}

TEST(SandboxedRun, AMissingScratchFolderCouldNotStart)
{
    SandboxSettings settings;
    settings.scratch_dir = fs::path(GRADE_TEST_SCRATCH_DIR) / "sandboxed_run" / "does-not-exist";
    const RunResult result = grade::run_sandboxed({ probe, "exit", "0" }, settings, small_limits());
    EXPECT_EQ(result.outcome, Outcome::CouldNotStart);
    EXPECT_NE(result.error.find("the scratch folder does not exist"), std::string::npos) << result.error;
}

TEST(SandboxedRun, AnEmptyCommandLineThrows)
{
    EXPECT_THROW(
        grade::run_sandboxed({}, settings_for("AnEmptyCommandLineThrows", 17), small_limits()), std::invalid_argument);
}

TEST(SandboxedRun, DescribesEachOutcomeInOneLine)
{
    RunResult result;
    result.limits = RunLimits {}; // 60 s CPU, 120 s wall, 2 GiB, 1 MiB output, 64 MiB files
    const auto describe = [&](Outcome outcome) {
        result.outcome = outcome;
        return result.describe();
    };
    EXPECT_EQ(describe(Outcome::CpuTimeLimit), "exceeded the CPU time limit of 60 s");
    EXPECT_EQ(describe(Outcome::WallTimeLimit), "killed after 120 s wall time");
    EXPECT_EQ(describe(Outcome::OutOfMemory), "ran out of memory (limit 2 GiB)");
    EXPECT_EQ(describe(Outcome::OutputLimit), "printed more than 1 MiB");
    EXPECT_EQ(describe(Outcome::FileSizeLimit), "tried to write a file larger than 64 MiB");
    result.signal = SIGABRT;
    EXPECT_EQ(describe(Outcome::Signaled), "crashed (SIGABRT)");
    result.signal = SIGTERM;
    EXPECT_EQ(describe(Outcome::Signaled), "was ended by SIGTERM");
    result.exit_code = 0;
    EXPECT_EQ(describe(Outcome::Exited), "exited with status 0");
}

TEST(SandboxedRun, FormatsByteCounts)
{
    EXPECT_EQ(grade::format_bytes(std::size_t(2) << 30), "2 GiB");
    EXPECT_EQ(grade::format_bytes(std::size_t(1) << 20), "1 MiB");
    EXPECT_EQ(grade::format_bytes(1536), "1.5 KiB");
    EXPECT_EQ(grade::format_bytes(1023), "1023 bytes");
    EXPECT_EQ(grade::format_bytes(1), "1 byte");
}
