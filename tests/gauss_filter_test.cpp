// Task 1b and 1c: Image::filter and Image::filter_separable, against a double-precision
// convolution written here, independent of Image::getPixel.
#include <cglib/core/image.h>
#include <cglib/core/parallel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

const Image::WrapMode all_wrap_modes[] = {Image::ZERO, Image::CLAMP, Image::REPEAT};

std::string name_of(Image::WrapMode mode)
{
    return mode == Image::ZERO ? "ZERO" : mode == Image::CLAMP ? "CLAMP" : "REPEAT";
}

Image random_image(int w, int h, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    Image image(w, h);
    for (glm::vec4& p : image.pixels())
        p = glm::vec4(value(random), value(random), value(random), value(random));
    return image;
}

Image constant_image(int w, int h, const glm::vec4& value)
{
    Image image(w, h);
    for (glm::vec4& p : image.pixels())
        p = value;
    return image;
}

// Where coordinate c of an axis of length n reads, or -1 for zero (written without getPixel).
long long source_index(long long c, long long n, Image::WrapMode mode)
{
    if (c >= 0 && c < n)
        return c;
    switch (mode) {
    case Image::ZERO: return -1;
    case Image::CLAMP: return c < 0 ? 0 : n - 1;
    case Image::REPEAT: return ((c % n) + n) % n;
    }
    return -1;
}

// out(x, y) = sum k(i, j) in(x + i - r, y + j - r), in double.
std::vector<glm::dvec4> reference_filter(const Image& image, const std::vector<double>& kernel, int size,
                                         Image::WrapMode mode)
{
    const int r = size / 2;
    std::vector<glm::dvec4> out(image.pixels().size(), glm::dvec4(0.0));
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            glm::dvec4 sum(0.0);
            for (int j = 0; j < size; ++j) {
                const long long sy = source_index(y + j - r, image.height(), mode);
                for (int i = 0; i < size; ++i) {
                    const long long sx = source_index(x + i - r, image.width(), mode);
                    if (sx >= 0 && sy >= 0)
                        sum += kernel[j * size + i] * glm::dvec4(image.pixel(int(sx), int(sy)));
                }
            }
            out[y * image.width() + x] = sum;
        }
    return out;
}

// The 2D Gaussian in double, from the formula, independent of the code under test.
std::vector<double> reference_gaussian_2d(int size, double sigma)
{
    const int r = size / 2;
    std::vector<double> k(size * size);
    double sum = 0.0;
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const double d2 = double(i - r) * (i - r) + double(j - r) * (j - r);
            k[j * size + i] = std::exp(-d2 / (2.0 * sigma * sigma));
            sum += k[j * size + i];
        }
    for (double& w : k)
        w /= sum;
    return k;
}

// Kernels for the filters under test, made here from the formula, so that a mistake in the
// kernel functions (task 1a) shows in their own tests and not again in every filter test.
std::vector<float> kernel_1d(int size, double sigma)
{
    const int r = size / 2;
    std::vector<double> k(size);
    double sum = 0.0;
    for (int i = 0; i < size; ++i)
        sum += k[i] = sigma == 0.0 ? (i == r) : std::exp(-double(i - r) * (i - r) / (2.0 * sigma * sigma));
    std::vector<float> result;
    for (double w : k)
        result.push_back(float(w / sum));
    return result;
}

std::vector<float> kernel_2d(int size, double sigma)
{
    if (sigma == 0.0) {
        std::vector<float> impulse(size * size, 0.0f);
        impulse[size * size / 2] = 1.0f;
        return impulse;
    }
    const std::vector<double> k = reference_gaussian_2d(size, sigma);
    return std::vector<float>(k.begin(), k.end());
}

// Largest channel difference and where it is, for failure messages.
struct Mismatch {
    double difference = 0.0;
    int x = -1, y = -1, channel = -1;
};

