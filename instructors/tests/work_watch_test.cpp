// The students' functions, measured while they run (jobs/work_watch.h): a filter or a DFT
// that does far more than its estimate passes the limit and ten times its estimate by its
// CPU time, and is reported while it still runs, in one line of the work limit's kind.
#include <cglib/core/complex_image.h>
#include <cglib/core/image.h>
#include <cglib/jobs/work_watch.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

namespace {

namespace jobs = cglib::jobs;

// The messages the handler got while the watched function ran.
struct Reports {
    std::atomic<int> count { 0 };
    std::string first;
};

// Installs a handler that records what it is handed; the watched function runs on.
void record_into(Reports& reports)
{
    jobs::on_work_over_limit([&reports](const jobs::WorkLimitError& error) {
        if (reports.count++ == 0)
            reports.first = error.what();
    });
}

// A filter that computes its Gaussian weights anew at every tap, the whole 1D kernel's sum
// with them: k times the work of the sheet's separable filter, which its estimate counts.
Image filter_with_weights_at_every_tap(const Image& image, int k, float sigma)
{
    Image result(image.width(), image.height());
    const int r = k / 2;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            glm::vec4 sum(0.0f);
            for (int i = -r; i <= r; ++i) {
                float total = 0.0f;
                for (int j = -r; j <= r; ++j)
                    total += std::exp(-float(j * j) / (2.0f * sigma * sigma));
                sum += std::exp(-float(i * i) / (2.0f * sigma * sigma)) / total
                    * image.getPixel(x + i, y, Image::CLAMP);
            }
            result.setPixel(x, y, sum);
        }
    return result;
}

// The 2D DFT summed over all M N terms for each of its M N values, M^2 N^2 in all, where the
// sheet's separable one, which its estimate counts, needs M N (M + N).
ComplexImage dft_over_all_terms(const ComplexImage& input)
{
    ComplexImage output(input.width, input.height);
    const double pi = 3.14159265358979323846;
    for (int v = 0; v < input.height; ++v)
        for (int u = 0; u < input.width; ++u) {
            std::complex<double> sum = 0.0;
            for (int y = 0; y < input.height; ++y)
                for (int x = 0; x < input.width; ++x)
                    sum += std::complex<double>(input.at(x, y))
                        * std::polar(1.0, -2.0 * pi * (double(u * x) / input.width + double(v * y) / input.height));
            output.at(u, v) = std::complex<float>(sum);
        }
    return output;
}

} // namespace

TEST(WorkWatch, AFilterThatComputesItsWeightsAtEveryTapPassesTheLimitWhileItRuns)
{
    // 120 x 120 pixels, 61 taps: the separable filter's estimate is 1.8e6 work units; this one
    // computes 62 exponentials per tap, some 4e7 work units' time or more, past the limit
    // and 10 times the estimate.
    Image image(120, 120);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            image.setPixel(x, y, glm::vec4(float((x * 7 + y * 3) % 11) / 10.0f, 0.5f, 0.25f, 1.0f));
    jobs::set_max_work(1e7);
    Reports reports;
    record_into(reports);
    try {
        jobs::run_watched("photo.png: the slow filter of 120x120 pixels", 120.0 * 120.0 * 122.0,
            [&] { return filter_with_weights_at_every_tap(image, 61, 10.0f); });
        ADD_FAILURE() << "no error after the filter ran past the limit";
    } catch (const jobs::WorkLimitError& error) {
        EXPECT_EQ(std::string(error.what()), reports.first) << "thrown after it returned, as reported while it ran";
    }
    EXPECT_EQ(reports.count.load(), 1) << "reported once, while it ran";
    EXPECT_EQ(reports.first.rfind("photo.png: the slow filter of 120x120 pixels passed the limit while it ran: by its "
                                  "CPU time it had done ",
                  0),
        0u)
        << reports.first;
    EXPECT_NE(reports.first.find(" work units, more than the limit of 1.0e7 that --max-work sets and than 10 times its "
                                 "estimate of 1.8e6, and was not done"),
        std::string::npos)
        << reports.first;
    EXPECT_NE(reports.first.find("; lift it with --max-work N or CGLIB_MAX_WORK=N for an N above "), std::string::npos)
        << reports.first;
    EXPECT_EQ(reports.first.find('\n'), std::string::npos) << "one line: " << reports.first;
}

