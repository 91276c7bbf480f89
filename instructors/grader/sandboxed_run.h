// Runs an untrusted program (a student's build) with resource limits and, where bubblewrap
// works, inside a sandbox without network and with a read-only file system.
//
// The caller's side enforces the wall-clock limit and the output cap; the child sets the
// per-process limits with setrlimit before it starts the program. RLIMIT_NPROC, which bounds
// a fork storm, counts the processes of one user and does not apply to root, so a caller
// running as root runs the program as SandboxSettings::sandbox_uid. Between the caller and
// the program sits a small monitor process, a subreaper: every process of the run whose
// parent dies becomes its child, and once the program has ended (or is stopped, or the caller
// dies) it kills them all, so that a run leaves nothing behind, with or without bubblewrap's
// pid namespace.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace grade {

/// Resource limits of one run. A limit of 0 means "no limit".
struct RunLimits {
    /// CPU time of each process, in seconds (RLIMIT_CPU; rounded up to whole seconds).
    double cpu_seconds = 60.0;
    /// Real time of the whole run, in seconds; the run is killed after it.
    double wall_seconds = 120.0;
    /// Virtual address space of each process, in bytes (RLIMIT_AS). Programs built with
    /// AddressSanitizer reserve terabytes of address space and need 0 here.
    std::size_t memory_bytes = std::size_t(2) << 30;
    /// Bytes of standard output plus standard error kept; a run that prints more is stopped.
    std::size_t output_bytes = std::size_t(1) << 20;
    /// Largest file the program may write (RLIMIT_FSIZE), and the size of the sandbox's /tmp
    /// and /dev/shm.
    std::size_t file_bytes = std::size_t(64) << 20;
    /// Processes and threads of the program together (RLIMIT_NPROC, which counts per user:
    /// runs of one sandbox user share it; a caller that is not root adds what its user
    /// already runs). A program whose threads exceed it sees thread creation fail.
    int max_processes = 128;
};

/// How a run is isolated.
enum class Isolation {
    Automatic, ///< inside bubblewrap when it works on this machine, else with the limits only
    LimitsOnly, ///< with the resource limits only, never inside bubblewrap
};

/// Where and as whom a program runs.
struct SandboxSettings {
    /// The working directory and the only folder the program may write (inside bubblewrap).
    /// It must exist. When the caller is root, it is handed to sandbox_uid (chown), and every
    /// folder above it must be searchable by others.
    std::filesystem::path scratch_dir;
    Isolation isolation = Isolation::Automatic;
    /// The bubblewrap program (Debian package bubblewrap).
    std::string bwrap_program = "/usr/bin/bwrap";
    /// Folders that inside bubblewrap appear empty (covered by an empty tmpfs), e.g. the
    /// other submissions and the reference solution. Without bubblewrap they stay visible
    /// (to sandbox_uid, as far as their permissions allow).
    std::vector<std::filesystem::path> hidden_paths;
    /// Folders the program reads (a build and a source tree) that must stay readable inside
    /// bubblewrap although they lie under /tmp, which the sandbox replaces by an empty one.
    /// The program's own folder always does. Folders elsewhere are readable anyway.
    std::vector<std::filesystem::path> readable_paths;
    /// User and group the program runs as when the caller is root. All processes of this user
    /// count toward RunLimits::max_processes: use an id that no account and no concurrent
    /// run uses.
    unsigned sandbox_uid = 99999;
    unsigned sandbox_gid = 99999;
    /// Extra environment variables ("NAME=value"); the program gets only PATH, HOME (the
    /// scratch folder), TMPDIR, LANG and these.
    std::vector<std::string> environment;
};

/// Whether bubblewrap can isolate runs here, and why not.
struct SandboxSupport {
    /// Runs with Isolation::Automatic go inside bubblewrap.
    bool bubblewrap = false;
    /// One line for a report: what isolates the runs, or why bubblewrap is not used.
    std::string note;
};

/// Tries bubblewrap once per (program, user) with a trivial run and remembers the answer;
/// safe to call from several threads.
SandboxSupport check_sandbox(const SandboxSettings& settings);

/// How one run ended and what it printed.
struct RunResult {
    enum class Outcome {
        Exited, ///< ended by itself; exit_code holds its status
        Signaled, ///< ended by a signal it did not ask for (a crash); signal holds it
        CpuTimeLimit, ///< exceeded RunLimits::cpu_seconds
        WallTimeLimit, ///< still running after RunLimits::wall_seconds, killed
        OutOfMemory, ///< failed to allocate under RunLimits::memory_bytes
        OutputLimit, ///< printed more than RunLimits::output_bytes, stopped
        FileSizeLimit, ///< tried to write a file larger than RunLimits::file_bytes
        CouldNotStart, ///< never ran; error says why
    };
    Outcome outcome = Outcome::CouldNotStart;
    /// The exit status for Outcome::Exited, else -1.
    int exit_code = -1;
    /// The signal that ended the program, else 0. Under bubblewrap a status of 128 + N is
    /// read as signal N (bubblewrap passes a signal on that way, as a shell does).
    int signal = 0;
    /// Standard output and standard error interleaved, at most RunLimits::output_bytes of
    /// them; when more was printed, a line saying so follows.
    std::string output;
    bool output_truncated = false;
    /// CPU time (user + system) of the program and the processes it waited for, in seconds.
    double cpu_seconds = 0.0;
    /// Real time from start to end, in seconds.
    double wall_seconds = 0.0;
    /// Largest resident set of one of its processes, in bytes.
    std::size_t peak_memory_bytes = 0;
    /// Whether the run was inside bubblewrap; isolation_note says what isolated it.
    bool sandboxed = false;
    std::string isolation_note;
    /// For Outcome::CouldNotStart: why. Otherwise empty, unless the program did not end when
    /// killed (it is then left behind, which only a process stuck in the kernel does).
    std::string error;
    /// The limits of the run, for describe().
    RunLimits limits;

    /// A one-line reason a student can read: "exited with status 3", "crashed (SIGSEGV)",
    /// "exceeded the CPU time limit of 60 s", "ran out of memory (limit 2 GiB)", "killed
    /// after 120 s wall time", "printed more than 1 MiB", ...
    std::string describe() const;
};

/// Runs argv (argv[0] a path, or a name looked up in PATH) in settings.scratch_dir with the
/// given limits. Inside bubblewrap /tmp is empty: the program must live elsewhere (e.g. in
/// the scratch folder). Always returns: within about wall_seconds plus a second (five more if
/// a killed program does not end); a program that cannot start is reported as
/// Outcome::CouldNotStart. Throws std::invalid_argument for an empty argv.
RunResult run_sandboxed(const std::vector<std::string>& argv, const SandboxSettings& settings, const RunLimits& limits);

/// The path run_sandboxed executes for argv[0]: the name itself when it contains a '/',
/// else the first match in the runs' PATH (/usr/local/bin:/usr/bin:/bin); empty when there
/// is no such executable file.
std::string find_program(const std::string& name);

/// "2 GiB", "1 MiB", "1.5 KiB", "100 bytes".
std::string format_bytes(std::size_t bytes);

} // namespace grade
