// cglib::parallel_for: every index exactly once, on the requested threads, with the first
// exception rethrown after all threads stopped.
#include <cglib/core/parallel.h>

#include <gtest/gtest.h>

#include <atomic>
#include <climits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

// How often each index of [0, n) was visited.
std::vector<int> visits(int n, int threads, int chunk)
{
    std::vector<std::atomic<int>> counts(static_cast<size_t>(n));
    cglib::parallel_for(0, n, threads, chunk, [&](int i) { counts[static_cast<size_t>(i)].fetch_add(1); });
    std::vector<int> result;
    for (auto& c : counts)
        result.push_back(c.load());
    return result;
}

} // namespace

TEST(ParallelFor, EveryIndexExactlyOnceForEveryThreadAndChunkCount)
{
    for (int threads : { 1, 2, 3, 8 })
        for (int chunk : { 1, 2, 7, 1000 }) {
            const std::vector<int> counts = visits(101, threads, chunk);
            for (size_t i = 0; i < counts.size(); ++i)
                ASSERT_EQ(counts[i], 1) << "index " << i << " with " << threads << " threads, chunk " << chunk;
        }
}

TEST(ParallelFor, EmptyAndReversedRangesRunNothing)
{
    std::atomic<int> calls { 0 };
    EXPECT_EQ(cglib::parallel_for(5, 5, 2, 1, [&](int) { ++calls; }), 0);
    EXPECT_EQ(cglib::parallel_for(5, 3, 2, 1, [&](int) { ++calls; }), 0);
    EXPECT_EQ(calls.load(), 0);
}

TEST(ParallelFor, ReportsThreadsThatRanAndNeverMoreThanIndices)
{
    EXPECT_EQ(cglib::parallel_for(0, 1, 4, 1, [](int) {}), 1);
    EXPECT_EQ(cglib::parallel_for(0, 100, 1, 1, [](int) {}), 1);
    const int ran = cglib::parallel_for(0, 100, 3, 1, [](int) {});
    EXPECT_GE(ran, 1);
    EXPECT_LE(ran, 3);
}

TEST(ParallelFor, UsesSeveralThreadsWhenAsked)
{
    std::mutex mutex;
    std::set<std::thread::id> seen;
    std::atomic<int> arrived { 0 };
    // Each of the first two indices waits (bounded) until the other has started, so two
    // threads must be running them at once.
    cglib::parallel_for(0, 2, 2, 1, [&](int) {
        ++arrived;
        for (int spin = 0; spin < 200000000 && arrived.load() < 2; ++spin)
            std::this_thread::yield();
        std::lock_guard<std::mutex> lock(mutex);
        seen.insert(std::this_thread::get_id());
    });
    EXPECT_EQ(seen.size(), 2u);
}

TEST(ParallelFor, RangeEndingAtIntMaxDoesNotOverflow)
{
    std::atomic<int> calls { 0 };
    cglib::parallel_for(INT_MAX - 10, INT_MAX, 3, 4, [&](int i) {
        EXPECT_GE(i, INT_MAX - 10);
        ++calls;
    });
    EXPECT_EQ(calls.load(), 10);
}

TEST(ParallelFor, FirstExceptionIsRethrownAfterAllThreadsStopped)
{
    std::atomic<int> running { 0 };
    EXPECT_THROW(cglib::parallel_for(0, 1000, 2, 1,
                     [&](int i) {
                         ++running;
                         if (i == 10)
                             throw std::runtime_error("index 10");
                         --running;
                     }),
        std::runtime_error);
    EXPECT_EQ(running.load(), 1); // every body but the throwing one finished before the rethrow
}

TEST(ParallelFor, RejectsNegativeThreadsAndChunkBelowOne)
{
    EXPECT_THROW(cglib::parallel_for(0, 10, -1, 1, [](int) {}), std::invalid_argument);
    EXPECT_THROW(cglib::parallel_for(0, 10, 2, 0, [](int) {}), std::invalid_argument);
}

TEST(ParallelFor, DefaultOverloadFollowsSetThreadCount)
{
    cglib::set_thread_count(1);
    std::set<std::thread::id> seen;
    cglib::parallel_for(0, 50, [&](int) { seen.insert(std::this_thread::get_id()); }); // one thread: no race
    cglib::set_thread_count(0);
    EXPECT_EQ(seen.size(), 1u);
}