Mismatch compare(const Image& actual, const std::vector<glm::dvec4>& expected)
{
    Mismatch worst;
    if (actual.pixels().size() != expected.size())
        return {INFINITY, actual.width(), actual.height(), -1}; // the result has the wrong size
    for (int y = 0; y < actual.height(); ++y)
        for (int x = 0; x < actual.width(); ++x)
            for (int c = 0; c < 4; ++c) {
                const double d = std::abs(double(actual.pixel(x, y)[c]) - expected[y * actual.width() + x][c]);
                if (!(d <= worst.difference)) // NaN counts as the worst
                    worst = {std::isnan(d) ? INFINITY : d, x, y, c};
            }
    return worst;
}

std::ostream& operator<<(std::ostream& out, const Mismatch& m)
{
    if (m.channel < 0)
        return out << "the result has the wrong size (" << m.x << "x" << m.y << ")";
    return out << "largest difference " << m.difference << " at pixel (" << m.x << ", " << m.y << ") channel "
               << m.channel;
}

struct Case {
    int width, height, kernel_size;
    float sigma;
};

// Odd, prime, degenerate (1x1, 1xN, Nx1) sizes, and kernels several times wider than the image.
const Case cases[] = {
    {1, 1, 1, 1.0f},   {1, 1, 9, 2.0f},  {1, 13, 5, 1.0f},  {13, 1, 5, 1.0f},  {7, 5, 3, 1.0f},
    {31, 17, 9, 5.0f}, {13, 7, 49, 10.0f}, {3, 2, 21, 4.0f}, {37, 41, 7, 1.5f}, {64, 48, 9, 5.0f},
};

} // namespace

TEST(GaussFilter, TwoDimensionalMatchesDoubleReference)
{
    for (const Case& c : cases)
        for (Image::WrapMode mode : all_wrap_modes) {
            const Image image = random_image(c.width, c.height, 7u + c.width * 31u + c.height);
            const Image result =
                image.filter(kernel_2d(c.kernel_size, c.sigma), c.kernel_size, mode);
            ASSERT_EQ(result.width(), c.width);
            ASSERT_EQ(result.height(), c.height);
            const Mismatch m = compare(result, reference_filter(image, reference_gaussian_2d(c.kernel_size, c.sigma), c.kernel_size, mode));
            ASSERT_LE(m.difference, 1e-5) << c.width << "x" << c.height << " image, " << c.kernel_size << "x"
                                          << c.kernel_size << " kernel, " << name_of(mode) << ": " << m;
        }
}

TEST(GaussFilter, SeparableMatchesDoubleReference)
{
    for (const Case& c : cases)
        for (Image::WrapMode mode : all_wrap_modes) {
            const Image image = random_image(c.width, c.height, 11u + c.width * 17u + c.height);
            const Image result = image.filter_separable(kernel_1d(c.kernel_size, c.sigma), mode);
            ASSERT_EQ(result.width(), c.width);
            ASSERT_EQ(result.height(), c.height);
            const Mismatch m = compare(result, reference_filter(image, reference_gaussian_2d(c.kernel_size, c.sigma), c.kernel_size, mode));
            ASSERT_LE(m.difference, 1e-5) << c.width << "x" << c.height << " image, kernel " << c.kernel_size << ", "
                                          << name_of(mode) << ": " << m;
        }
}

TEST(GaussFilter, SeparableEqualsTwoDimensional)
{
    for (const Case& c : cases)
        for (Image::WrapMode mode : all_wrap_modes) {
            const Image image = random_image(c.width, c.height, 3u + c.width + c.height * 101u);
            const Image two_d = image.filter(kernel_2d(c.kernel_size, c.sigma), c.kernel_size, mode);
            const Image separable = image.filter_separable(kernel_1d(c.kernel_size, c.sigma), mode);
            std::vector<glm::dvec4> expected(two_d.pixels().begin(), two_d.pixels().end());
            const Mismatch m = compare(separable, expected);
            ASSERT_LE(m.difference, 1e-5) << c.width << "x" << c.height << " image, kernel " << c.kernel_size << ", "
                                          << name_of(mode) << ": " << m;
        }
}

