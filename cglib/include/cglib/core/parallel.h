/// \file
/// `cglib::parallel_for`: runs a loop body for every index of a range on the framework's
/// worker threads. Results do not depend on the thread count as long as each index writes
/// only its own output.
#pragma once

#include <functional>

namespace cglib {

/// The number of threads `parallel_for` uses; by default the hardware's thread count.
int thread_count();
/// Sets the thread count (>= 1); 0 restores the hardware default.
/// Throws `std::invalid_argument` for a negative count.
void set_thread_count(int threads);

/// Calls `body(i)` once for every `i` in [begin, end), spread over `thread_count()` threads
/// (the calling thread is one of them). Indices are handed out in small chunks on demand,
/// so uneven rows balance. If a body throws, the first exception is rethrown here after all
/// threads have stopped.
void parallel_for(int begin, int end, const std::function<void(int)>& body);

/// `parallel_for` on `threads` threads (0: `thread_count()`), handing out `chunk` indices at
/// a time (>= 1), for work whose units are already coarse, such as a renderer's tiles.
/// Returns the number of threads that ran (fewer when the system gives no more, or when the
/// range is shorter than `threads`). Throws `std::invalid_argument` for a negative `threads`
/// or a `chunk` below 1.
int parallel_for(int begin, int end, int threads, int chunk, const std::function<void(int)>& body);

} // namespace cglib
