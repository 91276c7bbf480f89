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

/// The amplitude |X| of a spectrum as a grey image on a log scale, log(1 + |X|) divided by
/// its largest value, so the range [0, 1] is used and the faint high frequencies show.
/// The PNG written from it holds that value as its grey level (it is stored so that the
/// sRGB encoding of `Image::save` gives the value back). An all-zero spectrum is black.
Image amplitude_image(const ComplexImage& spectrum);

/// The phase arg(X) of a spectrum as a grey image: -pi is black, +pi is white (grey level
/// in the PNG, as for `amplitude_image`). A zero coefficient has phase 0 (mid grey).
Image phase_image(const ComplexImage& spectrum);

} // namespace cglib
