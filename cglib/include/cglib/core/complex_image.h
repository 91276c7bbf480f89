/// \file
/// `ComplexImage`: a grid of complex numbers, the form in which the bonus task (Fourier)
/// holds spectra and images while it transforms them. The pictures that show a spectrum are
/// in spectrum_images.h.
#pragma once

#include <complex>
#include <vector>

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
    /// Throws `std::invalid_argument` naming both unless `values` holds `width * height`
    /// numbers and neither is negative.
    void check_size() const;
};
