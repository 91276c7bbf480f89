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

std::atomic<int> g_thread_count { 0 }; // 0: hardware default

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
    const int threads = std::min(thread_count(), end - begin);
    // Chunks small enough to balance uneven work, large enough that the counter is cheap.
    const int chunk = std::max(1, (end - begin) / (threads * 16));
    parallel_for(begin, end, threads, chunk, body);
}

int parallel_for(int begin, int end, int threads, int chunk, const std::function<void(int)>& body)
{
    if (threads < 0)
        throw std::invalid_argument("parallel_for: thread count must be >= 0, got " + std::to_string(threads));
    if (chunk < 1)
        throw std::invalid_argument("parallel_for: chunk must be >= 1, got " + std::to_string(chunk));
    if (end <= begin)
        return 0;
    threads = std::min(threads > 0 ? threads : thread_count(), end - begin);
    if (threads == 1) {
        for (int i = begin; i < end; ++i)
            body(i);
        return 1;
    }

    // 64 bits: the counter runs past `end` by up to a chunk per thread, which must not
    // overflow for a range that ends near INT_MAX.
    std::atomic<long long> next { begin };
    std::exception_ptr first_error;
    std::mutex error_mutex;
    std::atomic<bool> failed { false };

    auto worker = [&] {
        try {
            for (;;) {
                if (failed.load(std::memory_order_relaxed))
                    return;
                const long long start = next.fetch_add(chunk, std::memory_order_relaxed);
                if (start >= end)
                    return;
                const long long stop = std::min<long long>(end, start + chunk);
                for (long long i = start; i < stop; ++i)
                    body(static_cast<int>(i));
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
    return static_cast<int>(pool.size()) + 1;
}

} // namespace cglib
