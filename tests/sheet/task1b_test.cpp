// Task 1b: Image::filter with a 2D kernel.
//
// The reference solution's outputs on a 7 x 5 test image (tests/sheet/data/filter/) for
// every wrap mode, with two asymmetric kernels and two Gaussians, two of them wider than the
// image; and what every correct filter does: the impulse response is the mirrored kernel, a
// constant image stays constant, ZERO loses the weight outside, an impulse kernel returns
// the image, REPEAT commutes with cyclic shifts. The kernels come from the data files or are
// written out here, never from task 1a. Tolerances are bounds on float rounding.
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
    return kernel.name + " kernel (" + std::to_string(kernel.size) + "x" + std::to_string(kernel.size) + "), "
        + wrap_name(mode);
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
    // Every tap reads the constant c, so every pixel is c sum w, within gamma(n) W c.
    const glm::vec4 value(0.25f, 0.5f, 0.75f, 1.0f);
    for (const FilterKernel& kernel : filter_kernels_2d(data_dir()))
        for (const auto& size : sizes)
            for (Image::WrapMode mode : { Image::CLAMP, Image::REPEAT }) {
                double sum = 0.0;
                for (float w : kernel.weights)
                    sum += w;
                const Image result
                    = constant_image(size.first, size.second, value).filter(kernel.weights, kernel.size, mode);
                const std::string name = what(kernel, mode) + ", constant " + std::to_string(size.first) + "x"
                    + std::to_string(size.second) + " image";
                ASSERT_TRUE(image_matches(
                    name, result, size.first, size.second, [&](int, int, int ch) { return sum * value[ch]; },
                    [&](int, int, int ch) {
                        return filter_2d_bound(kernel.size, l1_norm(kernel.weights), value[ch]);
                    }));
            }
}

void expect_zero_keeps_the_weight_inside(const std::vector<std::pair<int, int>>& sizes)
{
    // An image of ones under ZERO: each pixel is the sum of the weights whose taps fall
    // inside the image, within gamma(n) of that sum.
    for (const FilterKernel& kernel : filter_kernels_2d(data_dir()))
        for (const auto& size : sizes) {
            const int w = size.first, h = size.second, r = kernel.size / 2;
            auto inside = [&](int x, int y) {
                double sum = 0.0;
                for (int j = 0; j < kernel.size; ++j)
                    for (int i = 0; i < kernel.size; ++i)
                        if (x + i - r >= 0 && x + i - r < w && y + j - r >= 0 && y + j - r < h)
                            sum += kernel.weights[size_t(j * kernel.size + i)];
                return sum;
            };
            const Image result = constant_image(w, h, glm::vec4(1.0f)).filter(kernel.weights, kernel.size, Image::ZERO);
            ASSERT_TRUE(image_matches(
                what(kernel, Image::ZERO) + ", image of ones " + std::to_string(w) + "x" + std::to_string(h), result, w,
                h, [&](int x, int y, int) { return inside(x, y); },
                [&](int x, int y, int) { return gamma_float(kernel.size * kernel.size) * inside(x, y); }));
        }
}

} // namespace

TEST(Task1b, MatchesTheReferenceOutputs)
{
    // Both the filter and the reference are within gamma(n) W P of the exact sums.
    const Image image = test_image();
    for (const FilterKernel& kernel : filter_kernels_2d(data_dir()))
        for (Image::WrapMode mode : all_wrap_modes) {
            const Image expected
                = stored_image(data_dir(), filter_file("filter", kernel, mode), image.width(), image.height());
            const double tolerance = 2.0 * filter_2d_bound(kernel.size, l1_norm(kernel.weights), max_abs(image));
            ASSERT_TRUE(image_matches(
                what(kernel, mode), image.filter(kernel.weights, kernel.size, mode), expected, tolerance));
        }
}

