/// \file
/// `ComplexImage`: a grid of complex numbers, the form in which the bonus task (Fourier)
/// holds spectra and images while it transforms them, and the pictures that show a
/// spectrum (amplitude on a log scale, phase).
#pragma once

#include <complex>
#include <vector>

class Image;

/// `width x height` complex numbers stored row by row without padding; row 0 is the top
/// row, as in `Image`. Index (x, y) is at `values[y * width + x]`.
struct ComplexImage {
    int width = 0;
    int height = 0;
    std::vector<std::complex<float>> values;

    /// An empty grid (0 x 0).
    ComplexImage() = default;
    /// A `width x height` grid of zeros. Throws `std::invalid_argument` for a negative size
    /// or one whose element count does not fit in memory arithmetic.
    ComplexImage(int width, int height);

    /// The number at column `x`, row `y` (inside the grid; checked in debug builds).
    std::complex<float>& at(int x, int y);
    const std::complex<float>& at(int x, int y) const;

    bool empty() const { return values.empty(); }
};

namespace cglib {

/// Decades of amplitude that `amplitude_image` shows between black and white.
constexpr double amplitude_decades = 5.0;

/// The amplitude |X| of a spectrum as a grey image on a log scale: the largest amplitude
/// is white, amplitudes `amplitude_decades` decades below it or smaller are black, grey
/// level 1 + log10(|X| / max |X|) / amplitude_decades in between, so the faint high
/// frequencies show beside the strong centre. The PNG written from it holds that level as
/// its grey value (the pixel is stored so that the sRGB encoding of `Image::save` gives the
/// level back). An all-zero spectrum is black.
/// `decades` (finite, > 0) widens or narrows the scale; the viewer's slider sets it.
/// Throws `std::invalid_argument` for another `decades`.
Image amplitude_image(const ComplexImage& spectrum, double decades = amplitude_decades);

/// The phase arg(X) of a spectrum as a grey image: -pi is black, +pi is white (grey level
/// in the PNG, as for `amplitude_image`). A zero coefficient has phase 0 (mid grey).
Image phase_image(const ComplexImage& spectrum);

} // namespace cglib
