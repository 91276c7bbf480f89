// The operating system's calls behind platform.h: Linux and other POSIX systems, Windows,
// and a fallback for anything else.
#include <cglib/core/platform.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <system_error>
#include <thread>

#if defined(_WIN32)
#ifndef NOMINMAX // libstdc++ defines it
#define NOMINMAX
#endif
#include <fcntl.h>
#include <io.h>
#include <process.h>
#include <windows.h>
#elif defined(__unix__) || defined(__APPLE__)
#include <cerrno>
#include <cstring>
#include <dlfcn.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/syscall.h>
#endif
extern char** environ;
#endif

namespace cglib::platform {

std::string executable_path()
{
#if defined(_WIN32)
    wchar_t buffer[32768];
    const DWORD length = GetModuleFileNameW(nullptr, buffer, static_cast<DWORD>(std::size(buffer)));
    return length > 0 && length < std::size(buffer) ? std::filesystem::path(buffer).string() : std::string();
#elif defined(__linux__)
    std::error_code error;
    const std::filesystem::path path = std::filesystem::read_symlink("/proc/self/exe", error);
    return error ? std::string() : path.string();
#else
    return {};
#endif
}

unsigned long process_id()
{
#if defined(_WIN32)
    return static_cast<unsigned long>(_getpid());
#elif defined(__unix__) || defined(__APPLE__)
    return static_cast<unsigned long>(::getpid());
#else
    return 0;
#endif
}

bool process_is_running(unsigned long pid)
{
#if defined(_WIN32)
    if (pid == 0 || pid > 0xffffffffUL)
        return true;
    HANDLE process = OpenProcess(SYNCHRONIZE, FALSE, static_cast<DWORD>(pid));
    if (!process)
        return GetLastError() != ERROR_INVALID_PARAMETER; // the system's word for "no such process"
    const bool exited = WaitForSingleObject(process, 0) == WAIT_OBJECT_0;
    CloseHandle(process);
    return !exited;
#elif defined(__unix__) || defined(__APPLE__)
    // kill(0, ...) and negative ids address process groups, not one process.
    const auto id = static_cast<pid_t>(pid);
    if (id <= 0 || static_cast<unsigned long>(id) != pid)
        return true;
    // Signal 0 only checks: ESRCH says no such process; EPERM, one that belongs to another user.
    return ::kill(id, 0) == 0 || errno != ESRCH;
#else
    (void)pid;
    return true;
#endif
}

#if defined(_WIN32)
ThreadCpuClock::ThreadCpuClock()
{
    HANDLE thread = nullptr;
    if (DuplicateHandle(GetCurrentProcess(), GetCurrentThread(), GetCurrentProcess(), &thread,
            THREAD_QUERY_LIMITED_INFORMATION, FALSE, 0))
        m_clock = reinterpret_cast<long long>(thread);
}

ThreadCpuClock::~ThreadCpuClock()
{
    if (m_clock != -1)
        CloseHandle(reinterpret_cast<HANDLE>(m_clock));
}

double ThreadCpuClock::seconds() const
{
    FILETIME created, exited, kernel, user;
    if (m_clock == -1 || !GetThreadTimes(reinterpret_cast<HANDLE>(m_clock), &created, &exited, &kernel, &user))
        return 0.0;
    const auto ticks = [](const FILETIME& time) {
        return static_cast<double>((static_cast<unsigned long long>(time.dwHighDateTime) << 32) | time.dwLowDateTime);
    };
    return (ticks(kernel) + ticks(user)) * 1e-7; // in units of 100 ns
}
#elif defined(__unix__) || defined(__APPLE__)
ThreadCpuClock::ThreadCpuClock()
{
    clockid_t clock;
    if (pthread_getcpuclockid(pthread_self(), &clock) == 0)
        m_clock = static_cast<long long>(clock);
}

ThreadCpuClock::~ThreadCpuClock() = default;

double ThreadCpuClock::seconds() const
{
    timespec time {};
    if (m_clock == -1 || clock_gettime(static_cast<clockid_t>(m_clock), &time) != 0)
        return 0.0;
    return static_cast<double>(time.tv_sec) + 1e-9 * static_cast<double>(time.tv_nsec);
}
#else
ThreadCpuClock::ThreadCpuClock() = default;
ThreadCpuClock::~ThreadCpuClock() = default;
double ThreadCpuClock::seconds() const
{
    return 0.0;
}
#endif

FileStatus file_status(const std::string& path)
{
    using Kind = FileStatus::Kind;
    FileStatus status;
#if defined(__unix__) || defined(__APPLE__)
    struct stat info;
    if (::stat(path.c_str(), &info) != 0) {
        const int error = errno;
        status.kind = error == ENOENT || error == ENOTDIR ? Kind::missing : Kind::unknown;
        status.problem = std::strerror(error);
        return status;
    }
    status.kind = S_ISREG(info.st_mode) ? Kind::regular
        : S_ISDIR(info.st_mode)         ? Kind::folder
        : S_ISFIFO(info.st_mode)        ? Kind::named_pipe
        : S_ISCHR(info.st_mode)         ? Kind::character_device
        : S_ISBLK(info.st_mode)         ? Kind::block_device
        : S_ISSOCK(info.st_mode)        ? Kind::socket
                                        : Kind::other;
    status.size = info.st_size > 0 ? static_cast<std::uint64_t>(info.st_size) : 0;
#else
    // Windows and the rest: std::filesystem asks the system for the same entry.
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::path entry(path);
    const fs::file_type type = fs::status(entry, error).type();
    switch (type) {
    case fs::file_type::regular: {
        const std::uintmax_t size = fs::file_size(entry, error);
        status.kind = Kind::regular;
        status.size = error ? 0 : static_cast<std::uint64_t>(size);
        break;
    }
    case fs::file_type::directory:
        status.kind = Kind::folder;
        break;
    case fs::file_type::fifo:
        status.kind = Kind::named_pipe;
        break;
    case fs::file_type::character:
        status.kind = Kind::character_device;
        break;
    case fs::file_type::block:
        status.kind = Kind::block_device;
        break;
    case fs::file_type::socket:
        status.kind = Kind::socket;
        break;
    case fs::file_type::not_found:
        status.kind = Kind::missing;
        status.problem = error ? error.message() : "no such file";
        break;
    case fs::file_type::none:
        status.kind = Kind::unknown;
        status.problem = error ? error.message() : "the system does not say";
        break;
    default:
        status.kind = Kind::other;
        break;
    }
#endif
    return status;
}

std::uint64_t physical_memory_bytes()
{
#if defined(_WIN32)
    MEMORYSTATUSEX memory {};
    memory.dwLength = sizeof memory;
    return GlobalMemoryStatusEx(&memory) ? static_cast<std::uint64_t>(memory.ullTotalPhys) : 0;
#elif defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page_size = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && page_size > 0
        && static_cast<std::uint64_t>(pages)
            <= std::numeric_limits<std::uint64_t>::max() / static_cast<std::uint64_t>(page_size))
        return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
    return 0;
#else
    return 0;
#endif
}