TEST(GaussFilter, ImpulseResponseIsTheKernel)
{
    const int size = 9, r = size / 2, n = 21, centre = n / 2;
    const std::vector<float> k2 = kernel_2d(size, 2.0f);
    const std::vector<float> k1 = kernel_1d(size, 2.0f);
    Image impulse(n, n);
    impulse.setPixel(centre, centre, glm::vec4(1.0f));
    for (Image::WrapMode mode : all_wrap_modes) {
        const Image two_d = impulse.filter(k2, size, mode);
        const Image separable = impulse.filter_separable(k1, mode);
        ASSERT_EQ(two_d.pixels().size(), impulse.pixels().size()) << name_of(mode) << ": 2D result has the wrong size";
        ASSERT_EQ(separable.pixels().size(), impulse.pixels().size()) << name_of(mode) << ": separable result has the wrong size";
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const int i = x - centre + r, j = y - centre + r;
                const bool inside = i >= 0 && i < size && j >= 0 && j < size;
                const float expected = inside ? k2[j * size + i] : 0.0f;
                ASSERT_NEAR(two_d.pixel(x, y).r, expected, 1e-7f) << name_of(mode) << ", 2D, pixel (" << x << ", " << y << ")";
                ASSERT_NEAR(separable.pixel(x, y).a, expected, 1e-7f)
                    << name_of(mode) << ", separable, pixel (" << x << ", " << y << ")";
            }
    }
}

TEST(GaussFilter, ConstantImageStaysConstantUnderClampAndRepeat)
{
    const glm::vec4 value(0.25f, 0.5f, 0.75f, 1.0f);
    for (const Case& c : cases)
        for (Image::WrapMode mode : {Image::CLAMP, Image::REPEAT}) {
            const Image image = constant_image(c.width, c.height, value);
            const Image two_d = image.filter(kernel_2d(c.kernel_size, c.sigma), c.kernel_size, mode);
            const Image separable = image.filter_separable(kernel_1d(c.kernel_size, c.sigma), mode);
            const std::vector<glm::dvec4> expected(image.pixels().size(), glm::dvec4(value));
            const Mismatch m2 = compare(two_d, expected), ms = compare(separable, expected);
            // Float sums of up to 49^2 weights that add up to 1: a few ulps of 1.
            ASSERT_LE(m2.difference, 2e-6) << c.width << "x" << c.height << ", 2D, " << name_of(mode) << ": " << m2;
            ASSERT_LE(ms.difference, 2e-6) << c.width << "x" << c.height << ", separable, " << name_of(mode) << ": " << ms;
        }
}

TEST(GaussFilter, ZeroLowersBorderPixelsByTheKernelMassOutside)
{
    const int size = 9, r = size / 2;
    const std::vector<float> k2 = kernel_2d(size, 3.0f);
    const std::vector<float> k1 = kernel_1d(size, 3.0f);
    for (auto [w, h] : {std::pair{20, 15}, {5, 3}, {1, 1}}) {
        const Image image = constant_image(w, h, glm::vec4(1.0f));
        const Image two_d = image.filter(k2, size, Image::ZERO);
        const Image separable = image.filter_separable(k1, Image::ZERO);
        ASSERT_EQ(two_d.pixels().size(), image.pixels().size()) << "2D result has the wrong size";
        ASSERT_EQ(separable.pixels().size(), image.pixels().size()) << "separable result has the wrong size";
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                double inside = 0.0;
                for (int j = 0; j < size; ++j)
                    for (int i = 0; i < size; ++i)
                        if (x + i - r >= 0 && x + i - r < w && y + j - r >= 0 && y + j - r < h)
                            inside += k2[j * size + i];
                ASSERT_NEAR(two_d.pixel(x, y).g, inside, 1e-6) << w << "x" << h << ", 2D, pixel (" << x << ", " << y << ")";
                ASSERT_NEAR(separable.pixel(x, y).g, inside, 1e-6)
                    << w << "x" << h << ", separable, pixel (" << x << ", " << y << ")";
            }
    }
}