TEST(WorkWatch, ADftOverAllTermsPassesTheLimitWhileItRuns)
{
    // 64 x 64 values: the sheet's DFT has 5.2e5 terms (1.6e6 work units); this one 1.7e7
    // terms, each with a complex exponential, some 7e7 work units' time or more, past the
    // limit and 10 times the estimate.
    ComplexImage spectrum(64, 64);
    for (int i = 0; i < 64 * 64; ++i)
        spectrum.values[static_cast<size_t>(i)] = { float(i % 7), float(i % 3) };
    jobs::set_max_work(2e6);
    Reports reports;
    record_into(reports);
    EXPECT_THROW(jobs::run_watched("mystery.pfm: the DFT of 64x64 values", 64.0 * 64.0 * 128.0 * 3.0,
                     [&] { return dft_over_all_terms(spectrum); }),
        jobs::WorkLimitError);
    EXPECT_EQ(reports.count.load(), 1);
    EXPECT_EQ(reports.first.rfind("mystery.pfm: the DFT of 64x64 values passed the limit while it ran", 0), 0u)
        << reports.first;
    EXPECT_NE(reports.first.find("more than the limit of 2.0e6 that --max-work sets and than 10 times its estimate of "
                                 "1.6e6"),
        std::string::npos)
        << reports.first;
}

TEST(WorkWatch, WorkWithinTheLimitReturnsItsResult)
{
    jobs::set_max_work(1e9);
    Reports reports;
    record_into(reports);
    EXPECT_EQ(jobs::run_watched("x", 1.0, [] { return 42; }), 42);
    EXPECT_EQ(reports.count.load(), 0);
}

TEST(WorkWatch, WorkSlowerThanItsEstimateByLessThanTheSlackRunsOn)
{
    // A sanitizer's build of the sheet's functions takes a few times its estimate: 0.12 s of
    // spinning (3.2e7 work units at most) on an estimate and limit of 1e7 runs to its end.
    jobs::set_max_work(1e7);
    Reports reports;
    record_into(reports);
    const auto spin = [] {
        const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(120);
        long turns = 0;
        while (std::chrono::steady_clock::now() < end)
            ++turns;
        return turns;
    };
    EXPECT_GT(jobs::run_watched("x", 1e7, spin), 0);
    EXPECT_EQ(reports.count.load(), 0) << reports.first;
}

TEST(WorkWatch, TimeSpentWaitingIsNoWork)
{
    // Only the thread's CPU time counts: a loaded machine, which makes the work take longer,
    // does not make it more. 0.3 s asleep against a limit of 0.04 s of CPU time.
    jobs::set_max_work(1e7);
    Reports reports;
    record_into(reports);
    EXPECT_EQ(jobs::run_watched("x", 1.0,
                  [] {
                      std::this_thread::sleep_for(std::chrono::milliseconds(300));
                      return 1;
                  }),
        1);
    EXPECT_EQ(reports.count.load(), 0) << reports.first;
}

TEST(WorkWatch, TheFunctionsOwnErrorPassesThrough)
{
    jobs::set_max_work(1e9);
    EXPECT_THROW(jobs::run_watched("x", 1.0, []() -> int { throw std::invalid_argument("task 1b: broken"); }),
        std::invalid_argument);
}

TEST(WorkWatch, NoLimitWatchesNothing)
{
    jobs::set_max_work(std::numeric_limits<double>::infinity());
    Reports reports;
    record_into(reports);
    EXPECT_EQ(jobs::run_watched("x", 1.0, [] { return 7; }), 7);
    EXPECT_EQ(reports.count.load(), 0);
}
