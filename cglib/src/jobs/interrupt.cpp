// Ctrl-C during a batch job (see jobs/interrupt.h).
#include <cglib/jobs/interrupt.h>

#include <atomic>
#include <csignal>

namespace cglib::jobs {
namespace {

// A signal handler may only touch lock-free atomics (and call std::signal for its signal).
std::atomic<bool> interrupt_flag { false };
static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT handler needs a lock-free flag");

extern "C" void on_interrupt(int)
{
    interrupt_flag.store(true);
    std::signal(SIGINT, SIG_DFL); // a second Ctrl-C ends the program at once
}

} // namespace

void stop_on_interrupt()
{
    if (std::signal(SIGINT, on_interrupt) == SIG_IGN)
        std::signal(SIGINT, SIG_IGN);
}

bool interrupted()
{
    return interrupt_flag.load();
}

void throw_if_interrupted()
{
    if (interrupted())
        throw Interrupted();
}

} // namespace cglib::jobs
