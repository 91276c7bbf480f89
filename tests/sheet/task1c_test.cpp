// Task 1c: Image::filter_separable with a 1D kernel, first along the rows, then along the
// columns.
//
// The reference solution's outputs on the 7 x 5 test image (tests/sheet/data/filter/) for
// every wrap mode, with two asymmetric kernels and two Gaussians, two of them wider than the
// image; and what every correct separable filter does: the impulse response is the outer
// product of the mirrored kernel, a constant image stays constant, ZERO keeps the product
// of the weights inside, an impulse kernel returns the image, REPEAT commutes with cyclic
// shifts. The kernels come from the data files or are written out here; neither task 1a's
// kernels nor task 1b's filter are called. Tolerances are bounds on float rounding.
#include "sheet_support.h"

#include <cglib/core/image.h>

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

using namespace sheet;

namespace {

std::string what(const FilterKernel& kernel, Image::WrapMode mode)
{
    return kernel.name + " kernel (" + std::to_string(kernel.size) + " taps), " + wrap_name(mode);
}

Image constant_image(int width, int height, const glm::vec4& value)
{
    Image image(width, height);
    for (glm::vec4& p : image.pixels())
        p = value;
    return image;
}

void expect_constant_stays_constant(const std::vector<std::pair<int, int>>& sizes)
{
    // Every pixel is c (sum w)^2, within (2 gamma(k) + gamma(k)^2) W^2 c.
    const glm::vec4 value(0.25f, 0.5f, 0.75f, 1.0f);
    for (const FilterKernel& kernel : filter_kernels_1d(data_dir()))
        for (const auto& size : sizes)
            for (Image::WrapMode mode : { Image::CLAMP, Image::REPEAT }) {
                double sum = 0.0;
                for (float w : kernel.weights)
                    sum += w;
                const Image result
                    = constant_image(size.first, size.second, value).filter_separable(kernel.weights, mode);
                const std::string name = what(kernel, mode) + ", constant " + std::to_string(size.first) + "x"
                    + std::to_string(size.second) + " image";
                ASSERT_TRUE(image_matches(
                    name, result, size.first, size.second, [&](int, int, int ch) { return sum * sum * value[ch]; },
                    [&](int, int, int ch) {
                        return filter_separable_bound(kernel.size, l1_norm(kernel.weights), value[ch]);
                    }));
            }
}

void expect_zero_keeps_the_weight_inside(const std::vector<std::pair<int, int>>& sizes)
{
    // An image of ones under ZERO: pixel (x, y) is the weight of the taps inside the image
    // along x times that along y, within (2 gamma(k) + gamma(k)^2) of that product.
    for (const FilterKernel& kernel : filter_kernels_1d(data_dir()))
        for (const auto& size : sizes) {
            const int w = size.first, h = size.second, r = kernel.size / 2;
            auto inside = [&](int x, int n) {
                double sum = 0.0;
                for (int i = 0; i < kernel.size; ++i)
                    if (x + i - r >= 0 && x + i - r < n)
                        sum += kernel.weights[size_t(i)];
                return sum;
            };
            const double g = gamma_float(kernel.size);
            const Image result = constant_image(w, h, glm::vec4(1.0f)).filter_separable(kernel.weights, Image::ZERO);
            ASSERT_TRUE(image_matches(
                what(kernel, Image::ZERO) + ", image of ones " + std::to_string(w) + "x" + std::to_string(h), result, w,
                h, [&](int x, int y, int) { return inside(x, w) * inside(y, h); },
                [&](int x, int y, int) { return (2.0 * g + g * g) * inside(x, w) * inside(y, h); }));
        }
}

} // namespace

TEST(Task1c, MatchesTheReferenceOutputs)
{
    // Both the filter and the reference are within (2 gamma(k) + gamma(k)^2) W^2 P of the
    // exact two-pass sums.
    const Image image = test_image();
    for (const FilterKernel& kernel : filter_kernels_1d(data_dir()))
        for (Image::WrapMode mode : all_wrap_modes) {
            const Image expected
                = stored_image(data_dir(), filter_file("separable", kernel, mode), image.width(), image.height());
            const double tolerance = 2.0 * filter_separable_bound(kernel.size, l1_norm(kernel.weights), max_abs(image));
            ASSERT_TRUE(
                image_matches(what(kernel, mode), image.filter_separable(kernel.weights, mode), expected, tolerance));
        }
}

