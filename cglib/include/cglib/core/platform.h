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

} // namespace cglib::platform
