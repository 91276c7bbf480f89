/// \file
/// `ProgressReporter`: how much of a long job is done, shared by the threads that do it and
/// read by whoever shows it (the batch mode's progress bar, the viewer's status line).
/// It only counts; it never prints.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

namespace cglib {

/// Counts finished units of work (tiles, rows, ...) out of a known total. `add` may be called
/// from any number of threads at once; the getters may be called from any thread meanwhile.
class ProgressReporter
{
public:
    /// A reporter for `total_work` units (>= 0), its clock started now.
    /// Throws `std::invalid_argument` for a negative total.
    explicit ProgressReporter(std::int64_t total_work = 0);

    /// Starts over: nothing done of `total_work` units, the clock restarted. Not to be called
    /// while other threads still `add`.
    void reset(std::int64_t total_work);
    /// Records `units` (>= 0) more finished units. Never counts past the total.
    void add(std::int64_t units = 1);

    /// Finished units, in [0, total()].
    std::int64_t done() const { return m_done.load(std::memory_order_relaxed); }
    /// The total set at construction or by the last `reset`.
    std::int64_t total() const { return m_total; }
    /// done() / total() in [0, 1]; 1 for an empty job.
    double fraction() const;
    /// True when every unit is done.
    bool finished() const { return done() >= m_total; }
    /// Seconds since construction or the last `reset`.
    double elapsed_seconds() const;
    /// Seconds still to go at the average rate so far; 0 when finished, and a negative value
    /// while nothing is done yet (no rate known).
    double remaining_seconds() const;

private:
    std::int64_t m_total = 0;
    std::atomic<std::int64_t> m_done { 0 };
    std::chrono::steady_clock::time_point m_start;
};

/// One line of text for a terminal, e.g. `[##########          ]  50%  1.2 s, 1.2 s left`:
/// a bar of `bar_width` (>= 1) cells, the percentage, and the times. No newline; the caller
/// prints it (after a carriage return to redraw it in place).
std::string progress_bar(const ProgressReporter& progress, int bar_width = 40);

} // namespace cglib
