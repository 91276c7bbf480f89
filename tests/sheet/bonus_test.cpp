// Bonus task: DiscreteFourier2D::transform, the sheet's centred, unitary 2D DFT.
//
// The reference solution's transforms of small inputs (tests/sheet/data/dft/: 1 x 5, 5 x 1,
// 3 x 2, 7 x 4, forward and inverse), and what every correct transform does: forward and
// inverse undo each other, it keeps the energy (Parseval), it is linear, and analytic pairs
// (a delta, a constant, a cosine); signals of one row or column in a check of their own.
// Tolerances are bounds on float rounding (sheet_support.h, dft_bound).
#include "sheet_support.h"

#include <cglib/core/discrete_fourier_2d.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <utility>
#include <vector>

using namespace sheet;
using Direction = DiscreteFourier2D::Direction;
using Accumulation = DiscreteFourier2D::Accumulation;

namespace {

constexpr double pi = 3.14159265358979323846;
const Accumulation both_accumulations[] = { DiscreteFourier2D::DOUBLE, DiscreteFourier2D::FLOAT };
const Direction both_directions[] = { DiscreteFourier2D::FORWARD, DiscreteFourier2D::INVERSE };

std::string name(int width, int height, Direction direction, Accumulation accumulation)
{
    return std::to_string(width) + "x" + std::to_string(height)
        + (direction == DiscreteFourier2D::FORWARD ? ", forward" : ", inverse")
        + (accumulation == DiscreteFourier2D::DOUBLE ? ", double sums" : ", float sums");
}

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

std::complex<double> at(const ComplexImage& image, int x, int y)
{
    return std::complex<double>(image.at(x, y));
}

using Sizes = std::vector<std::pair<int, int>>;

bool one_row_or_column(int width, int height)
{
    return width == 1 || height == 1;
}

// The transforms of the stored sizes (dft_sizes) that are (thin) or are not one row or
// column: the transform and the reference (double sums) are each within their bound of the
// exact transform of the input.
void expect_reference_transforms(bool thin)
{
    for (const DftSize& size : dft_sizes()) {
        if (one_row_or_column(size.width, size.height) != thin)
            continue;
        const ComplexImage input = dft_input(size.width, size.height);
        for (Direction direction : both_directions) {
            const ComplexImage expected
                = stored_complex(data_dir(), dft_file(size, direction), size.width, size.height);
            for (Accumulation accumulation : both_accumulations) {
                const double tolerance = (dft_bound(size.width, size.height, accumulation)
                                             + dft_bound(size.width, size.height, DiscreteFourier2D::DOUBLE))
                    * l2_norm(input);
                ASSERT_TRUE(complex_matches(
                    name(size.width, size.height, direction, accumulation),
                    DiscreteFourier2D::transform(input, direction, accumulation), size.width, size.height,
                    [&](int x, int y) { return at(expected, x, y); }, tolerance));
            }
        }
    }
}

// `first` and then the other direction give back the input.
void expect_round_trips(Direction first, const Sizes& sizes)
{
    const Direction second
        = first == DiscreteFourier2D::FORWARD ? DiscreteFourier2D::INVERSE : DiscreteFourier2D::FORWARD;
    for (const auto& [width, height] : sizes)
        for (Accumulation accumulation : both_accumulations) {
            const ComplexImage x = random_complex(width, height, first == DiscreteFourier2D::FORWARD ? 1 : 2);
            const ComplexImage back = DiscreteFourier2D::transform(
                DiscreteFourier2D::transform(x, first, accumulation), second, accumulation);
            const double e = dft_bound(width, height, accumulation);
            ASSERT_TRUE(complex_matches(
                name(width, height, first, accumulation)
                    + (first == DiscreteFourier2D::FORWARD ? " then inverse" : " then forward"),
                back, width, height, [&](int u, int v) { return at(x, u, v); }, (2.0 * e + e * e) * l2_norm(x)));
        }
}

// Parseval: |X|_2 = |x|_2 exactly, so the energies' ratio is within (1 +- e)^2.
void expect_energy_kept(const Sizes& sizes)
{
    for (const auto& [width, height] : sizes)
        for (Direction direction : both_directions)
            for (Accumulation accumulation : both_accumulations) {
                const ComplexImage x = random_complex(width, height, 7);
                const double before = l2_norm(x),
                             after = l2_norm(DiscreteFourier2D::transform(x, direction, accumulation));
                const double e = dft_bound(width, height, accumulation);
                const double ratio = (after * after) / (before * before);
                EXPECT_LE(std::abs(ratio - 1.0), 2.0 * e + e * e)
                    << name(width, height, direction, accumulation) << ": sum |X|^2 = " << after * after
                    << ", sum |x|^2 = " << before * before;
            }
}

// x = delta at (n0, m0): X(l, k) = e^{-2 pi i [m0 (k/M - 1/2) + n0 (l/N - 1/2)]} / sqrt(MN).
void expect_delta_transforms(const Sizes& sizes)
{
    for (const auto& [N, M] : sizes) {
        const int n0 = N / 3, m0 = M - 1;
        ComplexImage x(N, M);
        x.at(n0, m0) = 1.0f;
        ASSERT_TRUE(complex_matches(
            name(N, M, DiscreteFourier2D::FORWARD, DiscreteFourier2D::DOUBLE) + ", a delta at (" + std::to_string(n0)
                + ", " + std::to_string(m0) + ")",
            DiscreteFourier2D::transform(x, DiscreteFourier2D::FORWARD), N, M,
            [&, N = N, M = M](int l, int k) {
                const double phase = -2.0 * pi * (m0 * (double(k) / M - 0.5) + n0 * (double(l) / N - 0.5));
                return std::polar(1.0 / std::sqrt(double(M) * N), phase);
            },
            dft_bound(N, M, DiscreteFourier2D::DOUBLE)));
    }
}

// The sizes of the round trips: odd, prime, square, not square (one row or column: below).
const Sizes round_trip_sizes = { { 2, 2 }, { 3, 5 }, { 16, 16 }, { 31, 17 }, { 127, 128 } };

} // namespace

