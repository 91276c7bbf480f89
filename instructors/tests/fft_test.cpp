// Instructors only: the framework's fast transform cglib::fft_2d (not in the students'
// package) against the sheet's equations summed term by term and in long double
// (cglib/oracles/dft.h),
// analytic transform pairs and its invariants (inverse, Parseval, linearity), and the
// shipped spectrum assets/mystery.pfm, which tools/make_mystery makes with it.
#include "test_support.h"

#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/core/parallel.h>
#include <cglib/methods/fft.h>
#include <cglib/oracles/dft.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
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
double relative_l2(const ComplexImage& a, const std::vector<std::complex<double>>& b)
{
    double difference = 0.0, reference = 0.0;
    for (size_t i = 0; i < b.size(); ++i) {
        difference += std::norm(std::complex<double>(a.values[i]) - b[i]);
        reference += std::norm(b[i]);
    }
    return reference == 0.0 ? std::sqrt(difference) : std::sqrt(difference / reference);
}

double relative_l2(const ComplexImage& a, const ComplexImage& b)
{
    return relative_l2(a, std::vector<std::complex<double>>(b.values.begin(), b.values.end()));
}

double energy(const ComplexImage& a)
{
    double sum = 0.0;
    for (const auto& z : a.values)
        sum += std::norm(std::complex<double>(z));
    return sum;
}

ComplexImage fft(const ComplexImage& x, Direction direction)
{
    return cglib::fft_2d(x, direction);
}

} // namespace

TEST(FFT, AgreesWithTheSeparableDoubleTransform)
{
    // Powers of two, smooth sizes, primes up to the largest direct radix (13) and their
    // product 1001, and sizes with large prime factors that take Bluestein's path (17, 41,
    // 101, 211, 1021).
    const Size sizes[] = { { 1, 1 }, { 2, 1 }, { 1, 16 }, { 8, 4 }, { 12, 45 }, { 7, 11 }, { 13, 26 }, { 1001, 2 },
        { 17, 3 }, { 41, 11 }, { 101, 7 }, { 3, 211 }, { 1021, 2 }, { 64, 60 }, { 384, 384 } };
    for (const Size& size : sizes)
        for (Direction direction : { DiscreteFourier2D::FORWARD, DiscreteFourier2D::INVERSE }) {
            const ComplexImage x = random_complex(size, 10);
            const double error = relative_l2(fft(x, direction), cglib::oracles::dft_separable(x, direction));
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
        const double error = relative_l2(
            fft(x, DiscreteFourier2D::FORWARD), cglib::oracles::dft_term_by_term(x, DiscreteFourier2D::FORWARD));
        EXPECT_LT(error, 2e-6) << "size " << name(size);
    }
}

TEST(FFT, ForwardThenInverseIsIdentity)
{
    const Size sizes[] = { { 1, 1 }, { 1, 7 }, { 7, 1 }, { 2, 2 }, { 3, 5 }, { 16, 16 }, { 31, 17 }, { 127, 128 },
        { 384, 384 }, { 707, 9 }, { 1021, 3 } };
    for (const Size& size : sizes) {
        const ComplexImage x = random_complex(size, 12);
        const ComplexImage back = fft(fft(x, DiscreteFourier2D::FORWARD), DiscreteFourier2D::INVERSE);
        EXPECT_LT(relative_l2(back, x), 1e-5) << "size " << name(size);
    }
}

TEST(FFT, IsUnitaryParseval)
{
    const Size sizes[] = { { 1, 7 }, { 3, 5 }, { 16, 16 }, { 31, 17 }, { 127, 128 }, { 101, 41 } };
    for (const Size& size : sizes)
        for (Direction direction : { DiscreteFourier2D::FORWARD, DiscreteFourier2D::INVERSE }) {
            const ComplexImage x = random_complex(size, 7);
            const double before = energy(x);
            const double after = energy(fft(x, direction));
            EXPECT_LT(std::abs(after - before) / before, 1e-5) << "size " << name(size);
        }
}

