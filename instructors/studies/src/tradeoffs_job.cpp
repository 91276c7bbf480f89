// cg --tradeoffs: runs the studies in order and says where and how it measured (see
// jobs/tradeoffs_job.h). The studies are in tradeoffs_gauss/fourier/bvh.cpp and
// extremes.cpp, the files they make in tradeoffs_report.cpp.
#include <cglib/studies/tradeoffs_job.h>

#include "tradeoffs_support.h"

#include <cglib/core/parallel.h>
#include <cglib/core/platform.h>
#include <cglib/jobs/interrupt.h>

#include <ctime>
#include <stdexcept>

#ifndef CGLIB_BUILD_TYPE
#define CGLIB_BUILD_TYPE "unknown build type"
#endif

namespace cglib::jobs {
namespace {

std::string utc_now()
{
    const std::time_t now = std::time(nullptr);
    char text[32] = "";
    if (const std::tm* utc = std::gmtime(&now))
        std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", utc);
    return text;
}

bool address_sanitizer()
{
#if defined(__SANITIZE_ADDRESS__)
    return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    return true;
#else
    return false;
#endif
#else
    return false;
#endif
}

std::string build_description()
{
    std::string text = CGLIB_BUILD_TYPE;
#if defined(__clang__)
    text += format(", clang %d.%d", __clang_major__, __clang_minor__);
#elif defined(__GNUC__)
    text += format(", g++ %d.%d", __GNUC__, __GNUC_MINOR__);
#elif defined(_MSC_VER)
    text += format(", MSVC %d", _MSC_VER);
#endif
    if (address_sanitizer())
        text += ", AddressSanitizer (times are not representative)";
    return text;
}

} // namespace

void Table::add(std::vector<Cell> row)
{
    if (row.size() != columns.size())
        throw std::logic_error("table " + name + ": a row of " + std::to_string(row.size()) + " cells for "
            + std::to_string(columns.size()) + " columns");
    rows.push_back(std::move(row));
}

std::size_t Table::column(const std::string& wanted) const
{
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == wanted)
            return i;
    throw std::out_of_range("table " + name + " has no column \"" + wanted + "\"");
}

TradeoffResults run_tradeoffs(const TradeoffOptions& options, Report& report)
{
    const auto start = std::chrono::steady_clock::now();
    TradeoffResults results;
    results.machine = platform::machine_description();
    results.date = utc_now();
    results.threads = thread_count();
    results.build = build_description();
    results.quick = options.quick;
    results.load_before = platform::load_average();
    report.line(format("Trade-offs (%s run): %s, %d thread(s), %s", options.quick ? "quick" : "full",
        results.machine.c_str(), results.threads, results.build.c_str()));
    for (auto* study : { gauss_tradeoffs, fourier_tradeoffs, bvh_tradeoffs, extreme_tradeoffs }) {
        for (Study& s : study(options, report))
            results.studies.push_back(std::move(s));
        throw_if_interrupted();
    }
    results.seconds = tradeoffs::seconds_since(start);
    results.load_after = platform::load_average();
    return results;
}

void run_tradeoffs_job(const TradeoffOptions& options, const std::string& folder, Report& report)
{
    const TradeoffResults results = run_tradeoffs(options, report);
    write_tradeoffs(folder, results, report);
}

} // namespace cglib::jobs
