// Instructors only, not shipped. Task 1c against a double-precision 2D convolution written
// here (grade_filter_reference.h) with the outer product of the 1D kernel (exact in double),
// on random images of many sizes with Gaussians up to 49 taps and an asymmetric kernel.
// Neither task 1a nor task 1b is called. Tolerance: two float passes of k taps are within
// (2 gamma(k) + gamma(k)^2) W^2 P of the exact sums (sheet_support.h), the reference within
// k^2 2^-53 W^2 P.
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
    const std::vector<float>& kernel, Image::WrapMode mode)
{
    const int size = int(kernel.size());
    std::vector<double> outer(size_t(size) * size);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            outer[size_t(j * size + i)] = double(kernel[size_t(i)]) * double(kernel[size_t(j)]);
    const std::vector<glm::dvec4> expected = cglib::oracles::filter_2d(image, outer, size, mode);
    const double w = l1_norm(kernel);
    const double tolerance
        = filter_separable_bound(size, w, max_abs(image)) + gamma_double(1LL * size * size) * w * w * max_abs(image);
    return image_matches(
        what, result, image.width(), image.height(),
        [&](int x, int y, int c) { return expected[size_t(y) * size_t(image.width()) + size_t(x)][c]; },
        [=](int, int, int) { return tolerance; });
}

} // namespace

TEST(Grade1c, MatchesTheDoubleReference)
{
    for (const FilterCase& c : filter_cases)
        for (Image::WrapMode mode : all_wrap_modes) {
            const Image image = random_image(c.width, c.height, 11u + unsigned(c.width) * 17u + unsigned(c.height));
            const std::vector<float> kernel = cglib::oracles::gaussian_kernel_float(c.kernel_size, c.sigma);
            const std::string what = std::to_string(c.width) + "x" + std::to_string(c.height) + " image, "
                + std::to_string(c.kernel_size) + "-tap Gaussian, " + wrap_name(mode);
            ASSERT_TRUE(matches(what, image.filter_separable(kernel, mode), image, kernel, mode));
        }
}

TEST(Grade1c, AsymmetricKernelIsAppliedAsDocumented)
{
    const std::vector<float> kernel = { 0.1f, 0.2f, 0.3f, 0.15f, 0.25f };
    for (Image::WrapMode mode : all_wrap_modes) {
        const Image image = random_image(11, 7, 22);
        ASSERT_TRUE(matches(std::string("11x7 image, asymmetric 5-tap kernel, ") + wrap_name(mode),
            image.filter_separable(kernel, mode), image, kernel, mode));
    }
}
