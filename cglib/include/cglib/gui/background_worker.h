/// \file
/// `BackgroundWorker`: one thread that runs a scene's long jobs (loading, filtering,
/// building, rendering) one after another, so that the viewer's UI thread never waits.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace cglib::gui {

/// Runs queued jobs in order on its own thread, which (on Linux) runs at a lower priority
/// than the thread that made the worker, and so do the threads its jobs start. A job receives a flag that turns true
/// when the owner no longer wants its result (`cancel`, destruction); long jobs check it and return early. The
/// destructor cancels and joins, so no job outlives its owner.
class BackgroundWorker
{
public:
    /// A job; `cancelled` turns true when its result is no longer wanted.
    using Job = std::function<void(const std::atomic<bool>& cancelled)>;

    /// `on_job_done` runs on the worker thread after every job (the viewer wakes its event
    /// loop with it); it must be thread-safe and must not throw.
    explicit BackgroundWorker(std::function<void()> on_job_done = {});
    /// Cancels the running job, drops the queued ones and waits for the thread to end.
    ~BackgroundWorker();
    BackgroundWorker(const BackgroundWorker&) = delete;
    BackgroundWorker& operator=(const BackgroundWorker&) = delete;

    /// Queues `job` behind the others.
    void submit(Job job);
    /// Drops the queued jobs and tells the running one to stop; returns at once.
    void cancel();
    /// True while a job runs or waits.
    bool busy() const;
    /// The message of the last exception a job let through (empty if none), and clears it.
    /// Jobs should catch their own errors; this keeps an escaped one from ending the program.
    std::string take_error();

private:
    void run();

    std::function<void()> m_on_job_done;
    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::deque<Job> m_queue;
    bool m_running_job = false;
    bool m_stop = false;
    std::string m_error;
    // Replaced by a fresh flag per cancel(), so a cancel never reaches a job queued after it.
    std::shared_ptr<std::atomic<bool>> m_cancelled = std::make_shared<std::atomic<bool>>(false);
    std::thread m_thread; // last: starts after everything above exists
};

} // namespace cglib::gui
