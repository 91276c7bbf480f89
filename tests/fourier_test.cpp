// The bonus task's transforms: DiscreteFourier2D::transform (the exercise) and
// cglib::fft_2d (the framework's fast transform) against a naive double-precision sum,
// analytic transform pairs, and their invariants (inverse, Parseval, linearity).
#include "test_support.h"

#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/fft.h>
#include <cglib/core/image.h>
#include <cglib/core/parallel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace {

using Direction = DiscreteFourier2D::Direction;
constexpr double pi = 3.14159265358979323846;

struct Size {
    int width;
    int height;
};

std::string name(const Size& s)
{
    return std::to_string(s.width) + "x" + std::to_string(s.height);
}

// The sizes of the round-trip requirement: degenerate, odd, prime, square, non-square.
const Size round_trip_sizes[]
    = { { 1, 1 }, { 1, 7 }, { 7, 1 }, { 2, 2 }, { 3, 5 }, { 16, 16 }, { 31, 17 }, { 127, 128 }, { 384, 384 } };

ComplexImage random_complex(Size size, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> value(-1.0f, 1.0f);
    ComplexImage data(size.width, size.height);
    for (auto& z : data.values)
        z = { value(rng), value(rng) };
    return data;
}

// sqrt(sum |a - b|^2 / sum |b|^2), in double.
double relative_l2(const ComplexImage& a, const ComplexImage& b)
{
    double difference = 0.0, reference = 0.0;
    for (size_t i = 0; i < b.values.size(); ++i) {
        difference += std::norm(std::complex<double>(a.values[i]) - std::complex<double>(b.values[i]));
        reference += std::norm(std::complex<double>(b.values[i]));
    }
    return reference == 0.0 ? std::sqrt(difference) : std::sqrt(difference / reference);
}

double energy(const ComplexImage& a)
{
    double sum = 0.0;
    for (const auto& z : a.values)
        sum += std::norm(std::complex<double>(z));
    return sum;
}

// Equations (1) and (2) of the sheet summed term by term in double, O(M^2 N^2): row k
// (y, M = height), column l (x, N = width).
std::vector<std::complex<double>> naive_transform(const ComplexImage& in, Direction direction)
{
    const int M = in.height, N = in.width;
    const double sign = direction == DiscreteFourier2D::FORWARD ? -1.0 : 1.0;
    std::vector<std::complex<double>> out(in.values.size());
    for (int k = 0; k < M; ++k)
        for (int l = 0; l < N; ++l) {
            std::complex<double> sum = 0.0;
            for (int m = 0; m < M; ++m)
                for (int n = 0; n < N; ++n) {
                    // (1): exponent -2 pi i [m (k/M - 1/2) + n (l/N - 1/2)];
                    // (2): +2 pi i [k (m/M - 1/2) + l (n/N - 1/2)], the same phase with
                    // the roles of input and output index swapped.
                    const double phase = direction == DiscreteFourier2D::FORWARD
                        ? m * (double(k) / M - 0.5) + n * (double(l) / N - 0.5)
                        : k * (double(m) / M - 0.5) + l * (double(n) / N - 0.5);
                    sum += std::complex<double>(in.values[size_t(m) * N + n])
                        * std::polar(1.0, sign * 2.0 * pi * phase);
                }
            out[size_t(k) * N + l] = sum / std::sqrt(double(M) * N);
        }
    return out;
}

double relative_l2(const ComplexImage& a, const std::vector<std::complex<double>>& b)
{
    double difference = 0.0, reference = 0.0;
    for (size_t i = 0; i < b.size(); ++i) {
        difference += std::norm(std::complex<double>(a.values[i]) - b[i]);
        reference += std::norm(b[i]);
    }
    return std::sqrt(difference / reference);
}

// The two implementations under test, each with a name for failure messages.
struct Method {
    const char* name;
    std::function<ComplexImage(const ComplexImage&, Direction)> transform;
};

const Method methods[] = {
    { "dft", [](const ComplexImage& x, Direction d) { return DiscreteFourier2D::transform(x, d); } },
    { "fft", [](const ComplexImage& x, Direction d) { return cglib::fft_2d(x, d); } },
};

} // namespace

// ---- the exercise: DiscreteFourier2D::transform ---------------------------------------