TEST(Bonus, MatchesTheReferenceTransforms)
{
    expect_reference_transforms(false);
}

TEST(Bonus, ForwardThenInverseIsIdentity)
{
    expect_round_trips(DiscreteFourier2D::FORWARD, round_trip_sizes);
}

TEST(Bonus, InverseThenForwardIsIdentity)
{
    expect_round_trips(DiscreteFourier2D::INVERSE, round_trip_sizes);
}

TEST(Bonus, KeepsTheEnergy)
{
    expect_energy_kept({ { 3, 5 }, { 16, 16 }, { 31, 17 }, { 101, 41 } });
}

TEST(Bonus, IsLinear)
{
    // Inputs on a grid of 1/64 and dyadic factors: a x + b y is exact in float, a T(x) +
    // b T(y) is formed in double, and each transform is within its bound.
    const std::complex<double> a(0.75, -2.0), b(-1.5, 0.25);
    for (const auto& size : { std::pair { 31, 17 }, std::pair { 12, 20 } }) {
        const auto [w, h] = size;
        ComplexImage x(w, h), y(w, h), combined(w, h);
        for (int i = 0; i < w * h; ++i) {
            x.values[size_t(i)] = { float((i * 37) % 129 - 64) / 64.0f, float((i * 11) % 65 - 32) / 64.0f };
            y.values[size_t(i)] = { float((i * 53) % 97 - 48) / 64.0f, float((i * 29) % 81 - 40) / 64.0f };
            combined.values[size_t(i)] = std::complex<float>(
                a * std::complex<double>(x.values[size_t(i)]) + b * std::complex<double>(y.values[size_t(i)]));
        }
        for (Direction direction : both_directions) {
            const ComplexImage tx = DiscreteFourier2D::transform(x, direction);
            const ComplexImage ty = DiscreteFourier2D::transform(y, direction);
            const double e = dft_bound(w, h, DiscreteFourier2D::DOUBLE);
            const double tolerance = e * (l2_norm(combined) + std::abs(a) * l2_norm(x) + std::abs(b) * l2_norm(y));
            ASSERT_TRUE(complex_matches(
                name(w, h, direction, DiscreteFourier2D::DOUBLE) + ", T(a x + b y)",
                DiscreteFourier2D::transform(combined, direction), w, h,
                [&](int u, int v) { return a * at(tx, u, v) + b * at(ty, u, v); }, tolerance));
        }
    }
}

TEST(Bonus, DeltaHasFlatAmplitudeAndLinearPhase)
{
    expect_delta_transforms({ { 6, 4 }, { 7, 5 }, { 31, 17 } });
}

// Signals of one row or one column (and 1 x 1) follow the same rules: their own check, so
// that missing this edge case costs this check only.
TEST(Bonus, OneRowOrColumnSignalsFollowTheSameRules)
{
    expect_reference_transforms(true);
    expect_round_trips(DiscreteFourier2D::FORWARD, { { 1, 1 }, { 1, 7 }, { 7, 1 } });
    expect_round_trips(DiscreteFourier2D::INVERSE, { { 1, 1 }, { 1, 7 }, { 7, 1 } });
    expect_energy_kept({ { 1, 7 }, { 7, 1 } });
    expect_delta_transforms({ { 1, 9 }, { 9, 1 } });
}

