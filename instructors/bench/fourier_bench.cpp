// The bonus task's transforms on the course's size (384x384), the sheet's photo size
// (707x900) and a prime square (1021x1021): the separable DFT with float and with double
// accumulation, cglib's fast transform, and FFTW single precision (FFTW_ESTIMATE) when
// libfftw3-dev is installed, in the same run.
//
// Every benchmark reports `rel_error`, the relative L2 error of its forward transform of
// the same random input against a double-precision separable DFT written here, and the
// threads it ran on. FFTW's plan is made once outside the timed loop, as FFTW is meant to
// be used; cglib::fft_2d plans inside each call. FFTW's timed call has no centring and no
// 1/sqrt(MN) scaling, which are applied afterwards for the error only.
//
//   fourier_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/parallel.h>
#include <cglib/methods/fft.h>

#include <benchmark/benchmark.h>

#ifdef CGLIB_HAVE_FFTW3F
#include <fftw3.h>
#endif

#include <cmath>
#include <complex>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace {

constexpr double pi = 3.14159265358979323846;

ComplexImage random_input(int width, int height)
{
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> value(-1.0f, 1.0f);
    ComplexImage data(width, height);
    for (auto& z : data.values)
        z = { value(rng), value(rng) };
    return data;
}

// The forward transform (1) in double throughout: a 1D centred DFT along x of every row,
// then along y of every column, phases reduced exactly modulo 2n.
std::vector<std::complex<double>> centred_dft_1d(const std::vector<std::complex<double>>& x)
{
    const long long n = static_cast<long long>(x.size());
    std::vector<std::complex<double>> table(static_cast<size_t>(2 * n));
    for (long long j = 0; j < 2 * n; ++j)
        table[static_cast<size_t>(j)] = std::polar(1.0, -pi * static_cast<double>(j) / static_cast<double>(n));
    std::vector<std::complex<double>> out(x.size());
    for (long long k = 0; k < n; ++k) {
        std::complex<double> sum = 0.0;
        for (long long m = 0; m < n; ++m) // e^{-2 pi i m (k/n - 1/2)} = e^{-pi i m (2k - n) / n}
            sum += x[static_cast<size_t>(m)]
                * table[static_cast<size_t>((((m * (2 * k - n)) % (2 * n)) + 2 * n) % (2 * n))];
        out[static_cast<size_t>(k)] = sum / std::sqrt(static_cast<double>(n));
    }
    return out;
}

const std::vector<std::complex<double>>& reference(int width, int height)
{
    static std::map<std::pair<int, int>, std::vector<std::complex<double>>> cache;
    auto& result = cache[{ width, height }];
    if (!result.empty())
        return result;
    const ComplexImage input = random_input(width, height);
    result.assign(input.values.begin(), input.values.end());
    cglib::parallel_for(0, height, [&](int y) {
        std::vector<std::complex<double>> row(
            result.begin() + static_cast<long>(y) * width, result.begin() + static_cast<long>(y + 1) * width);
        row = centred_dft_1d(row);
        std::copy(row.begin(), row.end(), result.begin() + static_cast<long>(y) * width);
    });
    cglib::parallel_for(0, width, [&](int x) {
        std::vector<std::complex<double>> column(static_cast<size_t>(height));
        for (int y = 0; y < height; ++y)
            column[static_cast<size_t>(y)] = result[static_cast<size_t>(y) * width + x];
        column = centred_dft_1d(column);
        for (int y = 0; y < height; ++y)
            result[static_cast<size_t>(y) * width + x] = column[static_cast<size_t>(y)];
    });
    return result;
}

double relative_error(const ComplexImage& result, const std::vector<std::complex<double>>& expected)
{
    double difference = 0.0, norm = 0.0;
    for (size_t i = 0; i < expected.size(); ++i) {
        difference += std::norm(std::complex<double>(result.values[i]) - expected[i]);
        norm += std::norm(expected[i]);
    }
    return std::sqrt(difference / norm);
}

