/// \file
/// The few calls that differ between operating systems, each with a portable fallback, so
/// that no other file of cglib or its programs needs an operating system's header.
#pragma once

#include <string>

namespace cglib::platform {

/// The running program's file, or an empty string where the system does not say.
std::string executable_path();

/// A number that tells this process from others running at the same time (the process id).
unsigned long process_id();

/// True if standard error is a terminal (then progress may be redrawn in place).
bool stderr_is_terminal();

/// Lowers the calling thread's scheduling priority by a few steps, so that background work
/// leaves the user interface its share of the cores; threads it starts inherit it. Does
/// nothing where the system keeps no priority per thread, or forbids the change.
void lower_this_threads_priority();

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
