#include <cglib/core/parallel.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace cglib {
namespace {

int hardware_threads()
{
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : static_cast<int>(n);
}

std::atomic<int> g_thread_count{0}; // 0: hardware default

} // namespace

int thread_count()
{
    const int n = g_thread_count.load(std::memory_order_relaxed);
    return n > 0 ? n : hardware_threads();
}

void set_thread_count(int threads)
{
    if (threads < 0)
        throw std::invalid_argument("thread count must be >= 0, got " + std::to_string(threads));
    g_thread_count.store(threads, std::memory_order_relaxed);
}

void parallel_for(int begin, int end, const std::function<void(int)>& body)
{
    if (end <= begin)
        return;
    const int count = end - begin;
    const int threads = std::min(thread_count(), count);
    if (threads == 1) {
        for (int i = begin; i < end; ++i)
            body(i);
        return;
    }

    // Chunks small enough to balance uneven work, large enough that the counter is cheap.
    const int chunk = std::max(1, count / (threads * 16));
    std::atomic<int> next{begin};
    std::exception_ptr first_error;
    std::mutex error_mutex;
    std::atomic<bool> failed{false};

    auto worker = [&] {
        try {
            for (;;) {
                if (failed.load(std::memory_order_relaxed))
                    return;
                const int start = next.fetch_add(chunk, std::memory_order_relaxed);
                if (start >= end)
                    return;
                const int stop = std::min(end, start + chunk);
                for (int i = start; i < stop; ++i)
                    body(i);
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(error_mutex);
            if (!first_error)
                first_error = std::current_exception();
            failed.store(true);
        }
    };

    std::vector<std::thread> pool;
    pool.reserve(static_cast<size_t>(threads - 1));
    for (int t = 1; t < threads; ++t) {
        try {
            pool.emplace_back(worker);
        } catch (const std::system_error&) {
            break; // the system gives no more threads: the ones running share the work
        }
    }
    worker();
    for (auto& thread : pool)
        thread.join();
    if (first_error)
        std::rethrow_exception(first_error);
}

} // namespace cglib
