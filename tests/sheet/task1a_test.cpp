// Task 1a: Image::create_gaussian_kernel_1d and Image::create_gaussian_kernel_2d.
//
// The sheet's values, the reference solution's weights for a few (size, sigma) pairs
// (tests/sheet/data/kernels/), and what every normalised Gaussian must satisfy: weights that
// sum to 1, symmetry, the outer product, the impulse for sigma 0 and tiny sigma, equal
// weights for huge sigma. Tolerances are bounds on float rounding (sheet_support.h).
#include "sheet_support.h"

#include <cglib/core/image.h>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace sheet;

namespace {

std::string where(int size, float sigma)
{
    std::ostringstream out;
    out.precision(9);
    out << "size " << size << ", sigma " << sigma;
    return out.str();
}

std::string weight_name(int index, int size, int dimensions)
{
    if (dimensions == 1)
        return "weight " + std::to_string(index);
    return "weight (" + std::to_string(index % size) + ", " + std::to_string(index / size) + ")";
}

std::vector<float> kernel(int size, float sigma, int dimensions)
{
    return dimensions == 1 ? Image::create_gaussian_kernel_1d(size, sigma)
                           : Image::create_gaussian_kernel_2d(size, sigma);
}

// Powers of ten from 10^first to 10^last.
std::vector<float> decades(int first, int last)
{
    std::vector<float> sigmas;
    for (int e = first; e <= last; ++e)
        sigmas.push_back(static_cast<float>(std::pow(10.0, e)));
    return sigmas;
}

// Ordinary sigmas, a factor of 10 apart: the checks of the kernels' properties use these, so
// that each edge case (sigma 0, tiny and huge sigma) costs only the check that names it.
std::vector<float> ordinary_sigmas()
{
    return decades(-1, 9);
}

// A case of the stored weights that is an edge case with a check of its own.
bool is_edge_case(const KernelCase& c)
{
    return c.sigma == 0.0f || c.sigma <= 1e-20f || c.sigma >= 1e20f;
}

// Compares a kernel with the stored reference weights, each within the float bound.
void expect_stored_weights(int dimensions)
{
    for (const KernelCase& c : kernel_cases()) {
        if (is_edge_case(c))
            continue; // SigmaZeroIsTheUnitImpulse, TinySigmaIsAnExactImpulse, HugeSigmaGivesEqualWeights
        const std::vector<float> reference = stored_kernel(data_dir(), c, dimensions);
        const std::vector<float> k = kernel(c.size, c.sigma, dimensions);
        ASSERT_EQ(k.size(), reference.size()) << where(c.size, c.sigma);
        const KernelBounds bounds = kernel_bounds(c.size, c.sigma, dimensions, reference);
        for (size_t i = 0; i < k.size(); ++i) {
            const double tolerance = weight_tolerance(reference[i], bounds.relative[i], bounds.absolute);
            ASSERT_LE(std::abs(double(k[i]) - double(reference[i])), tolerance)
                << where(c.size, c.sigma) << ": " << weight_name(int(i), c.size, dimensions) << " is " << k[i]
                << ", the reference's " << reference[i] << " (float rounding allows " << tolerance << ")";
        }
    }
}

void expect_sums_to_one(int dimensions, int size_step_after_21)
{
    for (float sigma : ordinary_sigmas())
        for (int size = 1; size <= 201; size += (size < 21 ? 2 : size_step_after_21)) {
            const std::vector<float> k = kernel(size, sigma, dimensions);
            const size_t expected = dimensions == 1 ? size_t(size) : size_t(size) * size_t(size);
            ASSERT_EQ(k.size(), expected) << where(size, sigma);
            double sum = 0.0;
            for (size_t i = 0; i < k.size(); ++i) {
                ASSERT_TRUE(std::isfinite(k[i]) && k[i] >= 0.0f)
                    << where(size, sigma) << ": " << weight_name(int(i), size, dimensions) << " is " << k[i];
                sum += k[i];
            }
            const double bound = kernel_sum_bound(size, dimensions);
            ASSERT_LE(std::abs(sum - 1.0), bound) << where(size, sigma) << ": the weights sum to " << sum
                                                  << " (float rounding allows 1 +- " << bound << ")";
        }
}

} // namespace

