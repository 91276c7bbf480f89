// A job's work limit and memory check (see jobs/work_limit.h).
#include <cglib/jobs/work_limit.h>

#include <cglib/core/input_file.h>
#include <cglib/jobs/batch.h>

#include <glm/vec4.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace cglib::jobs {
namespace {

std::atomic<double> option_limit { 0.0 }; // 0: --max-work not given

const char* const environment_name = "CGLIB_MAX_WORK";

// The limit `text` gives, or 0 if it gives none.
double parse_limit(const std::string& text)
{
    char* end = nullptr;
    errno = 0;
    const double units = std::strtod(text.c_str(), &end);
    const bool whole = !text.empty() && end == text.c_str() + text.size();
    return whole && errno != ERANGE && units > 0.0 ? units : 0.0; // not NaN; infinity: no limit
}

// The limit CGLIB_MAX_WORK sets, or 0 if it is not set.
double environment_limit()
{
    const char* text = std::getenv(environment_name);
    if (!text || !*text)
        return 0.0;
    if (const std::string problem = work_limit_problem(text); !problem.empty())
        throw std::runtime_error(std::string(environment_name) + ": " + problem);
    return parse_limit(text);
}

// `units` rounded up to two significant digits, so that the limit it suggests lets the job run.
double rounded_up(double units)
{
    if (!(units > 0.0) || !std::isfinite(units))
        return units;
    const double step = std::pow(10.0, std::floor(std::log10(units)) - 1.0);
    return std::ceil(units / step * (1.0 - 1e-12)) * step;
}

} // namespace

std::string work_limit_problem(const std::string& text)
{
    if (parse_limit(text) > 0.0)
        return "";
    return "'" + text + "' is not a number of work units > 0 (e.g. 5e10, or inf for no limit)";
}

void set_max_work(double units)
{
    if (!(units > 0.0))
        throw std::invalid_argument("the work limit must be a number > 0, got " + std::to_string(units));
    option_limit = units;
}

double max_work()
{
    if (const double option = option_limit; option > 0.0)
        return option;
    const double environment = environment_limit();
    return environment > 0.0 ? environment : default_max_work;
}

namespace {

// " that --max-work sets", " that CGLIB_MAX_WORK sets" or "": where the limit comes from.
std::string limit_source()
{
    return option_limit > 0.0 ? " that --max-work sets" : environment_limit() > 0.0 ? " that CGLIB_MAX_WORK sets" : "";
}

// "3.1 h on one core", "12 min on 2 threads".
std::string duration_on(double units, int threads)
{
    return describe_seconds(estimated_seconds(units, threads))
        + (threads > 1 ? format(" on %d threads", threads) : std::string(" on one core"));
}

// "; lift it with --max-work X or CGLIB_MAX_WORK=X" for a job of `units`.
std::string lift_advice(double units)
{
    // The suggestion must parse to at least `units` wherever it is typed in again.
    double suggestion = rounded_up(units);
    while (std::strtod(describe_work(suggestion).c_str(), nullptr) < units)
        suggestion = rounded_up(suggestion * 1.01);
    const std::string lifted = describe_work(suggestion);
    return "; lift it with --max-work " + lifted + " or " + environment_name + "=" + lifted;
}

// The advice for a job whose whole is not known, only that it needs more than `units`.
std::string lift_above_advice(double units)
{
    return std::string("; lift it with --max-work N or ") + environment_name + "=N for an N above "
        + describe_work(units) + ", or inf for no limit";
}

} // namespace

void check_work(const std::string& what, double units, int threads)
{
    const double limit = max_work();
    if (units <= limit)
        return;
    throw WorkLimitError(what + " needs about " + describe_work(units) + " work units (" + duration_on(units, threads)
        + "), more than the limit of " + describe_work(limit) + limit_source() + lift_advice(units));
}

