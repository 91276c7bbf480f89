// Instructors only, not shipped. The oracle of the filter grades (grade_1b_test.cpp,
// grade_1c_test.cpp): a convolution in double written without Image::getPixel, random
// images, and Gaussian kernels made here from the formula, so that task 1a's functions are
// never called.
#pragma once

#include <cglib/core/image.h>

#include <cmath>
#include <random>
#include <vector>

namespace grading {

inline Image random_image(int w, int h, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    Image image(w, h);
    for (glm::vec4& p : image.pixels())
        for (int c = 0; c < 4; ++c)
            p[c] = value(random);
    return image;
}

// Where coordinate c of an axis of length n reads, or -1 for zero.
inline long long source_index(long long c, long long n, Image::WrapMode mode)
{
    if (c >= 0 && c < n)
        return c;
    switch (mode) {
    case Image::ZERO:
        return -1;
    case Image::CLAMP:
        return c < 0 ? 0 : n - 1;
    case Image::REPEAT:
        return ((c % n) + n) % n;
    }
    return -1;
}

/// out(x, y) = sum k(i, j) in(x + i - r, y + j - r) in double, the weights as given.
inline std::vector<glm::dvec4> reference_filter(
    const Image& image, const std::vector<double>& kernel, int size, Image::WrapMode mode)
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
                        sum += kernel[size_t(j * size + i)] * glm::dvec4(image.pixel(int(sx), int(sy)));
                }
            }
            out[size_t(y) * size_t(image.width()) + size_t(x)] = sum;
        }
    return out;
}

/// The normalised 1D Gaussian from the formula in double, rounded to float.
inline std::vector<float> gaussian_1d(int size, double sigma)
{
    const int r = size / 2;
    std::vector<double> k(static_cast<size_t>(size));
    double sum = 0.0;
    for (int i = 0; i < size; ++i)
        sum += k[size_t(i)] = sigma == 0.0 ? (i == r) : std::exp(-double(i - r) * (i - r) / (2.0 * sigma * sigma));
    std::vector<float> result;
    for (double w : k)
        result.push_back(float(w / sum));
    return result;
}

/// The normalised 2D Gaussian from the formula in double, rounded to float.
inline std::vector<float> gaussian_2d(int size, double sigma)
{
    const int r = size / 2;
    std::vector<double> k(size_t(size) * size);
    double sum = 0.0;
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const double d2 = double(i - r) * (i - r) + double(j - r) * (j - r);
            sum += k[size_t(j * size + i)] = sigma == 0.0 ? (d2 == 0.0) : std::exp(-d2 / (2.0 * sigma * sigma));
        }
    std::vector<float> result;
    for (double w : k)
        result.push_back(float(w / sum));
    return result;
}

/// An image size, a kernel size and a sigma: odd, prime, degenerate (1x1, 1xN, Nx1) sizes,
/// and kernels several times wider than the image.
struct FilterCase {
    int width, height, kernel_size;
    float sigma;
};
const FilterCase filter_cases[] = {
    { 1, 1, 1, 1.0f },
    { 1, 1, 9, 2.0f },
    { 1, 13, 5, 1.0f },
    { 13, 1, 5, 1.0f },
    { 7, 5, 3, 1.0f },
    { 31, 17, 9, 5.0f },
    { 13, 7, 49, 10.0f },
    { 3, 2, 21, 4.0f },
    { 37, 41, 7, 1.5f },
    { 64, 48, 9, 5.0f },
};

} // namespace grading
