// Internal to the trade-off studies (tradeoffs_*.cpp): repeated timing, and the few
// numbers every study formats the same way.
#pragma once

#include <cglib/core/parallel.h>
#include <cglib/jobs/interrupt.h>
#include <cglib/studies/tradeoffs_job.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <string>
#include <vector>

namespace cglib::jobs::tradeoffs {

/// Seconds of repeated runs: their median, and the smallest and largest (the spread).
struct Timing {
    double median = 0.0, min = 0.0, max = 0.0;
};

inline double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Runs the framework's parallel parts on one thread while it lives: the sheet's functions
/// run on one, and a comparison with them holds the framework's to the same.
class OneThread
{
public:
    OneThread()
        : m_previous(thread_count())
    {
        set_thread_count(1);
    }
    ~OneThread() { set_thread_count(m_previous); }
    OneThread(const OneThread&) = delete;
    OneThread& operator=(const OneThread&) = delete;

private:
    int m_previous;
};

/// The median, min and max of `seconds` (not empty).
inline Timing summarise(std::vector<double> seconds)
{
    std::sort(seconds.begin(), seconds.end());
    const size_t n = seconds.size();
    const double median = n % 2 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]);
    return { median, seconds.front(), seconds.back() };
}

/// Times `work()` `repeats` times (>= 1) after one run that warms the caches; a first run
/// longer than a tenth of a second warms nothing a second would reuse and counts as the
/// first of the repeats, and one longer than a second is repeated at most 3 times (the
/// median of 3 still shows a spread, and the full run stays within minutes). Throws
/// `Interrupted` after a run once Ctrl-C has arrived (interrupt.h).
template <class Work> Timing time_runs(int repeats, Work&& work)
{
    std::vector<double> seconds;
    const auto first = std::chrono::steady_clock::now();
    work();
    throw_if_interrupted();
    const double first_seconds = seconds_since(first);
    if (first_seconds > 0.1)
        seconds.push_back(first_seconds);
    if (first_seconds > 1.0)
        repeats = std::min(repeats, 3);
    while (int(seconds.size()) < repeats) {
        const auto start = std::chrono::steady_clock::now();
        work();
        seconds.push_back(seconds_since(start));
        throw_if_interrupted();
    }
    return summarise(std::move(seconds));
}

/// Repetitions of a timed point: the median of 3 in a quick run, of 5 otherwise.
inline int repeats(const TradeoffOptions& options)
{
    return options.quick ? 3 : 5;
}

/// The three cells of a timing in milliseconds: median, min, max (columns X, X_min, X_max).
inline void add_ms(std::vector<Cell>& row, const Timing& t)
{
    row.insert(row.end(), { t.median * 1e3, t.min * 1e3, t.max * 1e3 });
}

/// The column names of `add_ms`.
inline std::vector<std::string> ms_columns(const std::string& name)
{
    return { name, name + "_min", name + "_max" };
}

/// The number in a table cell (NaN for a word).
inline double number(const Cell& cell)
{
    const double* value = std::get_if<double>(&cell);
    return value ? *value : std::numeric_limits<double>::quiet_NaN();
}

} // namespace cglib::jobs::tradeoffs
