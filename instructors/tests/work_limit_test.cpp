// A job's budget (jobs/work_limit.h): the limit and where it comes from, the one-line
// message and its suggestion, the estimates of the three tasks against the documented
// default, and the memory check.
#include "test_support.h"

#include <cglib/jobs/bvh_job.h>
#include <cglib/jobs/fourier_job.h>
#include <cglib/jobs/gauss_job.h>
#include <cglib/jobs/work_limit.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

namespace {

using cglib_test::ScopedEnvironment;

namespace jobs = cglib::jobs;

// The message of check_work(what, units), or "" if it does not throw.
std::string refusal(const std::string& what, double units)
{
    try {
        jobs::check_work(what, units);
    } catch (const jobs::WorkLimitError& error) {
        return error.what();
    }
    return "";
}

// The number after `key` in `message`, as a program reading it back would take it.
double number_after(const std::string& message, const std::string& key)
{
    const auto at = message.find(key);
    return at == std::string::npos ? -1.0 : std::strtod(message.c_str() + at + key.size(), nullptr);
}

// The whole batch jobs' work: both filters for every setting, every render mode.
double gauss_job_work(int width, int height, const std::vector<jobs::GaussSetting>& settings)
{
    double work = 0.0;
    for (const jobs::GaussSetting& setting : settings)
        for (jobs::GaussMethod method : jobs::gauss_methods)
            work += jobs::gauss_work(width, height, setting, method);
    return work;
}

double render_job_work(int width, int height, int depth)
{
    double work = 0.0;
    for (cglib::RenderMode mode : cglib::all_render_modes)
        work += jobs::render_work(width, height, mode, depth);
    return work;
}

} // namespace

TEST(WorkLimit, EnvironmentSetsTheLimitAndTheDefaultHoldsWithoutIt)
{
    ::unsetenv("CGLIB_MAX_WORK");
    EXPECT_EQ(jobs::max_work(), jobs::default_max_work);
    const ScopedEnvironment limit("CGLIB_MAX_WORK", "1.5e3");
    EXPECT_EQ(jobs::max_work(), 1500.0);
    EXPECT_NO_THROW(jobs::check_work("x", 1500.0)) << "work at the limit runs";
    EXPECT_THROW(jobs::check_work("x", 1500.5), jobs::WorkLimitError);
    const ScopedEnvironment no_limit("CGLIB_MAX_WORK", "inf");
    EXPECT_NO_THROW(jobs::check_work("x", 1e300)) << "inf: no limit";
}

TEST(WorkLimit, MalformedEnvironmentIsAnErrorNamingIt)
{
    for (const char* text : { "lots", "0", "-3", "nan", "1e400", "5e10x", " " }) {
        const ScopedEnvironment limit("CGLIB_MAX_WORK", text);
        try {
            jobs::max_work();
            ADD_FAILURE() << "CGLIB_MAX_WORK='" << text << "' was taken";
        } catch (const std::runtime_error& error) {
            EXPECT_EQ(std::string(error.what()).rfind(std::string("CGLIB_MAX_WORK: '") + text + "'", 0), 0u)
                << error.what();
        }
        EXPECT_NE(jobs::work_limit_problem(text), "") << text;
    }
    for (const char* text : { "1", "2e10", "7.5E3", "inf" })
        EXPECT_EQ(jobs::work_limit_problem(text), "") << text;
}

