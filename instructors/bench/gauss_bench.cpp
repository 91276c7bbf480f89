// Task 1 benchmark: Image::filter and Image::filter_separable on the sheet's figure size
// (707x900 RGBA float) for the sheet's two settings, with 1 and 2 threads, beside OpenCV's
// filter2D and sepFilter2D on the same pixels in the same run (when OpenCV is installed).
//
// The 2D filter must do width x height x 4 x taps^2 multiply-adds; its counter "mul-add/s"
// is that floor divided by the time. BM_PeakMulAdd measures what one core reaches on
// independent register-resident multiply-adds compiled with the same flags: the machine's
// throughput the 2D filter is held against.
#include <cglib/core/image.h>
#include <cglib/core/parallel.h>

#include <benchmark/benchmark.h>

#ifdef CGLIB_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

#include <random>

namespace {

constexpr int width = 707, height = 900;

const Image& test_image()
{
    static const Image image = [] {
        std::mt19937 random(1);
        std::uniform_real_distribution<float> value(0.0f, 1.0f);
        Image result(width, height);
        for (glm::vec4& p : result.pixels())
            p = glm::vec4(value(random), value(random), value(random), 1.0f);
        return result;
    }();
    return image;
}

// The sheet's settings, figure 1: sigma 5 with 9x9 and sigma 10 with 49x49.
float sigma_for(int kernel_size)
{
    return kernel_size == 9 ? 5.0f : 10.0f;
}

void set_counters(benchmark::State& state, int kernel_size, bool two_dimensional)
{
    const double pixels = double(width) * height;
    const double taps = two_dimensional ? double(kernel_size) * kernel_size : 2.0 * kernel_size;
    state.counters["mul-add/s"]
        = benchmark::Counter(pixels * 4.0 * taps, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["pixels/s"] = benchmark::Counter(pixels, benchmark::Counter::kIsIterationInvariantRate);
    state.SetLabel(std::to_string(kernel_size) + "x" + std::to_string(kernel_size) + ", "
        + std::to_string(state.range(1)) + " thread(s)");
}

void BM_Filter2D(benchmark::State& state)
{
    const int kernel_size = static_cast<int>(state.range(0));
    cglib::set_thread_count(static_cast<int>(state.range(1)));
    const std::vector<float> kernel = Image::create_gaussian_kernel_2d(kernel_size, sigma_for(kernel_size));
    for (auto _ : state)
        benchmark::DoNotOptimize(test_image().filter(kernel, kernel_size, Image::CLAMP));
    set_counters(state, kernel_size, true);
}

void BM_FilterSeparable(benchmark::State& state)
{
    const int kernel_size = static_cast<int>(state.range(0));
    cglib::set_thread_count(static_cast<int>(state.range(1)));
    const std::vector<float> kernel = Image::create_gaussian_kernel_1d(kernel_size, sigma_for(kernel_size));
    for (auto _ : state)
        benchmark::DoNotOptimize(test_image().filter_separable(kernel, Image::CLAMP));
    set_counters(state, kernel_size, false);
}

#ifdef CGLIB_HAVE_OPENCV
const cv::Mat& test_mat()
{
    // The same pixels as test_image(), as a 4-channel float matrix.
    static const cv::Mat mat = [] {
        cv::Mat result(height, width, CV_32FC4);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const glm::vec4& p = test_image().pixel(x, y);
                result.at<cv::Vec4f>(y, x) = cv::Vec4f(p.r, p.g, p.b, p.a);
            }
        return result;
    }();
    return mat;
}

// BORDER_REPLICATE is cglib's CLAMP. With range(2) == 1 every call writes into a fresh
// matrix, as Image::filter returns a fresh image (its pages are new memory to touch);
// with 0 the output matrix of the previous call is reused, OpenCV's best case.
void BM_OpenCV_filter2D(benchmark::State& state)
{
    const int kernel_size = static_cast<int>(state.range(0));
    cv::setNumThreads(static_cast<int>(state.range(1)));
    const std::vector<float> k = Image::create_gaussian_kernel_2d(kernel_size, sigma_for(kernel_size));
    const cv::Mat kernel(kernel_size, kernel_size, CV_32F, const_cast<float*>(k.data()));
    const bool fresh_output = state.range(2) != 0;
    cv::Mat out;
    for (auto _ : state) {
        if (fresh_output)
            out.release();
        cv::filter2D(test_mat(), out, CV_32F, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
        benchmark::DoNotOptimize(out.data);
    }
    set_counters(state, kernel_size, true);
    state.SetLabel(state.range(2) ? "fresh output" : "reused output");
}

void BM_OpenCV_sepFilter2D(benchmark::State& state)
{
    const int kernel_size = static_cast<int>(state.range(0));
    cv::setNumThreads(static_cast<int>(state.range(1)));
    const std::vector<float> k = Image::create_gaussian_kernel_1d(kernel_size, sigma_for(kernel_size));
    const cv::Mat kernel(kernel_size, 1, CV_32F, const_cast<float*>(k.data()));
    const bool fresh_output = state.range(2) != 0;
    cv::Mat out;
    for (auto _ : state) {
        if (fresh_output)
            out.release();
        cv::sepFilter2D(test_mat(), out, CV_32F, kernel, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
        benchmark::DoNotOptimize(out.data);
    }
    set_counters(state, kernel_size, false);
    state.SetLabel(state.range(2) ? "fresh output" : "reused output");
}

void opencv_settings(benchmark::internal::Benchmark* b)
{
    for (int kernel_size : { 9, 49 })
        for (int threads : { 1, 2 })
            for (int fresh_output : { 1, 0 })
                b->Args({ kernel_size, threads, fresh_output });
    b->Unit(benchmark::kMillisecond)->UseRealTime();
}
#endif

// Independent multiply-add chains, more than a core can keep in flight, so that latency
// hides and only throughput counts.
void BM_PeakMulAdd(benchmark::State& state)
{
    constexpr int chains = 64;
    constexpr int steps = 1 << 14;
    float acc[chains];
    for (int i = 0; i < chains; ++i)
        acc[i] = 1e-3f * i;
    float a = 0.999999f, b = 1e-7f;
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    for (auto _ : state) {
        for (int s = 0; s < steps; ++s)
            for (int i = 0; i < chains; ++i)
                acc[i] = acc[i] * a + b;
        benchmark::DoNotOptimize(acc);
    }
    state.counters["mul-add/s"]
        = benchmark::Counter(double(chains) * steps, benchmark::Counter::kIsIterationInvariantRate);
    state.SetLabel("one core");
}

void settings(benchmark::internal::Benchmark* b)
{
    for (int kernel_size : { 9, 49 })
        for (int threads : { 1, 2 })
            b->Args({ kernel_size, threads });
    b->Unit(benchmark::kMillisecond)->UseRealTime();
}

} // namespace

BENCHMARK(BM_PeakMulAdd)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Filter2D)->Apply(settings);
BENCHMARK(BM_FilterSeparable)->Apply(settings);
#ifdef CGLIB_HAVE_OPENCV
BENCHMARK(BM_OpenCV_filter2D)->Apply(opencv_settings);
BENCHMARK(BM_OpenCV_sepFilter2D)->Apply(opencv_settings);
#endif

BENCHMARK_MAIN();
