// Internal to run_sandboxed (sandboxed_run.cpp, sandbox_monitor.cpp): the monitor process
// between the caller and the program, what it is given before it forks, and what it and the
// program's side report back.
#pragma once

#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>

#include <utility>
#include <vector>

namespace grade::monitor {

// What happens between fork and exec, prepared beforehand: after fork only async-signal-safe
// calls are allowed (the caller may have threads).
struct ChildPlan {
    const char* path = nullptr;
    std::vector<char*> argv;
    std::vector<char*> envp;
    const char* working_dir = nullptr;
    int output_fd = -1;
    int null_fd = -1;
    int error_fd = -1; // the program's side reports a failure before exec here
    int report_fd = -1; // the monitor reports to the caller here
    pid_t caller = 0;
    std::vector<std::pair<int, rlimit>> limits;
    bool change_user = false;
    uid_t uid = 0;
    gid_t gid = 0;
};

// Why the program did not start, sent through error_fd.
enum class ChildStep : int { Redirect, Limit, User, WorkingDir, Exec };
struct ChildFailure {
    ChildStep step;
    int error;
};

// What the monitor sends the caller: the program's pid, its end, and at last the resources
// that it and every process it started used.
struct Report {
    enum Kind : int { Started, Ended, Finished } kind;
    int value; // Started: the pid (or -errno); Ended: the wait status
    long cpu_microseconds;
    long peak_rss_kib;
};

// The signal by which the caller asks the monitor to stop the run.
constexpr int stop_signal = SIGUSR1;

// Starts the program of `plan`, reaps and kills what it leaves behind, and reports to the
// caller through plan.report_fd; never returns (sandbox_monitor.cpp says why it is needed).
[[noreturn]] void run_monitor(const ChildPlan& plan);

// Reads one report; false at EOF or on an error.
bool read_report(int fd, Report* report);

} // namespace grade::monitor