std::uint64_t tests_within(double units)
{
    const double tests = std::floor(units / test_units);
    if (!(tests < 1.8e19))
        return std::numeric_limits<std::uint64_t>::max();
    return tests >= 1.0 ? static_cast<std::uint64_t>(tests) : 1;
}

WorkLimitError over_limit_while_running(
    const std::string& what, double measured_units, double fraction_done, const std::string& done_what, int threads)
{
    const std::string passed = what + " passed the limit of " + describe_work(max_work()) + " work units"
        + limit_source() + " while it ran: it had measured " + describe_work(measured_units) + " work units";
    if (!(fraction_done > 0.0))
        return WorkLimitError(passed + " and was not done, so all of it needs more than that ("
            + duration_on(measured_units, threads) + ")" + lift_above_advice(measured_units));
    // What it needs in all at the rate it measured; at least what it measured.
    const double whole = std::max(measured_units, measured_units / fraction_done);
    return WorkLimitError(passed + " at " + format("%.0f %%", 100.0 * std::min(fraction_done, 1.0)) + " " + done_what
        + ", so all of it needs about " + describe_work(whole) + " (" + duration_on(whole, threads) + ")"
        + lift_advice(whole));
}

WorkLimitError over_limit_by_cpu_time(const std::string& what, double measured_units, double estimated_units)
{
    return WorkLimitError(what + " passed the limit while it ran: by its CPU time it had done "
        + describe_work(measured_units) + " work units, more than the limit of " + describe_work(max_work())
        + limit_source() + " and than " + format("%.0f", cpu_time_slack) + " times its estimate of "
        + describe_work(estimated_units) + ", and was not done" + lift_above_advice(measured_units));
}

double estimated_seconds(double units, int threads)
{
    return units * seconds_per_unit / (threads > 1 ? threads : 1);
}

std::string describe_estimate(double units, int threads)
{
    return "estimated " + duration_on(units, threads) + " (" + describe_work(units) + " work units, "
        + (std::isinf(max_work()) ? std::string("no limit") : "limit " + describe_work(max_work())) + ")";
}

std::string describe_work(double units)
{
    if (!std::isfinite(units))
        return units > 0.0 ? "infinitely many" : "?";
    if (units < 1e6)
        return format("%.0f", units);
    int exponent = static_cast<int>(std::floor(std::log10(units)));
    double mantissa = std::round(units / std::pow(10.0, exponent) * 10.0) / 10.0;
    if (mantissa >= 10.0) {
        mantissa /= 10.0;
        ++exponent;
    }
    return format("%.1fe%d", mantissa, exponent);
}

std::string describe_seconds(double seconds)
{
    if (seconds < 0.1)
        return "under 0.1 s";
    if (seconds < 10.0)
        return format("%.1f s", seconds);
    if (seconds < 60.0)
        return format("%.0f s", seconds);
    if (seconds < 3600.0)
        return format("%.1f min", seconds / 60.0);
    if (seconds < 2.0 * 86400.0)
        return format("%.1f h", seconds / 3600.0);
    return format("%.0f days", seconds / 86400.0);
}

double image_bytes(int width, int height)
{
    return static_cast<double>(width) * static_cast<double>(height) * static_cast<double>(sizeof(glm::vec4));
}

void check_memory(const std::string& what, double bytes)
{
    const std::uint64_t limit = image_memory_limit();
    if (limit == 0 || bytes <= static_cast<double>(limit))
        return;
    const bool lowered = limit != physical_memory_bytes();
    const std::uint64_t needed
        = bytes < 1.8e19 ? static_cast<std::uint64_t>(bytes) : std::numeric_limits<std::uint64_t>::max();
    throw std::runtime_error(what + " needs about " + describe_bytes(needed) + " of memory, more than the "
        + describe_bytes(limit) + (lowered ? " that CGLIB_MAX_IMAGE_BYTES allows" : " this machine has"));
}

} // namespace cglib::jobs