TEST(GaussFilter, UnitImpulseKernelReturnsTheImage)
{
    const Image image = random_image(17, 11, 5);
    for (Image::WrapMode mode : all_wrap_modes)
        for (int size : {1, 5}) {
            const Image two_d = image.filter(kernel_2d(size, 0.0f), size, mode);
            const Image separable = image.filter_separable(kernel_1d(size, 0.0f), mode);
            ASSERT_EQ(two_d.pixels().size(), image.pixels().size()) << "2D result has the wrong size";
            ASSERT_EQ(separable.pixels().size(), image.pixels().size()) << "separable result has the wrong size";
            for (size_t i = 0; i < image.pixels().size(); ++i) {
                ASSERT_EQ(two_d.pixels()[i], image.pixels()[i]) << name_of(mode) << ", size " << size << ", pixel " << i;
                ASSERT_EQ(separable.pixels()[i], image.pixels()[i]) << name_of(mode) << ", size " << size << ", pixel " << i;
            }
        }
}

TEST(GaussFilter, ResultDoesNotDependOnTheThreadCount)
{
    const Image image = random_image(97, 61, 9);
    const std::vector<float> k2 = kernel_2d(9, 5.0f);
    const std::vector<float> k1 = kernel_1d(9, 5.0f);
    cglib::set_thread_count(1);
    const Image two_d_1 = image.filter(k2, 9, Image::REPEAT);
    const Image separable_1 = image.filter_separable(k1, Image::REPEAT);
    ASSERT_EQ(two_d_1.pixels().size(), image.pixels().size()) << "2D result has the wrong size";
    ASSERT_EQ(separable_1.pixels().size(), image.pixels().size()) << "separable result has the wrong size";
    for (int threads : {2, 3, 8}) {
        cglib::set_thread_count(threads);
        const Image two_d = image.filter(k2, 9, Image::REPEAT);
        const Image separable = image.filter_separable(k1, Image::REPEAT);
        ASSERT_EQ(two_d.pixels().size(), image.pixels().size()) << threads << " threads: 2D result has the wrong size";
        ASSERT_EQ(separable.pixels().size(), image.pixels().size()) << threads << " threads: separable result has the wrong size";
        for (size_t i = 0; i < image.pixels().size(); ++i) {
            ASSERT_EQ(two_d.pixels()[i], two_d_1.pixels()[i]) << threads << " threads, 2D, pixel " << i;
            ASSERT_EQ(separable.pixels()[i], separable_1.pixels()[i]) << threads << " threads, separable, pixel " << i;
        }
    }
    cglib::set_thread_count(0);
}

TEST(GaussFilter, EmptyImageGivesEmptyResult)
{
    EXPECT_TRUE(Image().filter(kernel_2d(3, 1.0f), 3, Image::CLAMP).empty());
    EXPECT_TRUE(Image().filter_separable(kernel_1d(3, 1.0f), Image::CLAMP).empty());
}

TEST(GaussFilter, RejectsKernelsOfTheWrongSize)
{
    const Image image(4, 4);
    EXPECT_THROW(image.filter(std::vector<float>(9, 1.0f / 9), 5, Image::CLAMP), std::invalid_argument);
    EXPECT_THROW(image.filter(std::vector<float>(4, 0.25f), 2, Image::CLAMP), std::invalid_argument);
    EXPECT_THROW(image.filter(std::vector<float>(), 0, Image::CLAMP), std::invalid_argument);
    EXPECT_THROW(image.filter_separable(std::vector<float>(4, 0.25f), Image::CLAMP), std::invalid_argument);
    EXPECT_THROW(image.filter_separable(std::vector<float>(), Image::CLAMP), std::invalid_argument);
}

TEST(GaussFilter, AsymmetricKernelIsAppliedAsDocumented)
{
    // Image::filter documents out(x, y) = sum kernel[j * size + i] * in(x + i - r, y + j - r);
    // with a Gaussian kernel a transposed or mirrored index would go unnoticed, so this
    // kernel has nine different weights.
    const int size = 3;
    const std::vector<float> kernel = {0.01f, 0.02f, 0.03f, 0.04f, 0.05f, 0.06f, 0.07f, 0.08f, 0.64f};
    const std::vector<double> reference(kernel.begin(), kernel.end());
    for (Image::WrapMode mode : all_wrap_modes) {
        const Image image = random_image(11, 7, 21);
        const Mismatch m = compare(image.filter(kernel, size, mode), reference_filter(image, reference, size, mode));
        ASSERT_LE(m.difference, 1e-6) << name_of(mode) << ": " << m;
    }
}
