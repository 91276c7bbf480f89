// The registry of extreme cases (see jobs/extremes.h), and their study in cg --tradeoffs.
#include "extremes_cases.h"
#include "tradeoffs_support.h"

#include <cglib/studies/tradeoffs_job.h>

#include <cmath>
#include <stdexcept>

namespace cglib::jobs {
namespace {

std::vector<ExtremeCase> all_cases()
{
    std::vector<ExtremeCase> cases;
    for (auto* make : { gauss_extreme_cases, fourier_extreme_cases, bvh_extreme_cases })
        for (ExtremeCase& c : make())
            cases.push_back(std::move(c));
    return cases;
}

// A case's name: its test's, or for a reported-only case its input.
const std::string& name_of(const Extreme& e)
{
    return e.test.empty() ? e.input : e.test;
}

} // namespace

std::vector<Extreme> extremes()
{
    std::vector<Extreme> list;
    for (const ExtremeCase& c : all_cases())
        list.push_back(c.extreme);
    return list;
}

ExtremeResult measure_extreme(const std::string& name)
{
    for (const ExtremeCase& c : all_cases())
        if (name_of(c.extreme) == name)
            return c.measure();
    throw std::invalid_argument("no extreme case is named \"" + name + "\"");
}

std::vector<Study> extreme_tradeoffs(const TradeoffOptions& options, Report& report)
{
    (void)options; // every case is small: the quick run measures them all too
    using namespace tradeoffs;
    const auto start = std::chrono::steady_clock::now();
    Study study;
    study.task = "Extremes";
    Table& t = study.table;
    t.name = "extremes";
    t.title = "Numerical extremes: each named test's measured error against the bound it asserts";
    t.columns = { "test", "area", "input", "measure", "error", "bound", "holds", "detail" };
    int tests = 0, holding = 0;
    for (const ExtremeCase& c : all_cases()) {
        const ExtremeResult r = c.measure();
        const bool reported_only = std::isnan(c.extreme.bound);
        t.add({ c.extreme.test.empty() ? std::string("(reported only)") : c.extreme.test, c.extreme.area,
            c.extreme.input, c.extreme.measure, r.error, c.extreme.bound,
            std::string(reported_only ? "-"
                    : r.holds()       ? "yes"
                                      : "NO"),
            r.detail });
        if (!reported_only) {
            ++tests;
            holding += r.holds() ? 1 : 0;
        }
    }
    study.findings.push_back(format("%d of %d extreme tests hold their bound.", holding, tests));
    report.line(format("  Extremes: %zu cases in %.1f s", t.rows.size(), seconds_since(start)));
    return { study };
}

} // namespace cglib::jobs
