// The operating system's calls behind platform.h: Linux and other POSIX systems, Windows,
// and a fallback for anything else.
#include <cglib/core/platform.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

#if defined(_WIN32)
#define NOMINMAX
#include <io.h>
#include <process.h>
#include <windows.h>
#elif defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/syscall.h>
#endif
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

} // namespace cglib::platform
