// Task 1a: Image::create_gaussian_kernel_1d and Image::create_gaussian_kernel_2d.
#include <cglib/core/image.h>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <vector>

namespace {

double sum_of(const std::vector<float>& kernel)
{
    double sum = 0.0;
    for (float w : kernel)
        sum += w;
    return sum;
}

// Sigmas from 1e-30 to 1e30, a factor of 10 apart, plus the float extremes.
std::vector<float> extreme_sigmas()
{
    std::vector<float> sigmas = {0.0f, std::numeric_limits<float>::denorm_min(), FLT_MIN, FLT_MAX};
    for (int e = -30; e <= 30; ++e)
        sigmas.push_back(static_cast<float>(std::pow(10.0, e)));
    return sigmas;
}

} // namespace

TEST(GaussKernel, OneDimensionalMatchesTheSheet)
{
    // The sheet: size 3, sigma 1 gives 0.274 0.452 0.274 to three decimals.
    const std::vector<float> kernel = Image::create_gaussian_kernel_1d(3, 1.0f);
    ASSERT_EQ(kernel.size(), 3u);
    const double expected[] = {0.274, 0.452, 0.274};
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(kernel[i], expected[i], 0.0005) << "weight " << i;
}

TEST(GaussKernel, TwoDimensionalMatchesTheSheet)
{
    const std::vector<float> kernel = Image::create_gaussian_kernel_2d(3, 1.0f);
    ASSERT_EQ(kernel.size(), 9u);
    const double expected[] = {0.075, 0.124, 0.075, 0.124, 0.204, 0.124, 0.075, 0.124, 0.075};
    for (int i = 0; i < 9; ++i)
        EXPECT_NEAR(kernel[i], expected[i], 0.0005) << "weight (" << i % 3 << ", " << i / 3 << ")";
}

TEST(GaussKernel, OneDimensionalSumsToOneForEverySizeAndSigma)
{
    for (float sigma : extreme_sigmas())
        for (int size = 1; size <= 201; size += 2) {
            const std::vector<float> kernel = Image::create_gaussian_kernel_1d(size, sigma);
            ASSERT_EQ(kernel.size(), static_cast<size_t>(size));
            for (size_t i = 0; i < kernel.size(); ++i)
                ASSERT_TRUE(std::isfinite(kernel[i]) && kernel[i] >= 0.0f)
                    << "size " << size << ", sigma " << sigma << ": weight " << i << " is " << kernel[i];
            ASSERT_NEAR(sum_of(kernel), 1.0, 1e-6) << "size " << size << ", sigma " << sigma;
        }
}

TEST(GaussKernel, TwoDimensionalSumsToOneForEverySizeAndSigma)
{
    for (float sigma : extreme_sigmas())
        for (int size = 1; size <= 201; size += (size < 21 ? 2 : 30)) {
            const std::vector<float> kernel = Image::create_gaussian_kernel_2d(size, sigma);
            ASSERT_EQ(kernel.size(), static_cast<size_t>(size) * size);
            for (size_t i = 0; i < kernel.size(); ++i)
                ASSERT_TRUE(std::isfinite(kernel[i]) && kernel[i] >= 0.0f)
                    << "size " << size << ", sigma " << sigma << ": weight " << i << " is " << kernel[i];
            ASSERT_NEAR(sum_of(kernel), 1.0, 1e-6) << "size " << size << ", sigma " << sigma;
        }
}

TEST(GaussKernel, IsSymmetricAboutTheCentre)
{
    for (float sigma : {0.3f, 1.0f, 5.0f, 10.0f, 1e4f})
        for (int size : {1, 3, 9, 49, 201}) {
            const std::vector<float> k = Image::create_gaussian_kernel_1d(size, sigma);
            ASSERT_EQ(k.size(), size_t(size)) << "sigma " << sigma;
            for (int i = 0; i < size; ++i)
                ASSERT_EQ(k[i], k[size - 1 - i]) << "size " << size << ", sigma " << sigma << ", weight " << i;
            const std::vector<float> k2 = Image::create_gaussian_kernel_2d(size, sigma);
            ASSERT_EQ(k2.size(), size_t(size) * size) << "sigma " << sigma;
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    const float w = k2[y * size + x];
                    ASSERT_EQ(w, k2[y * size + (size - 1 - x)]) << "size " << size << ", (" << x << ", " << y << ")";
                    ASSERT_EQ(w, k2[(size - 1 - y) * size + x]) << "size " << size << ", (" << x << ", " << y << ")";
                    ASSERT_EQ(w, k2[x * size + y]) << "size " << size << ", (" << x << ", " << y << ") transposed";
                }
        }
}

TEST(GaussKernel, FollowsTheGaussianShape)
{
    // w(x) / w(0) = exp(-x^2 / (2 sigma^2)), checked in double for every tap.
    for (float sigma : {0.5f, 1.0f, 5.0f, 10.0f})
        for (int size : {3, 9, 49}) {
            const std::vector<float> k = Image::create_gaussian_kernel_1d(size, sigma);
            ASSERT_EQ(k.size(), size_t(size)) << "sigma " << sigma;
            const int r = size / 2;
            for (int i = 0; i < size; ++i) {
                const double x = i - r;
                const double expected = std::exp(-x * x / (2.0 * sigma * double(sigma)));
                const double ratio = double(k[i]) / double(k[r]);
                ASSERT_NEAR(ratio, expected, 1e-6 * std::max(1.0, expected) + 1e-7 * expected)
                    << "size " << size << ", sigma " << sigma << ", offset " << x;
            }
        }
}

