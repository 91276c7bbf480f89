#include <cglib/core/progress.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace cglib {

ProgressReporter::ProgressReporter(std::int64_t total_work)
{
    reset(total_work);
}

void ProgressReporter::reset(std::int64_t total_work)
{
    if (total_work < 0)
        throw std::invalid_argument("progress: total work must be >= 0, got " + std::to_string(total_work));
    m_total = total_work;
    m_done.store(0, std::memory_order_relaxed);
    m_start = std::chrono::steady_clock::now();
}

void ProgressReporter::add(std::int64_t units)
{
    if (units <= 0)
        return;
    // A compare-exchange loop rather than fetch_add, so that done() never exceeds the total
    // even if a caller over-reports.
    std::int64_t current = m_done.load(std::memory_order_relaxed);
    while (!m_done.compare_exchange_weak(current, std::min(m_total, current + units), std::memory_order_relaxed)) { }
}

double ProgressReporter::fraction() const
{
    return m_total == 0 ? 1.0 : static_cast<double>(done()) / static_cast<double>(m_total);
}

double ProgressReporter::elapsed_seconds() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
}

double ProgressReporter::remaining_seconds() const
{
    const std::int64_t finished_units = done();
    if (finished_units >= m_total)
        return 0.0;
    if (finished_units == 0)
        return -1.0;
    return elapsed_seconds() * static_cast<double>(m_total - finished_units) / static_cast<double>(finished_units);
}

std::string progress_bar(const ProgressReporter& progress, int bar_width)
{
    if (bar_width < 1)
        throw std::invalid_argument("progress_bar: bar width must be >= 1, got " + std::to_string(bar_width));
    const double fraction = progress.fraction();
    const int filled = std::clamp(static_cast<int>(fraction * bar_width), 0, bar_width);
    std::string line = "[" + std::string(static_cast<size_t>(filled), '#')
        + std::string(static_cast<size_t>(bar_width - filled), ' ') + "]";
    char numbers[96];
    const double remaining = progress.remaining_seconds();
    if (remaining < 0.0)
        std::snprintf(
            numbers, sizeof numbers, " %3d%%  %.1f s", static_cast<int>(fraction * 100.0), progress.elapsed_seconds());
    else
        std::snprintf(numbers, sizeof numbers, " %3d%%  %.1f s, %.1f s left", static_cast<int>(fraction * 100.0),
            progress.elapsed_seconds(), remaining);
    return line + numbers;
}

} // namespace cglib