bool stderr_is_terminal()
{
#if defined(_WIN32)
    return _isatty(_fileno(stderr)) != 0;
#elif defined(__unix__) || defined(__APPLE__)
    return ::isatty(STDERR_FILENO) == 1;
#else
    return false;
#endif
}

void lower_this_threads_priority()
{
    // Five levels give the user interface's thread three times a worker's share of a core
    // on Linux without starving the work beside other programs.
    constexpr int steps = 5;
#if defined(_WIN32)
    (void)steps; // Windows has named levels instead: one below normal
    SetThreadPriority(GetCurrentThread(), THREAD_PRIORITY_BELOW_NORMAL);
#elif defined(__linux__)
    // Linux keeps a nice value per thread, and new threads inherit it. A failure (a sandbox
    // that forbids it) leaves the priority as it was.
    const auto thread = static_cast<id_t>(::syscall(SYS_gettid));
    const int nice = ::getpriority(PRIO_PROCESS, thread);
    (void)::setpriority(PRIO_PROCESS, thread, nice + steps > 19 ? 19 : nice + steps);
#else
    (void)steps;
#endif
}

namespace {

// What a program may print before the rest is dropped.
constexpr std::size_t max_program_output = std::size_t(1) << 20;

void append_output(std::string& output, const char* data, std::size_t size)
{
    if (output.size() < max_program_output)
        output.append(data, std::min(size, max_program_output - output.size()));
}

} // namespace

void* load_library(const std::string& path, std::string* problem)
{
#if defined(_WIN32)
    HMODULE library = LoadLibraryA(path.c_str());
    if (!library)
        *problem = "cannot load " + path + " (error " + std::to_string(GetLastError()) + ")";
    return reinterpret_cast<void*>(library);
#elif defined(__unix__) || defined(__APPLE__)
    void* library = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        const char* reason = ::dlerror();
        *problem = reason ? reason : "cannot load " + path;
    }
    return library;
#else
    *problem = "this system cannot load " + path + " at run time";
    return nullptr;
#endif
}

