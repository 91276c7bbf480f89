// Instructors only, not shipped. Task 1b against a double-precision convolution written
// here (grade_filter_reference.h), on random images of many sizes with Gaussian kernels up
// to 49 x 49 and an asymmetric kernel. The kernels are made here; task 1a is never called.
// Tolerance: the filter is within gamma(n) W P of the exact sums (sheet_support.h), the
// double reference within n 2^-53 W P.
#include "grade_filter_reference.h"

#include "sheet_support.h"
#include <cglib/oracles/filter.h>
#include <cglib/oracles/gaussian.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace sheet;
using namespace grading;

namespace {

::testing::AssertionResult matches(const std::string& what, const Image& result, const Image& image,
    const std::vector<float>& kernel, int size, Image::WrapMode mode)
{
    const std::vector<glm::dvec4> expected
        = cglib::oracles::filter_2d(image, std::vector<double>(kernel.begin(), kernel.end()), size, mode);
    const double tolerance = filter_2d_bound(size, l1_norm(kernel), max_abs(image))
        + gamma_double(1LL * size * size) * l1_norm(kernel) * max_abs(image);
    return image_matches(
        what, result, image.width(), image.height(),
        [&](int x, int y, int c) { return expected[size_t(y) * size_t(image.width()) + size_t(x)][c]; },
        [=](int, int, int) { return tolerance; });
}

} // namespace

TEST(Grade1b, MatchesTheDoubleReference)
{
    for (const FilterCase& c : filter_cases)
        for (Image::WrapMode mode : all_wrap_modes) {
            const Image image = random_image(c.width, c.height, 7u + unsigned(c.width) * 31u + unsigned(c.height));
            const std::vector<float> kernel = cglib::oracles::gaussian_kernel_float(c.kernel_size, c.sigma, 2);
            const std::string what = std::to_string(c.width) + "x" + std::to_string(c.height) + " image, "
                + std::to_string(c.kernel_size) + "x" + std::to_string(c.kernel_size) + " Gaussian, " + wrap_name(mode);
            ASSERT_TRUE(matches(what, image.filter(kernel, c.kernel_size, mode), image, kernel, c.kernel_size, mode));
        }
}

TEST(Grade1b, AsymmetricKernelIsAppliedAsDocumented)
{
    // out(x, y) = sum kernel[j * size + i] in(x + i - r, y + j - r): a transposed or mirrored
    // index shows with nine different weights.
    const std::vector<float> kernel = { 0.01f, 0.02f, 0.03f, 0.04f, 0.05f, 0.06f, 0.07f, 0.08f, 0.64f };
    for (Image::WrapMode mode : all_wrap_modes) {
        const Image image = random_image(11, 7, 21);
        ASSERT_TRUE(matches(std::string("11x7 image, asymmetric 3x3 kernel, ") + wrap_name(mode),
            image.filter(kernel, 3, mode), image, kernel, 3, mode));
    }
}
