// The pictures of a spectrum: amplitude on a log scale, and phase (see spectrum_images.h).
#include <cglib/core/spectrum_images.h>

#include <cglib/core/srgb8.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

namespace cglib {
namespace {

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

Image amplitude_image(const ComplexImage& spectrum, double decades)
{
    spectrum.check_size();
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
    spectrum.check_size();
    const double pi = 3.14159265358979323846;
    std::vector<double> levels(spectrum.values.size());
    for (size_t i = 0; i < levels.size(); ++i) {
        const double phase = std::arg(std::complex<double>(spectrum.values[i]));
        levels[i] = std::isfinite(phase) ? (phase + pi) / (2.0 * pi) : 0.5;
    }
    return grey_image(spectrum.width, spectrum.height, levels);
}

} // namespace cglib