TEST(DiscreteFourier2D, ForwardThenInverseIsIdentity)
{
    for (const Size& size : round_trip_sizes) {
        const ComplexImage x = random_complex(size, 1);
        const ComplexImage back = DiscreteFourier2D::transform(
            DiscreteFourier2D::transform(x, DiscreteFourier2D::FORWARD), DiscreteFourier2D::INVERSE);
        ASSERT_EQ(back.width, size.width);
        ASSERT_EQ(back.height, size.height);
        EXPECT_LT(relative_l2(back, x), 1e-5) << "size " << name(size);
    }
}

TEST(DiscreteFourier2D, InverseThenForwardIsIdentity)
{
    for (const Size& size : round_trip_sizes) {
        const ComplexImage x = random_complex(size, 2);
        const ComplexImage back = DiscreteFourier2D::transform(
            DiscreteFourier2D::transform(x, DiscreteFourier2D::INVERSE), DiscreteFourier2D::FORWARD);
        EXPECT_LT(relative_l2(back, x), 1e-5) << "size " << name(size);
    }
}

TEST(DiscreteFourier2D, DefaultDirectionIsTheInverse)
{
    const ComplexImage x = random_complex({ 5, 4 }, 3);
    const ComplexImage by_default = DiscreteFourier2D::transform(x);
    const ComplexImage inverse = DiscreteFourier2D::transform(x, DiscreteFourier2D::INVERSE);
    EXPECT_EQ(relative_l2(by_default, inverse), 0.0);
}

TEST(DiscreteFourier2D, MatchesNaiveDoubleSum)
{
    const Size sizes[] = { { 1, 1 }, { 1, 7 }, { 7, 1 }, { 2, 2 }, { 3, 5 }, { 8, 6 }, { 13, 11 }, { 16, 9 } };
    for (const Size& size : sizes)
        for (Direction direction : { DiscreteFourier2D::FORWARD, DiscreteFourier2D::INVERSE }) {
            const ComplexImage x = random_complex(size, 4);
            const double error = relative_l2(DiscreteFourier2D::transform(x, direction), naive_transform(x, direction));
            EXPECT_LT(error, 1e-6) << "size " << name(size)
                                   << (direction == DiscreteFourier2D::FORWARD ? " forward" : " inverse");
        }
}

TEST(DiscreteFourier2D, FloatAccumulationAlsoMatchesNaiveSum)
{
    // Float sums of a few terms lose little; the bound is float rounding times the length.
    const ComplexImage x = random_complex({ 13, 11 }, 5);
    const double error
        = relative_l2(DiscreteFourier2D::transform(x, DiscreteFourier2D::FORWARD, DiscreteFourier2D::FLOAT),
            naive_transform(x, DiscreteFourier2D::FORWARD));
    EXPECT_LT(error, 1e-5);
}

TEST(DiscreteFourier2D, EmptyInputGivesEmptyOutput)
{
    const ComplexImage out = DiscreteFourier2D::transform(ComplexImage(0, 0));
    EXPECT_TRUE(out.empty());
    EXPECT_TRUE(DiscreteFourier2D::transform(ComplexImage(0, 5)).empty());
}

TEST(DiscreteFourier2D, InconsistentInputIsRejected)
{
    ComplexImage bad(3, 2);
    bad.values.pop_back();
    EXPECT_THROW(DiscreteFourier2D::transform(bad), std::invalid_argument);
    EXPECT_THROW(cglib::fft_2d(bad, DiscreteFourier2D::FORWARD), std::invalid_argument);
}

TEST(DiscreteFourier2D, ResultDoesNotDependOnThreadCount)
{
    const ComplexImage x = random_complex({ 37, 29 }, 6);
    cglib::set_thread_count(1);
    const ComplexImage one = DiscreteFourier2D::transform(x);
    const ComplexImage fft_one = cglib::fft_2d(x, DiscreteFourier2D::INVERSE);
    cglib::set_thread_count(2);
    const ComplexImage two = DiscreteFourier2D::transform(x);
    const ComplexImage fft_two = cglib::fft_2d(x, DiscreteFourier2D::INVERSE);
    cglib::set_thread_count(0);
    EXPECT_EQ(relative_l2(one, two), 0.0);
    EXPECT_EQ(relative_l2(fft_one, fft_two), 0.0);
}

