// The operating system's calls behind platform.h: Linux and other POSIX systems, Windows,
// and a fallback for anything else.
#include <cglib/core/platform.h>

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <system_error>

#if defined(_WIN32)
#define NOMINMAX
#include <fcntl.h>
#include <io.h>
#include <process.h>
#include <windows.h>
#elif defined(__unix__) || defined(__APPLE__)
#include <dlfcn.h>
#include <fcntl.h>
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