// Runs on `threads` threads (0: all), restoring the default afterwards.
struct ThreadScope {
    explicit ThreadScope(int threads) { cglib::set_thread_count(threads); }
    ~ThreadScope() { cglib::set_thread_count(0); }
};

void report(benchmark::State& state, const ComplexImage& result)
{
    const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
    state.counters["rel_error"] = relative_error(result, reference(width, height));
    state.counters["threads"] = cglib::thread_count();
}

void dft(benchmark::State& state, DiscreteFourier2D::Accumulation accumulation)
{
    const ThreadScope scope(static_cast<int>(state.range(2)));
    const ComplexImage input = random_input(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    ComplexImage result;
    for (auto _ : state) {
        result = DiscreteFourier2D::transform(input, DiscreteFourier2D::FORWARD, accumulation);
        benchmark::DoNotOptimize(result.values.data());
    }
    report(state, result);
}

void BM_DftFloat(benchmark::State& state)
{
    dft(state, DiscreteFourier2D::FLOAT);
}
void BM_DftDouble(benchmark::State& state)
{
    dft(state, DiscreteFourier2D::DOUBLE);
}

void BM_CglibFft(benchmark::State& state)
{
    const ThreadScope scope(static_cast<int>(state.range(2)));
    const ComplexImage input = random_input(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    ComplexImage result;
    for (auto _ : state) {
        result = cglib::fft_2d(input, DiscreteFourier2D::FORWARD);
        benchmark::DoNotOptimize(result.values.data());
    }
    report(state, result);
}

#ifdef CGLIB_HAVE_FFTW3F
void BM_Fftw(benchmark::State& state)
{
    const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
    const ComplexImage input = random_input(width, height);
    const size_t count = input.values.size();
    auto* in = static_cast<fftwf_complex*>(fftwf_malloc(sizeof(fftwf_complex) * count));
    auto* out = static_cast<fftwf_complex*>(fftwf_malloc(sizeof(fftwf_complex) * count));
    const fftwf_plan plan = fftwf_plan_dft_2d(height, width, in, out, FFTW_FORWARD, FFTW_ESTIMATE);
    for (size_t i = 0; i < count; ++i) {
        // The centring factor (-1)^(x+y) of (1), applied to the input once.
        const float sign = ((i % width + i / width) & 1) ? -1.0f : 1.0f;
        in[i][0] = sign * input.values[i].real();
        in[i][1] = sign * input.values[i].imag();
    }
    for (auto _ : state) {
        fftwf_execute(plan);
        benchmark::DoNotOptimize(out);
    }
    ComplexImage result(width, height);
    const float scale = static_cast<float>(1.0 / std::sqrt(static_cast<double>(width) * height));
    for (size_t i = 0; i < count; ++i)
        result.values[i] = { scale * out[i][0], scale * out[i][1] };
    const ThreadScope scope(1); // FFTW without its threads library runs on one thread
    report(state, result);
    fftwf_destroy_plan(plan);
    fftwf_free(in);
    fftwf_free(out);
}
#endif

// width, height, threads (0: all hardware threads).
void sizes(benchmark::internal::Benchmark* b, std::initializer_list<int> threads)
{
    for (int t : threads)
        for (auto [w, h] : { std::pair { 384, 384 }, std::pair { 707, 900 }, std::pair { 1021, 1021 } })
            b->Args({ w, h, t });
    b->ArgNames({ "width", "height", "threads" })->Unit(benchmark::kMillisecond)->UseRealTime();
}

} // namespace

BENCHMARK(BM_DftFloat)->Apply([](auto* b) { sizes(b, { 0 }); });
BENCHMARK(BM_DftDouble)->Apply([](auto* b) { sizes(b, { 0 }); });
BENCHMARK(BM_CglibFft)->Apply([](auto* b) { sizes(b, { 1, 0 }); });
#ifdef CGLIB_HAVE_FFTW3F
BENCHMARK(BM_Fftw)->Apply([](auto* b) { sizes(b, { 1 }); });
#endif

BENCHMARK_MAIN();
