/// \file
/// Ctrl-C (SIGINT) during a batch job: the job stops after its current step (a render
/// between tiles; the students' filters and DFT when they return, which the work limit
/// bounds, see work_limit.h), writes no output file, and `cg` exits with status 130 after
/// one line "cg: interrupted". A second Ctrl-C ends the program at once.
#pragma once

#include <stdexcept>

namespace cglib::jobs {

/// The exit status of a program ended by SIGINT, as shells report it (128 + 2).
constexpr int interrupted_exit_status = 130;

/// Thrown by a batch job, and by `write_outputs`, once SIGINT has arrived.
struct Interrupted : std::runtime_error {
    Interrupted()
        : std::runtime_error("interrupted")
    {
    }
};

/// Makes SIGINT set the flag that `interrupted` reads instead of ending the program, once:
/// the next SIGINT ends it as usual. Does nothing if SIGINT is ignored (a job started in the
/// background by a shell script keeps ignoring it). `cg` calls this before its batch jobs.
void stop_on_interrupt();

/// True once SIGINT has arrived after `stop_on_interrupt`.
bool interrupted();

/// Throws `Interrupted` if `interrupted()`.
void throw_if_interrupted();

} // namespace cglib::jobs
