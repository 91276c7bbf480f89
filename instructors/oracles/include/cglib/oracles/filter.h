/// \file
/// The oracles of tasks 1b and 1c: the convolution of an image with a kernel in double,
/// written without Image::getPixel and the students' filters, in 2D (any kernel) and
/// separably (a 1D kernel along rows, then columns).
#pragma once

#include <cglib/core/image.h>

#include <glm/vec4.hpp>

#include <cstddef>
#include <vector>

namespace cglib::oracles {

/// Where coordinate c of an axis of length n reads under `mode`, or -1 for zero.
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

/// out(x, y) = sum k(i, j) in(x + i - r, y + j - r) in double, `kernel` `size` x `size` row by
/// row, r = size / 2, the weights as given.
inline std::vector<glm::dvec4> filter_2d(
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
                        sum += kernel[std::size_t(j * size + i)] * glm::dvec4(image.pixel(int(sx), int(sy)));
                }
            }
            out[std::size_t(y) * std::size_t(image.width()) + std::size_t(x)] = sum;
        }
    return out;
}

/// Rows, then columns, with the 1D `kernel` in double; the column pass reads the row pass's
/// sums with the same wrap rule. For a Gaussian this is the 2D filter with its outer product.
inline std::vector<glm::dvec4> filter_separable(
    const Image& image, const std::vector<double>& kernel, Image::WrapMode mode)
{
    const int w = image.width(), h = image.height(), taps = static_cast<int>(kernel.size()), r = taps / 2;
    std::vector<glm::dvec4> rows(std::size_t(w) * std::size_t(h), glm::dvec4(0.0)), out(rows.size(), glm::dvec4(0.0));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::dvec4 sum(0.0);
            for (int i = 0; i < taps; ++i)
                if (const long long sx = source_index(x + i - r, w, mode); sx >= 0)
                    sum += kernel[std::size_t(i)] * glm::dvec4(image.pixel(int(sx), y));
            rows[std::size_t(y) * std::size_t(w) + std::size_t(x)] = sum;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::dvec4 sum(0.0);
            for (int j = 0; j < taps; ++j)
                if (const long long sy = source_index(y + j - r, h, mode); sy >= 0)
                    sum += kernel[std::size_t(j)] * rows[std::size_t(sy) * std::size_t(w) + std::size_t(x)];
            out[std::size_t(y) * std::size_t(w) + std::size_t(x)] = sum;
        }
    return out;
}

} // namespace cglib::oracles