// ---- invariants and analytic pairs, for both implementations ----------------------------

TEST(Fourier, IsUnitaryParseval)
{
    const Size sizes[] = { { 1, 7 }, { 3, 5 }, { 16, 16 }, { 31, 17 }, { 127, 128 }, { 101, 41 } };
    for (const Method& method : methods)
        for (const Size& size : sizes)
            for (Direction direction : { DiscreteFourier2D::FORWARD, DiscreteFourier2D::INVERSE }) {
                const ComplexImage x = random_complex(size, 7);
                const double before = energy(x);
                const double after = energy(method.transform(x, direction));
                EXPECT_LT(std::abs(after - before) / before, 1e-5) << method.name << " size " << name(size);
            }
}

TEST(Fourier, IsLinear)
{
    const std::complex<float> a(0.75f, -2.0f), b(-1.5f, 0.25f);
    for (const Method& method : methods)
        for (const Size& size : { Size { 31, 17 }, Size { 12, 20 } }) {
            const ComplexImage x = random_complex(size, 8), y = random_complex(size, 9);
            ComplexImage combined(size.width, size.height);
            for (size_t i = 0; i < combined.values.size(); ++i)
                combined.values[i] = a * x.values[i] + b * y.values[i];
            const ComplexImage tx = method.transform(x, DiscreteFourier2D::FORWARD);
            const ComplexImage ty = method.transform(y, DiscreteFourier2D::FORWARD);
            ComplexImage expected(size.width, size.height);
            for (size_t i = 0; i < expected.values.size(); ++i)
                expected.values[i] = a * tx.values[i] + b * ty.values[i];
            EXPECT_LT(relative_l2(method.transform(combined, DiscreteFourier2D::FORWARD), expected), 1e-5)
                << method.name << " size " << name(size);
        }
}

TEST(Fourier, DeltaHasFlatAmplitudeAndLinearPhase)
{
    // x = delta at (n0, m0): X(l, k) = e^{-2 pi i [m0 (k/M - 1/2) + n0 (l/N - 1/2)]} / sqrt(MN).
    for (const Method& method : methods)
        for (const Size& size : { Size { 6, 4 }, Size { 7, 5 }, Size { 31, 17 } }) {
            const int M = size.height, N = size.width, n0 = N / 3, m0 = M - 1;
            ComplexImage x(N, M);
            x.at(n0, m0) = 1.0f;
            const ComplexImage X = method.transform(x, DiscreteFourier2D::FORWARD);
            for (int k = 0; k < M; ++k)
                for (int l = 0; l < N; ++l) {
                    const double phase = -2.0 * pi * (m0 * (double(k) / M - 0.5) + n0 * (double(l) / N - 0.5));
                    const std::complex<double> expected = std::polar(1.0 / std::sqrt(double(M) * N), phase);
                    ASSERT_LT(std::abs(std::complex<double>(X.at(l, k)) - expected), 1e-6)
                        << method.name << " size " << name(size) << " coefficient (" << l << ", " << k << ")";
                }
        }
}

TEST(Fourier, ConstantLandsAtTheCentre)
{
    // For even sizes the centred transform puts a constant c at (N/2, M/2) as c sqrt(MN).
    for (const Method& method : methods)
        for (const Size& size : { Size { 2, 2 }, Size { 8, 6 }, Size { 20, 14 } }) {
            const int M = size.height, N = size.width;
            ComplexImage x(N, M);
            for (auto& z : x.values)
                z = 0.5f;
            const ComplexImage X = method.transform(x, DiscreteFourier2D::FORWARD);
            for (int k = 0; k < M; ++k)
                for (int l = 0; l < N; ++l) {
                    const double expected = (k == M / 2 && l == N / 2) ? 0.5 * std::sqrt(double(M) * N) : 0.0;
                    ASSERT_LT(std::abs(std::complex<double>(X.at(l, k)) - expected), 1e-5)
                        << method.name << " size " << name(size) << " coefficient (" << l << ", " << k << ")";
                }
        }
}

