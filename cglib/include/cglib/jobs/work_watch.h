/// \file
/// The students' filters and DFT, measured while they run. They cannot be stopped from
/// inside and call nothing of the framework per term, so what they do is measured in time:
/// the CPU time of their thread, in work units at `seconds_per_unit` (work_limit.h), read
/// by a second thread every few milliseconds. CPU time stands for work only roughly, so a
/// function is stopped once it passes both the limit and `cpu_time_slack` times its
/// estimate: a filter that computes its weights at every tap, or a DFT summed over all M N
/// terms for each of its M N values, although its estimate stayed below the limit; not the
/// sheet's functions in a sanitizer's build.
#pragma once

#include <cglib/jobs/work_limit.h>

#include <functional>
#include <memory>
#include <string>

namespace cglib::jobs {

/// What the program does once a watched function passes the limit, called on the watching
/// thread while the function still runs: `cg` prints the error and ends the process, before
/// anything of the job is written. Without a handler (the viewer, tests), or once the
/// handler returns, the function runs on, and `run_watched` throws the error when it
/// returns. Set it before any job starts.
void on_work_over_limit(std::function<void(const WorkLimitError&)> handler);

/// Watches the calling thread's CPU time from its construction on.
class WorkWatch
{
public:
    struct State;

    /// `what` names the work in the message, e.g. "the 2D filter (sigma 5, 9x9) of
    /// 512x512 pixels"; `estimated_units` is what it should take (work_limit.h).
    WorkWatch(std::string what, double estimated_units);
    /// Stops watching.
    ~WorkWatch();
    WorkWatch(const WorkWatch&) = delete;
    WorkWatch& operator=(const WorkWatch&) = delete;

    /// Stops watching; throws the `WorkLimitError` if the limit was passed meanwhile.
    void finish();

private:
    std::unique_ptr<State> m_state;
};

/// `function()`, watched by a `WorkWatch`.
template <class Function> auto run_watched(const std::string& what, double estimated_units, Function&& function)
{
    WorkWatch watch(what, estimated_units);
    auto result = function();
    watch.finish();
    return result;
}

} // namespace cglib::jobs