TEST(WorkLimit, MessageIsOneLineNamingWhatTheEstimateTheLimitAndHowToLiftIt)
{
    const ScopedEnvironment limit("CGLIB_MAX_WORK", "1000");
    const std::string message = refusal("spectrum.pfm: the inverse DFT", 123456.0);
    EXPECT_EQ(message.rfind("spectrum.pfm: the inverse DFT needs about 123456 work units (", 0), 0u) << message;
    EXPECT_NE(message.find("more than the limit of 1000 that CGLIB_MAX_WORK sets"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    const double option = number_after(message, "lift it with --max-work ");
    EXPECT_EQ(option, number_after(message, "CGLIB_MAX_WORK=")) << message;
    EXPECT_EQ(option, 130000.0) << "the estimate rounded up to two digits: " << message;
}

TEST(WorkLimit, SuggestedLimitIsNeverBelowTheEstimateAndAtMostTenPercentAbove)
{
    const ScopedEnvironment limit("CGLIB_MAX_WORK", "1");
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> exponent(0.5, 15.0);
    std::vector<double> estimates = { 2.0, 999.5, 999999.4, 1e6, 1e6 + 1.0, 9.96e12, 9.999999e9, 3.000003e12 };
    for (int i = 0; i < 2000; ++i)
        estimates.push_back(std::pow(10.0, exponent(rng)));
    for (double units : estimates) {
        const std::string message = refusal("x", units);
        const double suggestion = number_after(message, "lift it with --max-work ");
        EXPECT_GE(suggestion, units) << message;
        EXPECT_LE(suggestion, units * 1.1 + 1.0) << message;
    }
}

TEST(WorkLimit, DefaultPassesTheSheetsJobsAndRefusesTheIssuesExamples)
{
    // The numbers in work_limit.h: astronaut.png 512 x 512, mystery.pfm 451 x 300, the hall
    // (tree depth 15) at 1024 x 768, each well below the limit.
    const double limit = jobs::default_max_work;
    EXPECT_LT(gauss_job_work(512, 512, jobs::sheet_gauss_settings()), limit / 20);
    EXPECT_LT(jobs::fourier_work(451, 300, "dft"), limit / 20);
    EXPECT_LT(render_job_work(1024, 768, 15), limit / 5);
    // The issue's examples, far above it.
    EXPECT_GT(gauss_job_work(8192, 8192, { { 10.0f, 49 } }), 5 * limit);
    EXPECT_GT(jobs::fourier_work(1000000, 1, "dft"), 100 * limit);
    EXPECT_GT(render_job_work(16384, 16384, 15), 20 * limit);
    // ... and the fast methods' work on them stays below it.
    EXPECT_LT(jobs::fourier_work(1000000, 1, "fft"), limit / 20);
}

TEST(WorkLimit, EstimatesCountEveryStep)
{
    // Pixels x taps; M N (M + N) terms; rays x levels, a shadow ray per pixel in Shaded.
    EXPECT_EQ(jobs::gauss_work(7, 5, { 1.0f, 3 }, jobs::GaussMethod::Filter2D), 7 * 5 * 9 * jobs::filter_tap_units);
    EXPECT_EQ(jobs::gauss_work(7, 5, { 1.0f, 3 }, jobs::GaussMethod::Separable), 7 * 5 * 6 * jobs::filter_tap_units);
    EXPECT_EQ(jobs::fourier_work(7, 5, "dft"), 5 * 7 * 12 * jobs::dft_term_units);
    EXPECT_EQ(jobs::render_work(7, 5, cglib::RenderMode::Normals, 3), 35 * 4 * jobs::ray_level_units);
    EXPECT_EQ(jobs::render_work(7, 5, cglib::RenderMode::Shaded, 3), 2 * 35 * 4 * jobs::ray_level_units);
    EXPECT_EQ(jobs::render_work(7, 5, cglib::RenderMode::Normals, 3, 4), 2 * 2 * 4 * jobs::ray_level_units)
        << "one ray per 4 x 4 block: 2 x 2 rays";
}

TEST(WorkLimit, EstimateLineSaysTheTimeTheWorkAndTheLimit)
{
    ::unsetenv("CGLIB_MAX_WORK");
    const double units = 2.0 / jobs::seconds_per_unit; // two seconds of one core
    EXPECT_EQ(jobs::describe_estimate(units), "estimated 2.0 s on one core (5.4e8 work units, limit 2.0e10)");
    EXPECT_EQ(jobs::describe_estimate(units, 2), "estimated 1.0 s on 2 threads (5.4e8 work units, limit 2.0e10)");
    EXPECT_EQ(jobs::describe_seconds(3.1 * 3600), "3.1 h");
    EXPECT_EQ(jobs::describe_seconds(90), "1.5 min");
}

TEST(WorkLimit, MemoryBeyondTheLimitIsRefusedNamingWhatAndTheLimit)
{
    const ScopedEnvironment limit("CGLIB_MAX_IMAGE_BYTES", "1M");
    EXPECT_NO_THROW(jobs::check_memory("small", 1048576.0));
    try {
        jobs::check_memory("big.png: filtering", jobs::image_bytes(512, 512));
        ADD_FAILURE() << "4 MiB passed a limit of 1 MiB";
    } catch (const std::runtime_error& error) {
        EXPECT_STREQ(error.what(),
            "big.png: filtering needs about 4.0 MiB of memory, more than the 1.0 MiB that "
            "CGLIB_MAX_IMAGE_BYTES allows");
    }
}