TEST(Fourier, CentreCoefficientInvertsToAConstant)
{
    for (const Method& method : methods) {
        const int M = 6, N = 10;
        ComplexImage X(N, M);
        X.at(N / 2, M / 2) = std::complex<float>(float(std::sqrt(double(M) * N)), 0.0f);
        const ComplexImage x = method.transform(X, DiscreteFourier2D::INVERSE);
        for (int k = 0; k < M; ++k)
            for (int l = 0; l < N; ++l)
                ASSERT_LT(std::abs(std::complex<double>(x.at(l, k)) - 1.0), 1e-5)
                    << method.name << " pixel (" << l << ", " << k << ")";
    }
}

TEST(Fourier, CosineLandsOnTwoMirroredPeaks)
{
    // cos(2 pi (a x / N + b y / M)) has the peaks sqrt(MN) / 2 at (N/2 + a, M/2 + b) and
    // (N/2 - a, M/2 - b); everything else is 0.
    for (const Method& method : methods) {
        const int M = 12, N = 16, a = 3, b = 2;
        ComplexImage x(N, M);
        for (int y = 0; y < M; ++y)
            for (int xx = 0; xx < N; ++xx)
                x.at(xx, y) = float(std::cos(2.0 * pi * (double(a * xx) / N + double(b * y) / M)));
        const ComplexImage X = method.transform(x, DiscreteFourier2D::FORWARD);
        for (int k = 0; k < M; ++k)
            for (int l = 0; l < N; ++l) {
                const bool peak = (l == N / 2 + a && k == M / 2 + b) || (l == N / 2 - a && k == M / 2 - b);
                const double expected = peak ? std::sqrt(double(M) * N) / 2.0 : 0.0;
                ASSERT_LT(std::abs(std::complex<double>(X.at(l, k)) - expected), 1e-5)
                    << method.name << " coefficient (" << l << ", " << k << ")";
            }
    }
}

TEST(Fourier, PhasesStayExactForLongSignals)
{
    // A delta at the last index of a prime length M = 8191 has the spectrum
    // e^{-2 pi i m0 (k/M - 1/2)} / sqrt(M): phases m0 k reach 6.7e7, beyond what a float
    // angle holds (24 bits), so only exactly reduced twiddle factors get every coefficient.
    const int M = 8191;
    const long long m0 = M - 1;
    for (const Method& method : methods)
        for (const Size& size : { Size { M, 1 }, Size { 1, M } }) {
            ComplexImage x(size.width, size.height);
            x.values[static_cast<size_t>(m0)] = 1.0f;
            const ComplexImage X = method.transform(x, DiscreteFourier2D::FORWARD);
            const double amplitude = 1.0 / std::sqrt(double(M));
            double worst = 0.0;
            long long worst_k = 0;
            for (long long k = 0; k < M; ++k) {
                // m0 (k/M - 1/2) = m0 (2k - M) / (2M), reduced modulo 1 turn in integers.
                const long long turns = (((m0 * (2 * k - M)) % (2LL * M)) + 2LL * M) % (2LL * M);
                const std::complex<double> expected = std::polar(amplitude, -pi * double(turns) / M);
                const double error = std::abs(std::complex<double>(X.values[static_cast<size_t>(k)]) - expected);
                if (error > worst) {
                    worst = error;
                    worst_k = k;
                }
            }
            EXPECT_LT(worst / amplitude, 1e-5) << method.name << " size " << name(size) << " coefficient " << worst_k;
        }
}

// ---- the fast transform ------------------------------------------------------------------

TEST(FFT, AgreesWithTheSeparableDft)
{
    // Powers of two, smooth sizes, primes up to the largest direct radix (13) and their
    // product 1001, and sizes with large prime factors that take Bluestein's path (17, 41,
    // 101, 211, 1021).
    const Size sizes[] = { { 1, 1 }, { 2, 1 }, { 1, 16 }, { 8, 4 }, { 12, 45 }, { 7, 11 }, { 13, 26 }, { 1001, 2 },
        { 17, 3 }, { 41, 11 }, { 101, 7 }, { 3, 211 }, { 1021, 2 }, { 64, 60 }, { 384, 384 } };
    for (const Size& size : sizes)
        for (Direction direction : { DiscreteFourier2D::FORWARD, DiscreteFourier2D::INVERSE }) {
            const ComplexImage x = random_complex(size, 10);
            const double error = relative_l2(cglib::fft_2d(x, direction), DiscreteFourier2D::transform(x, direction));
            EXPECT_LT(error, 1e-5) << "size " << name(size)
                                   << (direction == DiscreteFourier2D::FORWARD ? " forward" : " inverse");
        }
}

