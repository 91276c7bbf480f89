// BackgroundWorker: jobs run in order off the calling thread; cancel and destruction stop
// them; an escaped exception is kept, not fatal.
#include <cglib/gui/background_worker.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

using cglib::gui::BackgroundWorker;

namespace {

// Waits until `done` holds; false on timeout. The work the tests wait for takes
// milliseconds; 10 s only ends a test whose worker never gets there, and leaves a loaded
// machine room.
template <typename Condition> bool eventually(Condition done)
{
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!done()) {
        if (std::chrono::steady_clock::now() > deadline)
            return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
}

} // namespace

TEST(BackgroundWorker, RunsJobsInOrderOnAnotherThread)
{
    std::mutex mutex;
    std::vector<int> order;
    std::vector<std::thread::id> threads;
    std::atomic<int> done_calls { 0 };
    BackgroundWorker worker([&] { ++done_calls; });
    for (int i = 0; i < 20; ++i)
        worker.submit([&, i](const std::atomic<bool>&) {
            std::lock_guard<std::mutex> lock(mutex);
            order.push_back(i);
            threads.push_back(std::this_thread::get_id());
        });
    ASSERT_TRUE(eventually([&] { return !worker.busy(); }));
    ASSERT_EQ(order.size(), 20u);
    for (int i = 0; i < 20; ++i) {
        EXPECT_EQ(order[size_t(i)], i) << "job " << i << " ran out of order";
        EXPECT_NE(threads[size_t(i)], std::this_thread::get_id()) << "job " << i << " ran on the caller's thread";
    }
    EXPECT_EQ(done_calls.load(), 20);
}

TEST(BackgroundWorker, DestructorStopsARunningJob)
{
    std::atomic<bool> started { false }, saw_cancel { false };
    {
        BackgroundWorker worker;
        worker.submit([&](const std::atomic<bool>& cancelled) {
            started = true;
            while (!cancelled) // a job that would run forever unless told to stop
                std::this_thread::yield();
            saw_cancel = true;
        });
        ASSERT_TRUE(eventually([&] { return started.load(); }));
    } // must return: the destructor cancels and joins
    EXPECT_TRUE(saw_cancel);
}

TEST(BackgroundWorker, CancelDropsQueuedJobsAndSparesLaterOnes)
{
    std::atomic<bool> release { false }, first_started { false }, first_cancelled { false };
    std::atomic<int> queued_runs { 0 }, later_runs { 0 };
    std::atomic<bool> later_saw_cancel { false };
    BackgroundWorker worker;
    worker.submit([&](const std::atomic<bool>& cancelled) {
        first_started = true;
        while (!release)
            std::this_thread::yield();
        first_cancelled = cancelled.load();
    });
    ASSERT_TRUE(eventually([&] { return first_started.load(); }));
    for (int i = 0; i < 5; ++i)
        worker.submit([&](const std::atomic<bool>&) { ++queued_runs; });
    worker.cancel();
    worker.submit([&](const std::atomic<bool>& cancelled) {
        ++later_runs;
        later_saw_cancel = cancelled.load();
    });
    release = true;
    ASSERT_TRUE(eventually([&] { return !worker.busy(); }));
    EXPECT_TRUE(first_cancelled) << "the running job was not told to stop";
    EXPECT_EQ(queued_runs.load(), 0) << "queued jobs ran after cancel()";
    EXPECT_EQ(later_runs.load(), 1) << "a job submitted after cancel() did not run";
    EXPECT_FALSE(later_saw_cancel) << "a job submitted after cancel() was cancelled";
}

TEST(BackgroundWorker, EscapedExceptionIsKeptAndWorkContinues)
{
    std::atomic<bool> second_ran { false };
    BackgroundWorker worker;
    worker.submit([](const std::atomic<bool>&) { throw std::runtime_error("scene.glb: broken"); });
    worker.submit([&](const std::atomic<bool>&) { second_ran = true; });
    ASSERT_TRUE(eventually([&] { return !worker.busy(); }));
    EXPECT_TRUE(second_ran);
    EXPECT_EQ(worker.take_error(), "scene.glb: broken");
    EXPECT_EQ(worker.take_error(), "") << "take_error() must clear the message";
}
