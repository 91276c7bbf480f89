// run_sandboxed against sandbox_probe, a program that misbehaves on purpose: every limit
// ends its run within seconds, with the outcome and the reason a student would read. What
// becomes of a run's processes: sandboxed_run_processes_test.cpp.
#include "sandboxed_run.h"

#include "sandboxed_run_test.h"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <csignal>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

using namespace grade_test;
using grade::Isolation;
using Outcome = RunResult::Outcome;

namespace {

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
