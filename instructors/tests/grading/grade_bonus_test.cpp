// Instructors only, not shipped. The bonus task against oracles: the sheet's equations (1)
// and (2) summed term by term in double, a delta of 8191 samples whose phases reach 6.7e7
// (beyond a float angle), the reconstruction of the shipped mystery spectrum against a
// separable transform in double, and round trips of large sizes. Tolerances are the float
// bounds of sheet_support.h (dft_bound); the double oracles' own rounding is far below.
#include "sheet_support.h"
#include <cglib/oracles/dft.h>

#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <vector>

using namespace sheet;
using cglib::oracles::dft_separable;
using cglib::oracles::dft_term_by_term;
using Direction = DiscreteFourier2D::Direction;
using Accumulation = DiscreteFourier2D::Accumulation;

namespace {

constexpr double pi = 3.14159265358979323846;

ComplexImage random_complex(int width, int height, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> value(-1.0f, 1.0f);
    ComplexImage data(width, height);
    for (auto& z : data.values) {
        const float re = value(rng);
        const float im = value(rng);
        z = { re, im };
    }
    return data;
}

std::string name(int width, int height, Direction direction, Accumulation accumulation)
{
    return std::to_string(width) + "x" + std::to_string(height)
        + (direction == DiscreteFourier2D::FORWARD ? ", forward" : ", inverse")
        + (accumulation == DiscreteFourier2D::DOUBLE ? ", double sums" : ", float sums");
}

} // namespace

TEST(GradeBonus, MatchesTheNaiveDoubleSum)
{
    const int sizes[][2] = { { 1, 1 }, { 1, 7 }, { 7, 1 }, { 2, 2 }, { 3, 5 }, { 8, 6 }, { 13, 11 }, { 16, 9 } };
    for (const auto& size : sizes)
        for (Direction direction : { DiscreteFourier2D::FORWARD, DiscreteFourier2D::INVERSE })
            for (Accumulation accumulation : { DiscreteFourier2D::DOUBLE, DiscreteFourier2D::FLOAT }) {
                const ComplexImage x = random_complex(size[0], size[1], 4);
                const std::vector<std::complex<double>> expected = dft_term_by_term(x, direction);
                ASSERT_TRUE(complex_matches(
                    name(size[0], size[1], direction, accumulation),
                    DiscreteFourier2D::transform(x, direction, accumulation), size[0], size[1],
                    [&](int l, int k) { return expected[size_t(k) * size[0] + l]; },
                    dft_bound(size[0], size[1], accumulation) * l2_norm(x)));
            }
}

TEST(GradeBonus, PhasesStayExactForLongSignals)
{
    // A delta at the last index of a prime length M = 8191 has the spectrum
    // e^{-2 pi i m0 (k/M - 1/2)} / sqrt(M): the phases m0 k reach 6.7e7, beyond what a float
    // angle holds (24 bits), so only phases computed in double, or reduced modulo the
    // length, give every coefficient to float rounding.
    const int M = 8191;
    const long long m0 = M - 1;
    // Along a row with double sums, along a column with float sums (each transform costs
    // 8191^2 terms).
    const struct {
        std::pair<int, int> size;
        Accumulation accumulation;
    } cases[] = { { { M, 1 }, DiscreteFourier2D::DOUBLE }, { { 1, M }, DiscreteFourier2D::FLOAT } };
    for (const auto& [size, accumulation] : cases) {
        ComplexImage x(size.first, size.second);
        x.values[size_t(m0)] = 1.0f;
        const double amplitude = 1.0 / std::sqrt(double(M));
        const double tolerance = dft_coefficient_bound_1d(M, accumulation, 1.0, amplitude);
        ASSERT_TRUE(complex_matches(
            name(size.first, size.second, DiscreteFourier2D::FORWARD, accumulation) + ", a delta at "
                + std::to_string(m0),
            DiscreteFourier2D::transform(x, DiscreteFourier2D::FORWARD, accumulation), size.first, size.second,
            [&](int u, int v) {
                const long long k = u + v; // one of them is 0
                // m0 (k/M - 1/2) = m0 (2k - M) / (2M), reduced modulo one turn in integers.
                const long long turns = (((m0 * (2 * k - M)) % (2LL * M)) + 2LL * M) % (2LL * M);
                return std::polar(amplitude, -pi * double(turns) / M);
            },
            tolerance));
    }
}

TEST(GradeBonus, ReconstructsTheMysteryImage)
{
    // What cg --fourier shows: the inverse of assets/mystery.pfm with the default (double)
    // sums, against the separable transform in double.
    const ComplexImage spectrum
        = Image::image_to_complex(Image::load(std::string(CGLIB_GRADING_ASSETS_DIR) + "/mystery.pfm"), Image::SPECTRUM);
    const std::vector<std::complex<double>> expected = dft_separable(spectrum, DiscreteFourier2D::INVERSE);
    const int w = spectrum.width, h = spectrum.height;
    ASSERT_TRUE(complex_matches(
        name(w, h, DiscreteFourier2D::INVERSE, DiscreteFourier2D::DOUBLE) + ", mystery.pfm",
        DiscreteFourier2D::transform(spectrum), w, h, [&](int x, int y) { return expected[size_t(y) * w + x]; },
        (dft_bound(w, h, DiscreteFourier2D::DOUBLE) + 1e3 * double_u) * l2_norm(spectrum)));
}

TEST(GradeBonus, LargeSizesRoundTrip)
{
    const struct {
        std::pair<int, int> size;
        Accumulation accumulation;
    } cases[] = { { { 384, 384 }, DiscreteFourier2D::DOUBLE }, { { 1021, 3 }, DiscreteFourier2D::DOUBLE },
        { { 1021, 3 }, DiscreteFourier2D::FLOAT } };
    for (const auto& [size, accumulation] : cases) {
        const ComplexImage x = random_complex(size.first, size.second, 1);
        const ComplexImage back
            = DiscreteFourier2D::transform(DiscreteFourier2D::transform(x, DiscreteFourier2D::FORWARD, accumulation),
                DiscreteFourier2D::INVERSE, accumulation);
        const double e = dft_bound(size.first, size.second, accumulation);
        ASSERT_TRUE(complex_matches(
            name(size.first, size.second, DiscreteFourier2D::FORWARD, accumulation) + " then inverse", back, size.first,
            size.second, [&](int u, int v) { return std::complex<double>(x.at(u, v)); },
            (2.0 * e + e * e) * l2_norm(x)));
    }
}