void* library_symbol(void* library, const char* name)
{
#if defined(_WIN32)
    return reinterpret_cast<void*>(GetProcAddress(reinterpret_cast<HMODULE>(library), name));
#elif defined(__unix__) || defined(__APPLE__)
    return ::dlsym(library, name);
#else
    (void)library;
    (void)name;
    return nullptr;
#endif
}

namespace {

std::mutex& stderr_mutex()
{
    static std::mutex mutex;
    return mutex;
}

} // namespace

ProgramResult run_program(const std::string& program, const std::vector<std::string>& arguments)
{
    ProgramResult result;
#if defined(__unix__) || defined(__APPLE__)
    std::vector<std::string> words = { program };
    words.insert(words.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& word : words)
        argv.push_back(word.data());
    argv.push_back(nullptr);

    int pipe_ends[2];
    if (::pipe(pipe_ends) != 0) {
        result.output = std::string("cannot make a pipe: ") + std::strerror(errno);
        return result;
    }
    // The child writes both streams into the pipe and reads nothing.
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addclose(&actions, pipe_ends[0]);
    posix_spawn_file_actions_adddup2(&actions, pipe_ends[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, pipe_ends[1], STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipe_ends[1]);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    pid_t child = 0;
    const int error = ::posix_spawnp(&child, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipe_ends[1]);
    if (error != 0) {
        ::close(pipe_ends[0]);
        result.output = program + ": " + std::strerror(error);
        return result;
    }
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(pipe_ends[0], buffer, sizeof buffer);
        if (n > 0)
            append_output(result.output, buffer, static_cast<std::size_t>(n));
        else if (n == 0 || errno != EINTR)
            break;
    }
    ::close(pipe_ends[0]);
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) { }
    result.started = true;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
#elif defined(_WIN32)
    // No shell-free way that collects the output in a few lines: quote every word for cmd.
    std::string command = "\"\"" + program + "\"";
    for (const std::string& argument : arguments)
        command += " \"" + argument + "\"";
    command += " 2>&1\"";
    FILE* pipe = _popen(command.c_str(), "r");
    if (!pipe) {
        result.output = program + ": cannot be started";
        return result;
    }
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
        append_output(result.output, buffer, n);
    result.exit_code = _pclose(pipe);
    result.started = result.exit_code != 9009; // cmd's "not recognized as a command"
    return result;
#else
    (void)arguments;
    result.output = program + ": this build cannot start programs";
    return result;
#endif
}

double load_average()
{
#if defined(__linux__) || defined(__APPLE__) || defined(__FreeBSD__)
    double load[1] = { 0.0 };
    return ::getloadavg(load, 1) == 1 ? load[0] : -1.0;
#else
    return -1.0;
#endif
}

std::string machine_description()
{
    std::string cpu;
#if defined(__linux__)
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);)
        if (line.rfind("model name", 0) == 0) {
            const std::size_t start = line.find_first_not_of(" \t", line.find(':') + 1);
            if (line.find(':') != std::string::npos && start != std::string::npos)
                cpu = line.substr(start);
            break;
        }
#endif
    std::string text = cpu.empty() ? std::string() : cpu + ", ";
    text += std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
#if defined(_WIN32)
    text += ", Windows";
#elif defined(__unix__) || defined(__APPLE__)
    struct utsname name;
    if (::uname(&name) == 0)
        text += std::string(", ") + name.sysname + " " + name.release + " " + name.machine;
#endif
    return text;
}

SilencedStderr::SilencedStderr()
{
    stderr_mutex().lock();
    std::fflush(stderr);
#if defined(_WIN32)
    m_saved = _dup(_fileno(stderr));
    const int null_device = _open("NUL", _O_WRONLY);
    if (m_saved >= 0 && null_device >= 0)
        _dup2(null_device, _fileno(stderr));
    if (null_device >= 0)
        _close(null_device);
#elif defined(__unix__) || defined(__APPLE__)
    m_saved = ::dup(STDERR_FILENO);
    const int null_device = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (m_saved >= 0 && null_device >= 0)
        ::dup2(null_device, STDERR_FILENO);
    if (null_device >= 0)
        ::close(null_device);
#endif
}

SilencedStderr::~SilencedStderr()
{
    std::fflush(stderr);
#if defined(_WIN32)
    if (m_saved >= 0) {
        _dup2(m_saved, _fileno(stderr));
        _close(m_saved);
    }
#elif defined(__unix__) || defined(__APPLE__)
    if (m_saved >= 0) {
        ::dup2(m_saved, STDERR_FILENO);
        ::close(m_saved);
    }
#endif
    stderr_mutex().unlock();
}

} // namespace cglib::platform