TEST(Task1b, ImpulseGivesTheMirroredKernel)
{
    // out(x, y) = sum k(i, j) in(x + i - r, y + j - r): a single pixel at c is read by tap
    // (i, j) from out(c - i + r, c - j + r). One product with a power of two and sums of
    // zeros are exact, so the result is exact.
    const int n = 23, c = 11;
    const glm::vec4 value(1.0f, 0.5f, 0.25f, 2.0f);
    Image impulse(n, n);
    impulse.pixel(c, c) = value;
    for (const FilterKernel& kernel : filter_kernels_2d(data_dir()))
        for (Image::WrapMode mode : all_wrap_modes) {
            const int r = kernel.size / 2;
            const Image result = impulse.filter(kernel.weights, kernel.size, mode);
            ASSERT_TRUE(image_matches(
                what(kernel, mode) + ", a single pixel at (11, 11)", result, n, n,
                [&](int x, int y, int channel) {
                    const int i = c - x + r, j = c - y + r;
                    const bool inside = i >= 0 && i < kernel.size && j >= 0 && j < kernel.size;
                    return inside ? double(kernel.weights[size_t(j * kernel.size + i)] * value[channel]) : 0.0;
                },
                [](int, int, int) { return 0.0; }));
        }
}

TEST(Task1b, ConstantImageStaysConstantUnderClampAndRepeat)
{
    expect_constant_stays_constant({ { 7, 5 }, { 2, 3 } });
}

TEST(Task1b, ZeroKeepsTheKernelWeightInsideTheImage)
{
    expect_zero_keeps_the_weight_inside({ { 20, 15 }, { 7, 5 }, { 5, 3 } });
}

// Images one pixel wide or high follow the same rules, with every tap but the centre's
// outside the image along one axis: their own check, so that missing this edge case costs
// this check only.
TEST(Task1b, OnePixelWideOrHighImagesFollowTheSameRules)
{
    expect_constant_stays_constant({ { 1, 1 }, { 1, 13 }, { 13, 1 } });
    expect_zero_keeps_the_weight_inside({ { 1, 1 }, { 1, 13 }, { 13, 1 } });
}

TEST(Task1b, ImpulseKernelReturnsTheImage)
{
    // 1 times a pixel plus zeros is exact.
    const Image image = test_image();
    for (int size : { 1, 5, 11 })
        for (Image::WrapMode mode : all_wrap_modes) {
            std::vector<float> kernel(size_t(size) * size, 0.0f);
            kernel[kernel.size() / 2] = 1.0f;
            ASSERT_TRUE(image_matches(
                "impulse kernel " + std::to_string(size) + "x" + std::to_string(size) + ", " + wrap_name(mode),
                image.filter(kernel, size, mode), image, 0.0));
        }
}

TEST(Task1b, RepeatCommutesWithCyclicShifts)
{
    // Under REPEAT the image tiles the plane: filtering a cyclically shifted image gives the
    // shifted result, for kernels that wrap around the image more than once too. Both are
    // within gamma(n) W P of the same exact sums.
    const Image image = test_image();
    const int dx = 3, dy = 2, w = image.width(), h = image.height();
    Image shifted(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            shifted.pixel((x + dx) % w, (y + dy) % h) = image.pixel(x, y);
    for (const FilterKernel& kernel : filter_kernels_2d(data_dir())) {
        const Image result = image.filter(kernel.weights, kernel.size, Image::REPEAT);
        const Image result_of_shifted = shifted.filter(kernel.weights, kernel.size, Image::REPEAT);
        ASSERT_EQ(result.width(), w) << what(kernel, Image::REPEAT);
        ASSERT_EQ(result.height(), h) << what(kernel, Image::REPEAT);
        const double tolerance = 2.0 * filter_2d_bound(kernel.size, l1_norm(kernel.weights), max_abs(image));
        ASSERT_TRUE(image_matches(
            what(kernel, Image::REPEAT) + ", the image shifted by (3, 2)", result_of_shifted, w, h,
            [&](int x, int y, int c) { return double(result.pixel((x + w - dx) % w, (y + h - dy) % h)[c]); },
            [&](int, int, int) { return tolerance; }));
    }
}

TEST(Task1b, EmptyImageGivesEmptyResult)
{
    const std::vector<float> kernel = { 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f };
    for (Image::WrapMode mode : all_wrap_modes)
        EXPECT_TRUE(Image().filter(kernel, 3, mode).empty()) << wrap_name(mode);
}