TEST(GaussKernel, TwoDimensionalIsTheOuterProductOfOneDimensional)
{
    for (float sigma : {0.0f, 1e-30f, 0.7f, 5.0f, 10.0f, 1e30f})
        for (int size : {1, 3, 9, 49}) {
            const std::vector<float> k1 = Image::create_gaussian_kernel_1d(size, sigma);
            const std::vector<float> k2 = Image::create_gaussian_kernel_2d(size, sigma);
            ASSERT_EQ(k1.size(), size_t(size)) << "sigma " << sigma;
            ASSERT_EQ(k2.size(), size_t(size) * size) << "sigma " << sigma;
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    const double product = double(k1[y]) * double(k1[x]);
                    // Both sides are rounded to float once or twice: allow a few ulps.
                    ASSERT_NEAR(k2[y * size + x], product, 4e-7 * product + 1e-30)
                        << "size " << size << ", sigma " << sigma << ", weight (" << x << ", " << y << ")";
                }
        }
}

TEST(GaussKernel, SigmaZeroIsTheUnitImpulse)
{
    const std::vector<float> k = Image::create_gaussian_kernel_1d(7, 0.0f);
    EXPECT_EQ(k, (std::vector<float>{0, 0, 0, 1, 0, 0, 0}));
}

TEST(GaussKernel, TinySigmaIsAnExactImpulse)
{
    for (float sigma : {1e-30f, std::numeric_limits<float>::denorm_min(), 1e-3f}) {
        const std::vector<float> k = Image::create_gaussian_kernel_1d(9, sigma);
        EXPECT_EQ(k, (std::vector<float>{0, 0, 0, 0, 1, 0, 0, 0, 0})) << "sigma " << sigma;
        const std::vector<float> k2 = Image::create_gaussian_kernel_2d(9, sigma);
        ASSERT_EQ(k2.size(), 81u) << "sigma " << sigma;
        for (int i = 0; i < 81; ++i)
            ASSERT_EQ(k2[i], i == 40 ? 1.0f : 0.0f) << "sigma " << sigma << ", weight " << i;
    }
}

TEST(GaussKernel, HugeSigmaIsABox)
{
    for (float sigma : {1e30f, FLT_MAX})
        for (int size : {3, 49, 201}) {
            const std::vector<float> k = Image::create_gaussian_kernel_1d(size, sigma);
            ASSERT_EQ(k.size(), size_t(size)) << "sigma " << sigma;
            for (int i = 0; i < size; ++i)
                ASSERT_EQ(k[i], k[0]) << "size " << size << ", sigma " << sigma << ", weight " << i;
            EXPECT_NEAR(sum_of(k), 1.0, 1e-6) << "size " << size << ", sigma " << sigma;
        }
}

TEST(GaussKernel, WeightsDecreaseAwayFromTheCentre)
{
    for (float sigma : {0.5f, 1.0f, 5.0f, 10.0f}) {
        const std::vector<float> k = Image::create_gaussian_kernel_1d(49, sigma);
        ASSERT_EQ(k.size(), 49u) << "sigma " << sigma;
        for (int i = 25; i < 49; ++i)
            ASSERT_LE(k[i], k[i - 1]) << "sigma " << sigma << ", weight " << i;
    }
}

TEST(GaussKernel, RejectsBadSigma)
{
    for (float sigma : {-1.0f, -1e-30f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                        -std::numeric_limits<float>::infinity()}) {
        EXPECT_THROW(Image::create_gaussian_kernel_1d(3, sigma), std::invalid_argument) << "sigma " << sigma;
        EXPECT_THROW(Image::create_gaussian_kernel_2d(3, sigma), std::invalid_argument) << "sigma " << sigma;
    }
}

TEST(GaussKernel, RejectsEvenZeroAndNegativeSizes)
{
    for (int size : {0, 2, 4, 48, -1, -3, std::numeric_limits<int>::min()}) {
        EXPECT_THROW(Image::create_gaussian_kernel_1d(size, 1.0f), std::invalid_argument) << "size " << size;
        EXPECT_THROW(Image::create_gaussian_kernel_2d(size, 1.0f), std::invalid_argument) << "size " << size;
    }
}

TEST(GaussKernel, RejectionMessageNamesTheValue)
{
    try {
        Image::create_gaussian_kernel_1d(4, 1.0f);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("4"), std::string::npos) << error.what();
    }
}

#include <cglib/core/kernel_arguments.h>

TEST(GaussKernelSize, CoversThreeSigmaOnEachSide)
{
    EXPECT_EQ(cglib::gaussian_kernel_size(0.0f), 1);
    EXPECT_EQ(cglib::gaussian_kernel_size(0.2f), 3);
    EXPECT_EQ(cglib::gaussian_kernel_size(1.0f), 7);
    EXPECT_EQ(cglib::gaussian_kernel_size(5.0f), 31);
    EXPECT_EQ(cglib::gaussian_kernel_size(10.0f), 61);
}

TEST(GaussKernelSize, RejectsSigmasWithoutARepresentableSize)
{
    EXPECT_THROW(cglib::gaussian_kernel_size(1e30f), std::invalid_argument);
    EXPECT_THROW(cglib::gaussian_kernel_size(-1.0f), std::invalid_argument);
    EXPECT_THROW(cglib::gaussian_kernel_size(std::numeric_limits<float>::quiet_NaN()), std::invalid_argument);
}
