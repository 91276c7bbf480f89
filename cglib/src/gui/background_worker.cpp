#include <cglib/gui/background_worker.h>

#include <cglib/core/platform.h>

#include <algorithm>
#include <exception>
#include <memory>
#include <utility>

namespace cglib::gui {
BackgroundWorker::BackgroundWorker(std::function<void()> on_job_done)
    : m_on_job_done(std::move(on_job_done))
    , m_thread([this] { run(); })
{
}

BackgroundWorker::~BackgroundWorker()
{
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
        m_queue.clear();
        m_cancelled->store(true);
    }
    m_wake.notify_all();
    m_thread.join();
}

void BackgroundWorker::submit(Job job)
{
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_queue.push_back(std::move(job));
    }
    m_wake.notify_all();
}

void BackgroundWorker::cancel()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_queue.clear();
    m_cancelled->store(true);
    m_cancelled = std::make_shared<std::atomic<bool>>(false);
}

bool BackgroundWorker::busy() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_running_job || !m_queue.empty();
}

std::string BackgroundWorker::take_error()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return std::exchange(m_error, std::string());
}

void BackgroundWorker::run()
{
    // The jobs' threads, and the threads they start (a render's), run at a lower priority
    // than the UI thread: when they want every core, the UI still gets its frames (a frame
    // of the BVH scene costs Mesa's software renderer some 13 ms of CPU).
    cglib::platform::lower_this_threads_priority();
    for (;;) {
        Job job;
        std::shared_ptr<std::atomic<bool>> cancelled;
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_wake.wait(lock, [this] { return m_stop || !m_queue.empty(); });
            if (m_stop)
                return;
            job = std::move(m_queue.front());
            m_queue.pop_front();
            cancelled = m_cancelled;
            m_running_job = true;
        }
        std::string error;
        try {
            job(*cancelled);
        } catch (const std::exception& e) {
            error = e.what();
        } catch (...) {
            error = "unknown error in a background job";
        }
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_running_job = false;
            if (!error.empty())
                m_error = error;
        }
        if (m_on_job_done)
            m_on_job_done();
    }
}

} // namespace cglib::gui