TEST(Task1a, OneDimensionalMatchesTheSheet)
{
    // The sheet gives size 3, sigma 1 to three decimals: each weight within 0.0005.
    const std::vector<float> k = Image::create_gaussian_kernel_1d(3, 1.0f);
    ASSERT_EQ(k.size(), 3u);
    const double sheet[] = { 0.274, 0.452, 0.274 };
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(k[size_t(i)], sheet[i], 0.0005)
            << "weight " << i << " is " << k[size_t(i)] << ", the sheet's " << sheet[i];
}

TEST(Task1a, TwoDimensionalMatchesTheSheet)
{
    const std::vector<float> k = Image::create_gaussian_kernel_2d(3, 1.0f);
    ASSERT_EQ(k.size(), 9u);
    const double sheet[] = { 0.075, 0.124, 0.075, 0.124, 0.204, 0.124, 0.075, 0.124, 0.075 };
    for (int i = 0; i < 9; ++i)
        EXPECT_NEAR(k[size_t(i)], sheet[i], 0.0005)
            << weight_name(i, 3, 2) << " is " << k[size_t(i)] << ", the sheet's " << sheet[i];
}

TEST(Task1a, OneDimensionalMatchesTheReferenceWeights)
{
    expect_stored_weights(1);
}

TEST(Task1a, TwoDimensionalMatchesTheReferenceWeights)
{
    expect_stored_weights(2);
}

TEST(Task1a, OneDimensionalSumsToOneForEverySizeAndSigma)
{
    expect_sums_to_one(1, 2);
}

TEST(Task1a, TwoDimensionalSumsToOneForEverySizeAndSigma)
{
    expect_sums_to_one(2, 30);
}

TEST(Task1a, IsSymmetricAboutTheCentre)
{
    // x and -x (and, in 2D, x and y swapped) give the same exponent in any float arithmetic,
    // and every weight is divided by the same sum: symmetry holds exactly.
    for (float sigma : { 0.3f, 1.0f, 5.0f, 10.0f, 1e4f })
        for (int size : { 1, 3, 9, 49, 201 }) {
            const std::vector<float> k = Image::create_gaussian_kernel_1d(size, sigma);
            ASSERT_EQ(k.size(), size_t(size)) << where(size, sigma);
            for (int i = 0; i < size; ++i)
                ASSERT_EQ(k[size_t(i)], k[size_t(size - 1 - i)])
                    << where(size, sigma) << ": weights " << i << " and " << size - 1 - i << " differ";
            const std::vector<float> k2 = Image::create_gaussian_kernel_2d(size, sigma);
            ASSERT_EQ(k2.size(), size_t(size) * size) << where(size, sigma);
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    const float w = k2[size_t(y * size + x)];
                    ASSERT_EQ(w, k2[size_t(y * size + (size - 1 - x))])
                        << where(size, sigma) << ": weight (" << x << ", " << y << ") differs from its mirror in x";
                    ASSERT_EQ(w, k2[size_t((size - 1 - y) * size + x)])
                        << where(size, sigma) << ": weight (" << x << ", " << y << ") differs from its mirror in y";
                    ASSERT_EQ(w, k2[size_t(x * size + y)]) << where(size, sigma) << ": weight (" << x << ", " << y
                                                           << ") differs from weight (" << y << ", " << x << ")";
                }
        }
}

TEST(Task1a, TwoDimensionalIsTheOuterProductOfOneDimensional)
{
    // Both kernels lie within their float bounds of the exact Gaussian, which is the outer
    // product: weight (x, y) of the 2D kernel and k[x] k[y] (in double, exact) differ by at
    // most the sum of those bounds.
    for (float sigma : { 0.3f, 0.7f, 5.0f, 10.0f, 1e3f })
        for (int size : { 1, 3, 9, 49 }) {
            const std::vector<float> k1 = Image::create_gaussian_kernel_1d(size, sigma);
            const std::vector<float> k2 = Image::create_gaussian_kernel_2d(size, sigma);
            ASSERT_EQ(k1.size(), size_t(size)) << where(size, sigma);
            ASSERT_EQ(k2.size(), size_t(size) * size) << where(size, sigma);
            std::vector<float> outer(k2.size());
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x)
                    outer[size_t(y * size + x)] = k1[size_t(x)] * k1[size_t(y)];
            const KernelBounds b1 = kernel_bounds(size, sigma, 1, k1);
            const KernelBounds b2 = kernel_bounds(size, sigma, 2, outer);
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    const double product = double(k1[size_t(x)]) * double(k1[size_t(y)]);
                    const double relative = b2.relative[size_t(y * size + x)]
                        + ((1.0 + b1.relative[size_t(x)]) * (1.0 + b1.relative[size_t(y)]) - 1.0);
                    const double tolerance = weight_tolerance(product, relative, b2.absolute) / 2.0 + b1.absolute;
                    ASSERT_LE(std::abs(double(k2[size_t(y * size + x)]) - product), tolerance)
                        << where(size, sigma) << ": weight (" << x << ", " << y << ") is " << k2[size_t(y * size + x)]
                        << ", k[" << x << "] k[" << y << "] = " << product << " (float rounding allows " << tolerance
                        << ")";
                }
        }
}

