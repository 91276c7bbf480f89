// Internal to the tests: cg as a child process that a test can signal and wait for with a
// deadline, so that a job that should have been refused fails its test instead of running
// for hours.
#pragma once

#include "test_support.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace cglib_test {

/// cg started as `environment cg arguments` by /bin/sh (both shell-quoted where needed;
/// `environment` e.g. "CGLIB_MAX_WORK=1000" or empty), with SIGINT at its default action
/// whatever the test runner does with it, and standard output and error into `log`.
/// Killed when destroyed if it still runs.
class CgProcess
{
public:
    CgProcess(const std::string& arguments, const std::filesystem::path& log, const std::string& environment = "")
        : m_log(log)
    {
        const std::string command
            = environment + " exec '" + CGLIB_CG_PATH + "' " + arguments + " >'" + log.string() + "' 2>&1";
        posix_spawnattr_t attributes;
        posix_spawnattr_init(&attributes);
        sigset_t defaults;
        sigemptyset(&defaults);
        sigaddset(&defaults, SIGINT);
        posix_spawnattr_setsigdefault(&attributes, &defaults);
        posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
        const char* argv[] = { "sh", "-c", command.c_str(), nullptr };
        if (posix_spawn(&m_pid, "/bin/sh", nullptr, &attributes, const_cast<char* const*>(argv), environ) != 0)
            m_pid = -1;
        posix_spawnattr_destroy(&attributes);
    }
    ~CgProcess()
    {
        if (m_pid > 0 && !m_done) {
            ::kill(m_pid, SIGKILL);
            ::waitpid(m_pid, nullptr, 0);
        }
    }
    CgProcess(const CgProcess&) = delete;
    CgProcess& operator=(const CgProcess&) = delete;

    bool started() const { return m_pid > 0; }
    pid_t pid() const { return m_pid; }

    /// Waits until cg ends, or kills it after `seconds`. Its exit status; -1 if it was ended
    /// by a signal (also the deadline's: then `timed_out()`).
    int wait(double seconds)
    {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (!m_done && m_pid > 0) {
            int status = 0;
            if (::waitpid(m_pid, &status, WNOHANG) == m_pid) {
                m_done = true;
                m_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            } else if (std::chrono::steady_clock::now() > deadline) {
                ::kill(m_pid, SIGKILL);
                ::waitpid(m_pid, nullptr, 0);
                m_done = true;
                m_timed_out = true;
            } else {
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
        }
        return m_status;
    }
    bool timed_out() const { return m_timed_out; }

    /// True once the log holds `text`; false if cg ended or `seconds` passed first.
    bool wait_for_output(const std::string& text, double seconds)
    {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (std::chrono::steady_clock::now() < deadline) {
            if (output().find(text) != std::string::npos)
                return true;
            int status = 0;
            if (::waitpid(m_pid, &status, WNOHANG) == m_pid) {
                m_done = true;
                m_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
                return output().find(text) != std::string::npos;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        return false;
    }

    /// What cg has written so far.
    std::string output() const
    {
        std::ifstream file(m_log, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    }

private:
    std::filesystem::path m_log;
    pid_t m_pid = -1;
    bool m_done = false;
    bool m_timed_out = false;
    int m_status = -1;
};

/// `run_cg`, but cg is killed after `seconds` (exit code -1, and the output says so).
inline CommandResult run_cg_within(const std::string& arguments, double seconds, const std::string& environment = "")
{
    // Next to the test's scratch folder, which stays the test's own.
    static int runs = 0;
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path log = std::filesystem::path(CGLIB_TEST_SCRATCH_DIR)
        / (std::string(test->test_suite_name()) + "." + test->name() + "." + std::to_string(++runs) + ".log");
    CgProcess process(arguments, log, environment);
    CommandResult result;
    result.exit_code = process.wait(seconds);
    result.output = process.output();
    if (process.timed_out())
        result.output += "\n[still running after " + std::to_string(seconds) + " s: killed]";
    return result;
}

/// The lines of cg's `output`, without their newlines.
inline std::vector<std::string> lines_of(const std::string& output)
{
    std::vector<std::string> lines;
    std::string::size_type start = 0, end;
    while ((end = output.find('\n', start)) != std::string::npos) {
        lines.push_back(output.substr(start, end - start));
        start = end + 1;
    }
    if (start < output.size())
        lines.push_back(output.substr(start));
    return lines;
}

} // namespace cglib_test
