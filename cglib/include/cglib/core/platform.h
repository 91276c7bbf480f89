/// \file
/// The few calls that differ between operating systems, each with a portable fallback, so
/// that no other file of cglib or its programs needs an operating system's header.
#pragma once

#include <cstdint>
#include <cstdio> // MinGW's names the dialect of its printf (CGLIB_PRINTF_FORMAT)
#include <string>
#include <vector>

/// Marks a function's declaration (before or after it): its parameter `pattern` (counted
/// from 1) is a printf pattern for the arguments from `first_argument` on, so that the
/// compiler checks them as it checks printf's. MinGW's <cstdio> names the dialect its
/// vsnprintf follows (the C99 one, which libstdc++ turns on, where Microsoft's lacks %zu);
/// elsewhere it is printf's.
#if defined(__MINGW_PRINTF_FORMAT)
#define CGLIB_PRINTF_FORMAT(pattern, first_argument)                                                                   \
    __attribute__((format(__MINGW_PRINTF_FORMAT, pattern, first_argument)))
#elif defined(__GNUC__)
#define CGLIB_PRINTF_FORMAT(pattern, first_argument) __attribute__((format(printf, pattern, first_argument)))
#else
#define CGLIB_PRINTF_FORMAT(pattern, first_argument)
#endif

namespace cglib::platform {

/// The running program's file, or an empty string where the system does not say.
std::string executable_path();

/// A number that tells this process from others running at the same time (the process id).
unsigned long process_id();

/// False only if the system says that no process with the id `pid` (a `process_id` of
/// this machine) exists, for instance because it was killed; true where the process runs
/// (under any user), where the system cannot tell and for ids no process can have, so
/// that a caller never takes what a live process owns.
bool process_is_running(unsigned long pid);

/// The CPU time of the thread that made it, readable from any thread while that thread
/// runs (a watcher measures so what a thread does). Where the system keeps no CPU time per
/// thread, `seconds` is always 0.
class ThreadCpuClock
{
public:
    ThreadCpuClock();
    ~ThreadCpuClock();
    ThreadCpuClock(const ThreadCpuClock&) = delete;
    ThreadCpuClock& operator=(const ThreadCpuClock&) = delete;

    /// The CPU time (user and system) the thread has used since it started, in seconds.
    double seconds() const;

private:
    long long m_clock = -1; // the system's name for the thread's clock, or -1
};

/// What a path names, as the system tells it from the directory entry alone (the file is
/// never opened). Symbolic links are followed.
struct FileStatus {
    enum class Kind {
        regular,
        folder,
        named_pipe,
        character_device,
        block_device,
        socket,
        other, ///< an entry of a kind the system names but this list does not
        missing, ///< no entry of that name (also where a part of the path is no folder)
        unknown, ///< the system could not tell (see `problem`)
    };
    Kind kind = Kind::unknown;
    std::uint64_t size = 0; ///< in bytes, as the system gives it for the entry
    std::string problem; ///< why `missing` or `unknown`, in the system's words; else empty
};

/// The status of `path` (see `FileStatus`).
FileStatus file_status(const std::string& path);

/// The machine's physical memory in bytes, or 0 where the system does not tell.
std::uint64_t physical_memory_bytes();

/// True if standard error is a terminal (then progress may be redrawn in place).
bool stderr_is_terminal();

/// Lowers the calling thread's scheduling priority by a few steps, so that background work
/// leaves the user interface its share of the cores; threads it starts inherit it. Does
/// nothing where the system keeps no priority per thread, or forbids the change.
void lower_this_threads_priority();

/// What `run_program` saw.
struct ProgramResult {
    /// False if the program could not be started: not found, not executable, or a system
    /// where this build cannot start programs (then `output` says why).
    bool started = false;
    int exit_code = -1; ///< the program's exit status; -1 if it was ended by a signal
    std::string output; ///< its standard output and standard error together (the first 1 MiB)
};

/// Runs `program` with `arguments`, without a shell (so no argument is ever interpreted),
/// waits for it to end and collects what it prints. A program name without a folder is
/// looked up in PATH. The fallback, where the system offers no way to start a program,
/// returns `started == false`.
ProgramResult run_program(const std::string& program, const std::vector<std::string>& arguments);

/// The number of processes that ran or waited to run, averaged over the last minute (as
/// `uptime` shows it), or a negative number where the system does not say. Timings made
/// while it exceeds the core count are slowed by other work.
double load_average();

/// The machine in one line: processor model, hardware threads, operating system, e.g.
/// "Intel(R) Xeon(R) CPU @ 2.20GHz, 2 hardware threads, Linux 6.1.0 x86_64". Parts the
/// system does not tell are left out.
std::string machine_description();

/// A shared library loaded at run time, or null with the system's reason in `*problem`
/// (also where the system cannot load libraries at run time). Never unloaded.
void* load_library(const std::string& path, std::string* problem);
/// The address of `name` in a library from `load_library`, or null.
void* library_symbol(void* library, const char* name);

/// While an object of this type lives, what is written to the process's standard error goes
/// nowhere (for libraries that print what they also report, such as libpng inside
/// OpenImageIO). Objects on several threads take turns. Does nothing where the system
/// cannot redirect a file descriptor.
class SilencedStderr
{
public:
    SilencedStderr();
    ~SilencedStderr();
    SilencedStderr(const SilencedStderr&) = delete;
    SilencedStderr& operator=(const SilencedStderr&) = delete;

private:
    int m_saved = -1;
};

} // namespace cglib::platform