TEST(FFT, MatchesNaiveDoubleSum)
{
    // Float arithmetic through log2(n) stages: a few float roundings, well below 1e-5.
    const Size sizes[] = { { 1, 1 }, { 1, 7 }, { 7, 1 }, { 3, 5 }, { 16, 9 }, { 17, 19 }, { 23, 4 } };
    for (const Size& size : sizes) {
        const ComplexImage x = random_complex(size, 11);
        const double error
            = relative_l2(cglib::fft_2d(x, DiscreteFourier2D::FORWARD), naive_transform(x, DiscreteFourier2D::FORWARD));
        EXPECT_LT(error, 2e-6) << "size " << name(size);
    }
}

TEST(FFT, ForwardThenInverseIsIdentity)
{
    const Size sizes[] = { { 1, 1 }, { 1, 7 }, { 7, 1 }, { 2, 2 }, { 3, 5 }, { 16, 16 }, { 31, 17 }, { 127, 128 },
        { 384, 384 }, { 707, 9 }, { 1021, 3 } };
    for (const Size& size : sizes) {
        const ComplexImage x = random_complex(size, 12);
        const ComplexImage back
            = cglib::fft_2d(cglib::fft_2d(x, DiscreteFourier2D::FORWARD), DiscreteFourier2D::INVERSE);
        EXPECT_LT(relative_l2(back, x), 1e-5) << "size " << name(size);
    }
}

// ---- the shipped spectrum ------------------------------------------------------------------

namespace {

ComplexImage load_mystery()
{
    return Image::image_to_complex(Image::load(std::string(CGLIB_ASSETS_DIR) + "/mystery.pfm"), Image::SPECTRUM);
}

bool is_power_of_two(int n)
{
    return n > 0 && (n & (n - 1)) == 0;
}

} // namespace

TEST(Mystery, SizeIsNeitherSquareNorAPowerOfTwo)
{
    const ComplexImage spectrum = load_mystery();
    EXPECT_NE(spectrum.width, spectrum.height);
    EXPECT_FALSE(is_power_of_two(spectrum.width)) << spectrum.width;
    EXPECT_FALSE(is_power_of_two(spectrum.height)) << spectrum.height;
}

TEST(Mystery, ReconstructionIsReal)
{
    const ComplexImage spectrum = load_mystery();
    for (const Method& method : methods) {
        const ComplexImage image = method.transform(spectrum, DiscreteFourier2D::INVERSE);
        float largest_real = 0.0f, largest_imaginary = 0.0f;
        for (const auto& z : image.values) {
            largest_real = std::max(largest_real, std::abs(z.real()));
            largest_imaginary = std::max(largest_imaginary, std::abs(z.imag()));
        }
        EXPECT_GT(largest_real, 0.0f) << method.name;
        EXPECT_LT(largest_imaginary, 1e-4f * largest_real) << method.name;
    }
}

TEST(Mystery, ReconstructionIsAGreyImageInTheUnitRange)
{
    // The secret is a grey image in linear light: every value within [0, 1] up to rounding.
    const ComplexImage image = DiscreteFourier2D::transform(load_mystery());
    for (size_t i = 0; i < image.values.size(); ++i)
        ASSERT_TRUE(image.values[i].real() > -1e-4f && image.values[i].real() < 1.0f + 1e-4f)
            << "pixel (" << i % image.width << ", " << i / image.width << ") = " << image.values[i].real();
}

TEST(Mystery, RealPartTransformsBackToTheSpectrum)
{
    // Only the real part is kept (what reconstruction.png shows), so this checks that the
    // spectrum is that of a real image and that forward and inverse agree on it.
    const ComplexImage spectrum = load_mystery();
    const Image grey = Image::complex_to_image(DiscreteFourier2D::transform(spectrum), Image::GREY);
    const ComplexImage again
        = DiscreteFourier2D::transform(Image::image_to_complex(grey, Image::GREY), DiscreteFourier2D::FORWARD);
    EXPECT_LT(relative_l2(again, spectrum), 1e-5);
}