TEST(Task1c, ImpulseGivesTheOuterProductOfTheMirroredKernel)
{
    // A single pixel v at c: the row pass gives k[c - x + r] v exactly (v is a power of two
    // per channel), the column pass one rounded product k[i] k[j] v, in either order.
    const int n = 23, c = 11;
    const glm::vec4 value(1.0f, 0.5f, 0.25f, 2.0f);
    Image impulse(n, n);
    impulse.pixel(c, c) = value;
    for (const FilterKernel& kernel : filter_kernels_1d(data_dir()))
        for (Image::WrapMode mode : all_wrap_modes) {
            const int r = kernel.size / 2;
            const Image result = impulse.filter_separable(kernel.weights, mode);
            ASSERT_TRUE(image_matches(
                what(kernel, mode) + ", a single pixel at (11, 11)", result, n, n,
                [&](int x, int y, int channel) {
                    const int i = c - x + r, j = c - y + r;
                    if (i < 0 || i >= kernel.size || j < 0 || j >= kernel.size)
                        return 0.0;
                    return double(kernel.weights[size_t(i)] * kernel.weights[size_t(j)] * value[channel]);
                },
                [](int, int, int) { return 0.0; }));
        }
}

TEST(Task1c, ConstantImageStaysConstantUnderClampAndRepeat)
{
    expect_constant_stays_constant({ { 7, 5 }, { 2, 3 } });
}

TEST(Task1c, ZeroKeepsTheKernelWeightInsideTheImage)
{
    expect_zero_keeps_the_weight_inside({ { 20, 15 }, { 7, 5 }, { 5, 3 } });
}

// Images one pixel wide or high follow the same rules, with every tap but the centre's
// outside the image along one axis: their own check, so that missing this edge case costs
// this check only.
TEST(Task1c, OnePixelWideOrHighImagesFollowTheSameRules)
{
    expect_constant_stays_constant({ { 1, 1 }, { 1, 13 }, { 13, 1 } });
    expect_zero_keeps_the_weight_inside({ { 1, 1 }, { 1, 13 }, { 13, 1 } });
}

TEST(Task1c, ImpulseKernelReturnsTheImage)
{
    const Image image = test_image();
    for (int size : { 1, 5, 11 })
        for (Image::WrapMode mode : all_wrap_modes) {
            std::vector<float> kernel(size_t(size), 0.0f);
            kernel[kernel.size() / 2] = 1.0f;
            ASSERT_TRUE(image_matches("impulse kernel of " + std::to_string(size) + " taps, " + wrap_name(mode),
                image.filter_separable(kernel, mode), image, 0.0));
        }
}

TEST(Task1c, RepeatCommutesWithCyclicShifts)
{
    const Image image = test_image();
    const int dx = 3, dy = 2, w = image.width(), h = image.height();
    Image shifted(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            shifted.pixel((x + dx) % w, (y + dy) % h) = image.pixel(x, y);
    for (const FilterKernel& kernel : filter_kernels_1d(data_dir())) {
        const Image result = image.filter_separable(kernel.weights, Image::REPEAT);
        const Image result_of_shifted = shifted.filter_separable(kernel.weights, Image::REPEAT);
        ASSERT_EQ(result.width(), w) << what(kernel, Image::REPEAT);
        ASSERT_EQ(result.height(), h) << what(kernel, Image::REPEAT);
        const double tolerance = 2.0 * filter_separable_bound(kernel.size, l1_norm(kernel.weights), max_abs(image));
        ASSERT_TRUE(image_matches(
            what(kernel, Image::REPEAT) + ", the image shifted by (3, 2)", result_of_shifted, w, h,
            [&](int x, int y, int c) { return double(result.pixel((x + w - dx) % w, (y + h - dy) % h)[c]); },
            [&](int, int, int) { return tolerance; }));
    }
}

TEST(Task1c, EmptyImageGivesEmptyResult)
{
    const std::vector<float> kernel = { 0.25f, 0.5f, 0.25f };
    for (Image::WrapMode mode : all_wrap_modes)
        EXPECT_TRUE(Image().filter_separable(kernel, mode).empty()) << wrap_name(mode);
}
