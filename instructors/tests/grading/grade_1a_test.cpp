// Task 1a against the formula: the kernels' shape and every weight for many sizes and
// sigmas, compared with the normalised Gaussian in double (cglib/oracles/gaussian.h). Tolerances are the float bounds
// of sheet_support.h.
#include "sheet_support.h"

#include <cglib/core/image.h>
#include <cglib/oracles/gaussian.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace sheet;

TEST(Grade1a, FollowsTheGaussianShape)
{
    // w(x) / w(0) = exp(-x^2 / (2 sigma^2)): both weights lie within their bounds of the
    // exact ones, so the ratio within (1 + b_x) / (1 - b_0) - 1 of the exact ratio.
    for (float sigma : { 0.5f, 1.0f, 5.0f, 10.0f })
        for (int size : { 3, 9, 49 }) {
            const std::vector<float> k = Image::create_gaussian_kernel_1d(size, sigma);
            ASSERT_EQ(k.size(), size_t(size)) << "size " << size << ", sigma " << sigma;
            const KernelBounds bounds = kernel_bounds(size, sigma, 1, k);
            const int r = size / 2;
            for (int i = 0; i < size; ++i) {
                const double x = i - r;
                const double expected = std::exp(-x * x / (2.0 * double(sigma) * double(sigma)));
                const double ratio = double(k[size_t(i)]) / double(k[size_t(r)]);
                const double tolerance
                    = expected * ((1.0 + bounds.relative[size_t(i)]) / (1.0 - bounds.relative[size_t(r)]) - 1.0)
                    + 2.0 * bounds.absolute / double(k[size_t(r)]);
                ASSERT_NEAR(ratio, expected, tolerance)
                    << "size " << size << ", sigma " << sigma << ": weight " << i << " / weight " << r << " is "
                    << ratio << ", exp(-x^2 / (2 sigma^2)) at x = " << x << " is " << expected;
            }
        }
}

TEST(Grade1a, MatchesTheFormulaForManySizesAndSigmas)
{
    for (int dimensions : { 1, 2 })
        for (float sigma : { 0.3f, 0.5f, 1.0f, 2.0f, 3.7f, 5.0f, 10.0f, 100.0f }) // sigma 0 has its own check
            for (int size : { 1, 3, 5, 9, 15, 31, 49 }) {
                const std::vector<float> k = dimensions == 1 ? Image::create_gaussian_kernel_1d(size, sigma)
                                                             : Image::create_gaussian_kernel_2d(size, sigma);
                const std::vector<double> exact = cglib::oracles::gaussian_kernel<double>(size, sigma, dimensions);
                ASSERT_EQ(k.size(), exact.size()) << dimensions << "D, size " << size << ", sigma " << sigma;
                std::vector<float> rounded(exact.begin(), exact.end());
                const KernelBounds bounds = kernel_bounds(size, sigma, dimensions, rounded);
                for (size_t i = 0; i < k.size(); ++i) {
                    const double tolerance = (exact[i] == 0.0 ? 0.0 : bounds.relative[i] * exact[i]) + bounds.absolute;
                    ASSERT_LE(std::abs(double(k[i]) - exact[i]), tolerance)
                        << dimensions << "D, size " << size << ", sigma " << sigma << ": weight " << i % size_t(size)
                        << (dimensions == 2 ? ", " + std::to_string(i / size_t(size)) : std::string()) << " is " << k[i]
                        << ", the normalised Gaussian " << exact[i] << " (float rounding allows " << tolerance << ")";
                }
            }
}