TEST(Task1a, SigmaZeroIsTheUnitImpulse)
{
    for (int size : { 1, 3, 7, 49 }) {
        std::vector<float> impulse(size_t(size), 0.0f);
        impulse[size_t(size / 2)] = 1.0f;
        EXPECT_EQ(Image::create_gaussian_kernel_1d(size, 0.0f), impulse) << "size " << size;
        const std::vector<float> k2 = Image::create_gaussian_kernel_2d(size, 0.0f);
        ASSERT_EQ(k2.size(), size_t(size) * size) << "size " << size;
        for (int i = 0; i < size * size; ++i)
            ASSERT_EQ(k2[size_t(i)], i == size * size / 2 ? 1.0f : 0.0f)
                << "size " << size << ": " << weight_name(i, size, 2);
    }
}

TEST(Task1a, TinySigmaIsAnExactImpulse)
{
    // From 0.01 down, exp(-x^2 / (2 sigma^2)) is 0 for x != 0 in float and in double; below
    // about 1e-19, sigma^2 underflows in float.
    std::vector<float> sigmas = decades(-30, -2);
    sigmas.insert(sigmas.end(), { FLT_MIN, std::numeric_limits<float>::denorm_min() });
    for (float sigma : sigmas) {
        const std::vector<float> k = Image::create_gaussian_kernel_1d(9, sigma);
        EXPECT_EQ(k, (std::vector<float> { 0, 0, 0, 0, 1, 0, 0, 0, 0 })) << where(9, sigma);
        const std::vector<float> k2 = Image::create_gaussian_kernel_2d(9, sigma);
        ASSERT_EQ(k2.size(), 81u) << where(9, sigma);
        for (int i = 0; i < 81; ++i)
            ASSERT_EQ(k2[size_t(i)], i == 40 ? 1.0f : 0.0f)
                << where(9, sigma) << ": " << weight_name(i, 9, 2) << " is " << k2[size_t(i)];
    }
}

TEST(Task1a, HugeSigmaGivesEqualWeights)
{
    // From 1e12 up, exp(-x^2 / (2 sigma^2)) is exactly 1 for every tap in float and in
    // double, so all weights are 1 / n; above about 1e19, sigma^2 overflows in float.
    std::vector<float> sigmas = decades(12, 38);
    sigmas.push_back(FLT_MAX);
    for (float sigma : sigmas)
        for (int size : { 3, 49, 201 }) {
            const std::vector<float> k = Image::create_gaussian_kernel_1d(size, sigma);
            ASSERT_EQ(k.size(), size_t(size)) << where(size, sigma);
            for (int i = 0; i < size; ++i)
                ASSERT_EQ(k[size_t(i)], k[0])
                    << where(size, sigma) << ": weight " << i << " is " << k[size_t(i)] << ", weight 0 " << k[0];
            const std::vector<float> k2 = Image::create_gaussian_kernel_2d(size, sigma);
            ASSERT_EQ(k2.size(), size_t(size) * size) << where(size, sigma);
            for (size_t i = 0; i < k2.size(); ++i)
                ASSERT_EQ(k2[i], k2[0]) << where(size, sigma) << ": " << weight_name(int(i), size, 2) << " is " << k2[i]
                                        << ", weight (0, 0) " << k2[0];
        }
}

TEST(Task1a, WeightsDecreaseAwayFromTheCentre)
{
    for (float sigma : { 0.5f, 1.0f, 5.0f, 10.0f }) {
        const std::vector<float> k = Image::create_gaussian_kernel_1d(49, sigma);
        ASSERT_EQ(k.size(), 49u) << where(49, sigma);
        for (int i = 25; i < 49; ++i)
            ASSERT_LE(k[size_t(i)], k[size_t(i - 1)])
                << where(49, sigma) << ": weight " << i << " (" << k[size_t(i)] << ") is larger than weight " << i - 1
                << " (" << k[size_t(i - 1)] << ")";
    }
}