TEST(FFT, IsLinear)
{
    const std::complex<float> a(0.75f, -2.0f), b(-1.5f, 0.25f);
    for (const Size& size : { Size { 31, 17 }, Size { 12, 20 } }) {
        const ComplexImage x = random_complex(size, 8), y = random_complex(size, 9);
        ComplexImage combined(size.width, size.height);
        for (size_t i = 0; i < combined.values.size(); ++i)
            combined.values[i] = a * x.values[i] + b * y.values[i];
        const ComplexImage tx = fft(x, DiscreteFourier2D::FORWARD);
        const ComplexImage ty = fft(y, DiscreteFourier2D::FORWARD);
        ComplexImage expected(size.width, size.height);
        for (size_t i = 0; i < expected.values.size(); ++i)
            expected.values[i] = a * tx.values[i] + b * ty.values[i];
        EXPECT_LT(relative_l2(fft(combined, DiscreteFourier2D::FORWARD), expected), 1e-5) << "size " << name(size);
    }
}

TEST(FFT, DeltaHasFlatAmplitudeAndLinearPhase)
{
    // x = delta at (n0, m0): X(l, k) = e^{-2 pi i [m0 (k/M - 1/2) + n0 (l/N - 1/2)]} / sqrt(MN).
    for (const Size& size : { Size { 6, 4 }, Size { 7, 5 }, Size { 31, 17 } }) {
        const int M = size.height, N = size.width, n0 = N / 3, m0 = M - 1;
        ComplexImage x(N, M);
        x.at(n0, m0) = 1.0f;
        const ComplexImage X = fft(x, DiscreteFourier2D::FORWARD);
        for (int k = 0; k < M; ++k)
            for (int l = 0; l < N; ++l) {
                const double phase = -2.0 * pi * (m0 * (double(k) / M - 0.5) + n0 * (double(l) / N - 0.5));
                const std::complex<double> expected = std::polar(1.0 / std::sqrt(double(M) * N), phase);
                ASSERT_LT(std::abs(std::complex<double>(X.at(l, k)) - expected), 1e-6)
                    << "size " << name(size) << " coefficient (" << l << ", " << k << ")";
            }
    }
}

TEST(FFT, ConstantLandsAtTheCentre)
{
    for (const Size& size : { Size { 2, 2 }, Size { 8, 6 }, Size { 20, 14 } }) {
        const int M = size.height, N = size.width;
        ComplexImage x(N, M);
        for (auto& z : x.values)
            z = 0.5f;
        const ComplexImage X = fft(x, DiscreteFourier2D::FORWARD);
        for (int k = 0; k < M; ++k)
            for (int l = 0; l < N; ++l) {
                const double expected = (k == M / 2 && l == N / 2) ? 0.5 * std::sqrt(double(M) * N) : 0.0;
                ASSERT_LT(std::abs(std::complex<double>(X.at(l, k)) - expected), 1e-5)
                    << "size " << name(size) << " coefficient (" << l << ", " << k << ")";
            }
    }
}

TEST(FFT, CentreCoefficientInvertsToAConstant)
{
    const int M = 6, N = 10;
    ComplexImage X(N, M);
    X.at(N / 2, M / 2) = std::complex<float>(float(std::sqrt(double(M) * N)), 0.0f);
    const ComplexImage x = fft(X, DiscreteFourier2D::INVERSE);
    for (int k = 0; k < M; ++k)
        for (int l = 0; l < N; ++l)
            ASSERT_LT(std::abs(std::complex<double>(x.at(l, k)) - 1.0), 1e-5) << "pixel (" << l << ", " << k << ")";
}

TEST(FFT, CosineLandsOnTwoMirroredPeaks)
{
    const int M = 12, N = 16, a = 3, b = 2;
    ComplexImage x(N, M);
    for (int y = 0; y < M; ++y)
        for (int xx = 0; xx < N; ++xx)
            x.at(xx, y) = float(std::cos(2.0 * pi * (double(a * xx) / N + double(b * y) / M)));
    const ComplexImage X = fft(x, DiscreteFourier2D::FORWARD);
    for (int k = 0; k < M; ++k)
        for (int l = 0; l < N; ++l) {
            const bool peak = (l == N / 2 + a && k == M / 2 + b) || (l == N / 2 - a && k == M / 2 - b);
            const double expected = peak ? std::sqrt(double(M) * N) / 2.0 : 0.0;
            ASSERT_LT(std::abs(std::complex<double>(X.at(l, k)) - expected), 1e-5)
                << "coefficient (" << l << ", " << k << ")";
        }
}

