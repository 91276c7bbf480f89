// Internal to the Gauss studies and extremes: the float64 reference of the filters, written
// independently of the students' functions (Image::getPixel is the framework's).
#pragma once

#include <cglib/core/image.h>

#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace cglib::jobs::tradeoffs {

// The normalised Gaussian of `size` taps in double: the references' kernel.
inline std::vector<double> gaussian_weights(int size, double sigma)
{
    std::vector<double> weights(static_cast<size_t>(size));
    const int r = size / 2;
    double sum = 0.0;
    for (int i = 0; i < size; ++i) {
        const double x = i - r;
        weights[static_cast<size_t>(i)] = sigma > 0.0 ? std::exp(-x * x / (2.0 * sigma * sigma)) : (x == 0.0);
        sum += weights[static_cast<size_t>(i)];
    }
    for (double& w : weights)
        w /= sum;
    return weights;
}

// Rows, then columns, with `kernel` in double, through getPixel's wrap mode: the float64
// reference (the 2D Gaussian is the outer product of the 1D one, so it serves both filters).
inline std::vector<glm::dvec4> reference_filter(
    const Image& image, const std::vector<double>& kernel, Image::WrapMode wrap)
{
    const int w = image.width(), h = image.height(), taps = static_cast<int>(kernel.size()), r = taps / 2;
    std::vector<glm::dvec4> rows(static_cast<size_t>(w) * h), out(rows.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::dvec4 sum(0.0);
            for (int i = 0; i < taps; ++i)
                sum += kernel[static_cast<size_t>(i)] * glm::dvec4(image.getPixel(x + i - r, y, wrap));
            rows[static_cast<size_t>(y) * w + x] = sum;
        }
    // The column pass reads the row pass's results with the same wrap rule.
    auto row_result = [&](int x, int y) {
        if (y < 0 || y >= h) {
            if (wrap == Image::ZERO)
                return glm::dvec4(0.0);
            y = wrap == Image::CLAMP ? std::clamp(y, 0, h - 1) : ((y % h) + h) % h;
        }
        return rows[static_cast<size_t>(y) * w + x];
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::dvec4 sum(0.0);
            for (int j = 0; j < taps; ++j)
                sum += kernel[static_cast<size_t>(j)] * row_result(x, y + j - r);
            out[static_cast<size_t>(y) * w + x] = sum;
        }
    return out;
}

} // namespace cglib::jobs::tradeoffs
