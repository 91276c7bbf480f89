// The monitor process of a sandboxed run and the program's side of the fork: the limits,
// user and working folder set before exec, and the reaping and killing of everything the run
// starts.
#include "sandbox_monitor.h"

#include <algorithm>
#include <cerrno>
#include <iterator>

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace grade::monitor {
namespace {

void send_report(int fd, const Report& report)
{
    // Smaller than PIPE_BUF, so written whole.
    while (write(fd, &report, sizeof report) < 0 && errno == EINTR) { }
}

[[noreturn]] void fail_in_child(int fd, ChildStep step)
{
    const ChildFailure failure { step, errno };
    [[maybe_unused]] ssize_t written = write(fd, &failure, sizeof failure);
    _exit(127);
}

// The program's side: limits, user, working directory, then exec.
[[noreturn]] void run_program(const ChildPlan& plan)
{
    // Its own process group, so that the monitor can kill everything it starts at once.
    setpgid(0, 0);
    // Ignored signals stay ignored across exec, and so does the signal mask: give the
    // program the defaults.
    for (int signal = 1; signal < NSIG; ++signal)
        ::signal(signal, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    if (dup2(plan.null_fd, 0) < 0 || dup2(plan.output_fd, 1) < 0 || dup2(plan.output_fd, 2) < 0)
        fail_in_child(plan.error_fd, ChildStep::Redirect);
    // No other descriptor of the caller reaches the program.
    close_range(3, ~0U, CLOSE_RANGE_CLOEXEC);

    for (const auto& [resource, limit] : plan.limits)
        if (setrlimit(resource, &limit) != 0)
            fail_in_child(plan.error_fd, ChildStep::Limit);
    if (plan.change_user) {
        if (setgroups(0, nullptr) != 0 || setgid(plan.gid) != 0 || setuid(plan.uid) != 0)
            fail_in_child(plan.error_fd, ChildStep::User);
    }
    // After the change of user, which clears it.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (chdir(plan.working_dir) != 0)
        fail_in_child(plan.error_fd, ChildStep::WorkingDir);
    execve(plan.path, plan.argv.data(), plan.envp.data());
    fail_in_child(plan.error_fd, ChildStep::Exec);
}

// Kills the monitor's children. As the monitor is a subreaper, every process of the run
// whose parent has died comes to it, so repeating this until none is left ends them all.
void kill_children()
{
    const int fd = open("/proc/thread-self/children", O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return;
    char text[4096];
    long pid = 0;
    ssize_t count;
    while ((count = read(fd, text, sizeof text)) > 0) {
        for (ssize_t i = 0; i < count; ++i) {
            if (text[i] >= '0' && text[i] <= '9') {
                pid = pid * 10 + (text[i] - '0');
            } else if (pid > 0) {
                kill(pid_t(pid), SIGKILL);
                pid = 0;
            }
        }
    }
    if (pid > 0)
        kill(pid_t(pid), SIGKILL);
    close(fd);
}

// Closes every descriptor above standard error but the run's own. The monitor never execs,
// so O_CLOEXEC does not close what it inherited: without this, a monitor forked while
// another thread of the caller sets up a run would hold that run's pipes open, and that run
// would see no end of its output (nor of its start) until this one had ended.
void close_other_descriptors(const ChildPlan& plan)
{
    int keep[] = { plan.output_fd, plan.null_fd, plan.error_fd, plan.report_fd };
    std::sort(std::begin(keep), std::end(keep));
    unsigned next = 3;
    for (const int fd : keep) {
        if (fd < 0)
            continue;
        if (unsigned(fd) > next)
            close_range(next, unsigned(fd) - 1, 0);
        next = std::max(next, unsigned(fd) + 1);
    }
    close_range(next, ~0U, 0);
}

} // namespace

// The monitor: starts the program, reaps it and every process it leaves behind, kills
// those, and adds up what they used. It is what makes a run end whole:
// - bubblewrap exits before it reaps the pid namespace's init, and with it the program's
//   CPU time, which the monitor, as a subreaper, reaps instead;
// - bubblewrap's --die-with-parent takes effect only once its setup is done; a caller that
//   dies before would leave the sandbox running, but the monitor outlives the caller long
//   enough to kill it (the caller's death reaches it as SIGTERM);
// - without bubblewrap, a process that leaves the program's process group still ends up
//   as the monitor's child.
[[noreturn]] void run_monitor(const ChildPlan& plan)
{
    close_other_descriptors(plan);
    // Events arrive as signals, taken with sigwaitinfo: blocked from here on, so none is lost.
    sigset_t events;
    sigemptyset(&events);
    for (int signal : { SIGCHLD, SIGTERM, stop_signal })
        sigaddset(&events, signal);
    sigprocmask(SIG_BLOCK, &events, nullptr);
    // A caller that is gone must not end the monitor through its report pipe.
    ::signal(SIGPIPE, SIG_IGN);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != plan.caller)
        _exit(1);
    prctl(PR_SET_CHILD_SUBREAPER, 1);
    // A process group of its own: a terminal's Ctrl-C to the caller does not reach it.
    setpgid(0, 0);

    const pid_t program = fork();
    if (program == 0)
        run_program(plan);
    send_report(plan.report_fd, { Report::Started, program < 0 ? -errno : int(program), 0, 0 });
    if (program < 0)
        _exit(1);
    // The caller reads EOF on these once the program's side has closed them all.
    close(plan.output_fd);
    close(plan.error_fd);
    close(plan.null_fd);

    long cpu_microseconds = 0, peak_rss_kib = 0;
    bool ended = false, stopping = false;
    for (;;) {
        // Reap whatever has ended.
        for (;;) {
            siginfo_t info {};
            if (waitid(P_ALL, 0, &info, WEXITED | WNOHANG | WNOWAIT) != 0) {
                if (errno == EINTR)
                    continue;
                // ECHILD: nothing of the run is left.
                send_report(plan.report_fd, { Report::Finished, 0, cpu_microseconds, peak_rss_kib });
                _exit(0);
            }
            if (info.si_pid == 0)
                break;
            // Not reaped yet, so its pid still names its process group: what the program
            // left there goes with it.
            if (info.si_pid == program)
                killpg(program, SIGKILL);
            int status = 0;
            rusage usage {};
            if (wait4(info.si_pid, &status, 0, &usage) < 0)
                continue;
            cpu_microseconds += (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1000000L + usage.ru_utime.tv_usec
                + usage.ru_stime.tv_usec;
            peak_rss_kib = std::max(peak_rss_kib, long(usage.ru_maxrss));
            if (info.si_pid == program) {
                ended = true;
                send_report(plan.report_fd, { Report::Ended, status, 0, 0 });
            }
        }
        if (ended || stopping)
            kill_children();
        siginfo_t event {};
        if (sigwaitinfo(&events, &event) > 0 && event.si_signo != SIGCHLD && !stopping) {
            stopping = true;
            if (!ended)
                killpg(program, SIGKILL);
        }
    }
}

bool read_report(int fd, Report* report)
{
    ssize_t got;
    while ((got = read(fd, report, sizeof *report)) < 0 && errno == EINTR) { }
    return got == ssize_t(sizeof *report);
}

} // namespace grade::monitor