TEST(Bonus, ConstantLandsAtTheCentre)
{
    // For even sizes the centred transform puts a constant c at (N/2, M/2) as c sqrt(MN).
    for (const auto& size : { std::pair { 2, 2 }, std::pair { 8, 6 }, std::pair { 20, 14 } }) {
        const int N = size.first, M = size.second;
        ComplexImage x(N, M);
        for (auto& z : x.values)
            z = 0.5f;
        ASSERT_TRUE(complex_matches(
            name(N, M, DiscreteFourier2D::FORWARD, DiscreteFourier2D::DOUBLE) + ", the constant 0.5",
            DiscreteFourier2D::transform(x, DiscreteFourier2D::FORWARD), N, M,
            [&](int l, int k) { return (k == M / 2 && l == N / 2) ? 0.5 * std::sqrt(double(M) * N) : 0.0; },
            dft_bound(N, M, DiscreteFourier2D::DOUBLE) * l2_norm(x)));
    }
}

TEST(Bonus, CentreCoefficientInvertsToAConstant)
{
    const int M = 6, N = 10;
    ComplexImage X(N, M);
    X.at(N / 2, M / 2) = std::complex<float>(float(std::sqrt(double(M) * N)), 0.0f);
    // The input coefficient is sqrt(60) rounded to float: the constant is that over sqrt(60).
    const double constant = double(X.at(N / 2, M / 2).real()) / std::sqrt(double(M) * N);
    ASSERT_TRUE(complex_matches(
        name(N, M, DiscreteFourier2D::INVERSE, DiscreteFourier2D::DOUBLE) + ", sqrt(60) at the centre",
        DiscreteFourier2D::transform(X, DiscreteFourier2D::INVERSE), N, M,
        [&](int, int) { return std::complex<double>(constant, 0.0); },
        dft_bound(N, M, DiscreteFourier2D::DOUBLE) * l2_norm(X)));
}

TEST(Bonus, CosineLandsOnTwoMirroredPeaks)
{
    // cos(2 pi (a x / N + b y / M)) has the peaks sqrt(MN) / 2 at (N/2 + a, M/2 + b) and
    // (N/2 - a, M/2 - b), 0 elsewhere. The input is the cosine rounded to float, within u of
    // it in every entry, so within u |x|_2 in L2; the transform adds its bound.
    const int M = 12, N = 16, a = 3, b = 2;
    ComplexImage x(N, M);
    for (int y = 0; y < M; ++y)
        for (int xx = 0; xx < N; ++xx)
            x.at(xx, y) = float(std::cos(2.0 * pi * (double(a * xx) / N + double(b * y) / M)));
    ASSERT_TRUE(complex_matches(
        name(N, M, DiscreteFourier2D::FORWARD, DiscreteFourier2D::DOUBLE) + ", cos(2 pi (3 x / 16 + 2 y / 12))",
        DiscreteFourier2D::transform(x, DiscreteFourier2D::FORWARD), N, M,
        [&](int l, int k) {
            const bool peak = (l == N / 2 + a && k == M / 2 + b) || (l == N / 2 - a && k == M / 2 - b);
            return peak ? std::sqrt(double(M) * N) / 2.0 : 0.0;
        },
        (dft_bound(N, M, DiscreteFourier2D::DOUBLE) + float_u) * l2_norm(x)));
}

TEST(Bonus, DefaultDirectionIsTheInverse)
{
    const ComplexImage x = random_complex(5, 4, 3);
    const ComplexImage by_default = DiscreteFourier2D::transform(x);
    const ComplexImage inverse = DiscreteFourier2D::transform(x, DiscreteFourier2D::INVERSE, DiscreteFourier2D::DOUBLE);
    ASSERT_TRUE(complex_matches(
        "transform(x) and transform(x, INVERSE, DOUBLE)", by_default, 5, 4,
        [&](int u, int v) { return at(inverse, u, v); }, 0.0));
}

TEST(Bonus, EmptyInputGivesEmptyOutput)
{
    EXPECT_TRUE(DiscreteFourier2D::transform(ComplexImage(0, 0)).empty());
    const ComplexImage zero_by_five = DiscreteFourier2D::transform(ComplexImage(0, 5), DiscreteFourier2D::FORWARD);
    EXPECT_TRUE(zero_by_five.empty()) << "a 0 x 5 input";
}
