// The students' functions, measured while they run (see jobs/work_watch.h).
#include <cglib/jobs/work_watch.h>

#include <cglib/core/platform.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace cglib::jobs {

struct WorkWatch::State {
    std::string what;
    platform::ThreadCpuClock clock; // of the watched thread: made there
    double start_seconds = clock.seconds();
    double estimate = 0.0;
    double limit = 0.0; // the larger of the limit and cpu_time_slack times the estimate
    std::optional<WorkLimitError> error; // set by the watcher, under its lock
};

namespace {

// How often the watcher reads the clocks: often enough that a stop comes within a small
// part of the limit, rarely enough to cost nothing.
constexpr auto watch_interval = std::chrono::milliseconds(20);

// One thread watches every running watch, so that a watch costs a lock, not a thread: the
// trade-off studies time filters of a few microseconds. Made once and never destroyed, as
// its thread may still wait when the program ends.
class Watcher
{
public:
    static Watcher& instance()
    {
        static Watcher* const watcher = new Watcher;
        return *watcher;
    }

    void set_handler(std::function<void(const WorkLimitError&)> handler)
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_handler = std::move(handler);
    }

    void add(WorkWatch::State* watch)
    {
        {
            const std::lock_guard<std::mutex> lock(m_mutex);
            m_watches.push_back(watch);
        }
        m_wake.notify_one();
    }

    // After this, the watcher no longer touches `watch`; its error, if any, is set.
    void remove(WorkWatch::State* watch)
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_watches.erase(std::remove(m_watches.begin(), m_watches.end(), watch), m_watches.end());
    }

private:
    Watcher()
        : m_thread([this] { run(); })
    {
        m_thread.detach();
    }

    void run()
    {
        std::unique_lock<std::mutex> lock(m_mutex);
        for (;;) {
            m_wake.wait(lock, [this] { return !m_watches.empty(); });
            m_wake.wait_for(lock, watch_interval);
            for (WorkWatch::State* watch : m_watches) {
                const double units = (watch->clock.seconds() - watch->start_seconds) / seconds_per_unit;
                if (watch->error || units <= watch->limit)
                    continue;
                watch->error = over_limit_by_cpu_time(watch->what, units, watch->estimate);
                if (!m_handler)
                    continue;
                const std::function<void(const WorkLimitError&)> handler = m_handler;
                const WorkLimitError error = *watch->error;
                lock.unlock();
                handler(error);
                lock.lock();
                break; // the list may have changed meanwhile
            }
        }
    }

    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::vector<WorkWatch::State*> m_watches;
    std::function<void(const WorkLimitError&)> m_handler;
    std::thread m_thread;
};

} // namespace

void on_work_over_limit(std::function<void(const WorkLimitError&)> handler)
{
    Watcher::instance().set_handler(std::move(handler));
}

WorkWatch::WorkWatch(std::string what, double estimated_units)
    : m_state(std::make_unique<State>())
{
    m_state->what = std::move(what);
    m_state->estimate = estimated_units;
    m_state->limit = std::max(max_work(), cpu_time_slack * estimated_units);
    if (std::isfinite(m_state->limit))
        Watcher::instance().add(m_state.get());
}

WorkWatch::~WorkWatch()
{
    Watcher::instance().remove(m_state.get());
}

void WorkWatch::finish()
{
    Watcher::instance().remove(m_state.get());
    if (m_state->error)
        throw *m_state->error;
}

} // namespace cglib::jobs