TEST(FFT, PhasesStayExactForLongSignals)
{
    // A delta at the last index of the prime length 8191: phases m0 k up to 6.7e7, beyond
    // a float angle, so only exactly reduced twiddle factors get every coefficient.
    const int M = 8191;
    const long long m0 = M - 1;
    for (const Size& size : { Size { M, 1 }, Size { 1, M } }) {
        ComplexImage x(size.width, size.height);
        x.values[static_cast<size_t>(m0)] = 1.0f;
        const ComplexImage X = fft(x, DiscreteFourier2D::FORWARD);
        const double amplitude = 1.0 / std::sqrt(double(M));
        double worst = 0.0;
        long long worst_k = 0;
        for (long long k = 0; k < M; ++k) {
            const long long turns = (((m0 * (2 * k - M)) % (2LL * M)) + 2LL * M) % (2LL * M);
            const std::complex<double> expected = std::polar(amplitude, -pi * double(turns) / M);
            const double error = std::abs(std::complex<double>(X.values[static_cast<size_t>(k)]) - expected);
            if (error > worst) {
                worst = error;
                worst_k = k;
            }
        }
        EXPECT_LT(worst / amplitude, 1e-5) << "size " << name(size) << " coefficient " << worst_k;
    }
}

TEST(FFT, ResultDoesNotDependOnTheThreadCount)
{
    const ComplexImage x = random_complex({ 37, 29 }, 6);
    cglib::set_thread_count(1);
    const ComplexImage one = fft(x, DiscreteFourier2D::INVERSE);
    cglib::set_thread_count(2);
    const ComplexImage two = fft(x, DiscreteFourier2D::INVERSE);
    cglib::set_thread_count(0);
    EXPECT_EQ(relative_l2(one, two), 0.0);
}

TEST(FFT, EmptyInputGivesEmptyOutputAndInconsistentInputIsRejected)
{
    EXPECT_TRUE(fft(ComplexImage(0, 0), DiscreteFourier2D::INVERSE).empty());
    EXPECT_TRUE(fft(ComplexImage(0, 5), DiscreteFourier2D::FORWARD).empty());
    ComplexImage bad(3, 2);
    bad.values.pop_back();
    EXPECT_THROW(cglib::fft_2d(bad, DiscreteFourier2D::FORWARD), std::invalid_argument);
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
    const ComplexImage image = fft(load_mystery(), DiscreteFourier2D::INVERSE);
    float largest_real = 0.0f, largest_imaginary = 0.0f;
    for (const auto& z : image.values) {
        largest_real = std::max(largest_real, std::abs(z.real()));
        largest_imaginary = std::max(largest_imaginary, std::abs(z.imag()));
    }
    EXPECT_GT(largest_real, 0.0f);
    EXPECT_LT(largest_imaginary, 1e-4f * largest_real);
}

TEST(Mystery, ReconstructionIsAGreyImageInTheUnitRange)
{
    // The secret is a grey image in linear light: every value within [0, 1] up to rounding.
    const ComplexImage image = fft(load_mystery(), DiscreteFourier2D::INVERSE);
    for (size_t i = 0; i < image.values.size(); ++i)
        ASSERT_TRUE(image.values[i].real() > -1e-4f && image.values[i].real() < 1.0f + 1e-4f)
            << "pixel (" << i % size_t(image.width) << ", " << i / size_t(image.width)
            << ") = " << image.values[i].real();
}

TEST(Mystery, RealPartTransformsBackToTheSpectrum)
{
    // Only the real part is kept (what reconstruction.png shows), so this checks that the
    // spectrum is that of a real image and that forward and inverse agree on it.
    const ComplexImage spectrum = load_mystery();
    const Image grey = Image::complex_to_image(fft(spectrum, DiscreteFourier2D::INVERSE), Image::GREY);
    const ComplexImage again = fft(Image::image_to_complex(grey, Image::GREY), DiscreteFourier2D::FORWARD);
    EXPECT_LT(relative_l2(again, spectrum), 1e-5);
}
