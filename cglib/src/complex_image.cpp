// ComplexImage, Image::image_to_complex / complex_to_image, and the spectrum pictures.
#include <cglib/core/complex_image.h>
#include <cglib/core/srgb8.h>
#include <cglib/core/image.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace {

void check_consistent(const ComplexImage& data)
{
    if (data.width < 0 || data.height < 0
        || data.values.size() != static_cast<size_t>(data.width) * static_cast<size_t>(data.height))
        throw std::invalid_argument("complex image of " + std::to_string(data.width) + "x" + std::to_string(data.height)
            + " holds " + std::to_string(data.values.size()) + " numbers instead of width * height");
}

Image grey_image(int width, int height, const std::vector<double>& levels)
{
    Image image(width, height);
    for (size_t i = 0; i < levels.size(); ++i) {
        // Image::save encodes linear light to sRGB, and the file's grey level is to be levels[i].
        const float v = cglib::srgb_to_linear(levels[i]);
        image.pixels()[i] = glm::vec4(v, v, v, 1.0f);
    }
    return image;
}

} // namespace

ComplexImage::ComplexImage(int width, int height)
{
    if (width < 0 || height < 0)
        throw std::invalid_argument(
            "complex image size must not be negative, got " + std::to_string(width) + "x" + std::to_string(height));
    const auto count = static_cast<unsigned long long>(width) * static_cast<unsigned long long>(height);
    if (count > std::numeric_limits<size_t>::max() / sizeof(std::complex<float>))
        throw std::invalid_argument(
            "complex image size " + std::to_string(width) + "x" + std::to_string(height) + " is too large");
    this->width = width;
    this->height = height;
    values.assign(static_cast<size_t>(count), std::complex<float>(0.0f, 0.0f));
}

std::complex<float>& ComplexImage::at(int x, int y)
{
    assert(x >= 0 && x < width && y >= 0 && y < height);
    return values[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
}

const std::complex<float>& ComplexImage::at(int x, int y) const
{
    assert(x >= 0 && x < width && y >= 0 && y < height);
    return values[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
}

ComplexImage Image::image_to_complex(const Image& image, ComplexEncoding encoding)
{
    ComplexImage data(image.width(), image.height());
    for (size_t i = 0; i < data.values.size(); ++i) {
        const glm::vec4& p = image.pixels()[i];
        if (encoding == SPECTRUM) {
            data.values[i] = { p.r, p.g };
        } else {
            const bool grey = p.r == p.g && p.g == p.b;
            const double luminance = 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
            data.values[i] = { grey ? p.r : static_cast<float>(luminance), 0.0f };
        }
    }
    return data;
}

Image Image::complex_to_image(const ComplexImage& data, ComplexEncoding encoding)
{
    check_consistent(data);
    Image image(data.width, data.height);
    for (size_t i = 0; i < data.values.size(); ++i) {
        const std::complex<float> z = data.values[i];
        image.m_pixels[i] = encoding == SPECTRUM ? glm::vec4(z.real(), z.imag(), 0.0f, 1.0f)
                                                 : glm::vec4(z.real(), z.real(), z.real(), 1.0f);
    }
    return image;
}

namespace cglib {

Image amplitude_image(const ComplexImage& spectrum, double decades)
{
    check_consistent(spectrum);
    if (!(decades > 0.0) || !std::isfinite(decades))
        throw std::invalid_argument("amplitude_image: decades must be finite and > 0, got " + std::to_string(decades));
    std::vector<double> amplitudes(spectrum.values.size());
    double largest = 0.0;
    for (size_t i = 0; i < amplitudes.size(); ++i) {
        // A NaN or infinity in a file shows as black rather than spoiling the scale.
        const double a = std::abs(std::complex<double>(spectrum.values[i]));
        amplitudes[i] = std::isfinite(a) ? a : 0.0;
        largest = std::max(largest, amplitudes[i]);
    }
    // Grey level 1 + log10(|X| / largest) / decades: white at the largest amplitude, black
    // `decades` below it. Independent of the units of the spectrum.
    std::vector<double> levels(amplitudes.size(), 0.0);
    if (largest > 0.0)
        for (size_t i = 0; i < levels.size(); ++i)
            if (amplitudes[i] > 0.0)
                levels[i] = 1.0 + std::log10(amplitudes[i] / largest) / decades;
    return grey_image(spectrum.width, spectrum.height, levels);
}

Image phase_image(const ComplexImage& spectrum)
{
    check_consistent(spectrum);
    const double pi = 3.14159265358979323846;
    std::vector<double> levels(spectrum.values.size());
    for (size_t i = 0; i < levels.size(); ++i) {
        const double phase = std::arg(std::complex<double>(spectrum.values[i]));
        levels[i] = std::isfinite(phase) ? (phase + pi) / (2.0 * pi) : 0.5;
    }
    return grey_image(spectrum.width, spectrum.height, levels);
}

} // namespace cglib
