// Internal to the Fourier study and extremes: the long double reference of the inverse
// transform, written independently of the students' DFT, and the methods measured.
#pragma once

#include <cglib/core/complex_image.h>
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/methods/fft.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

namespace cglib::jobs::tradeoffs {

using LongComplex = std::complex<long double>;

// The inverse transform (2) along one line of n values, in long double: x_k = 1/sqrt(n)
// sum_m X_m e^{2 pi i k (m/n - 1/2)}, the phase k m reduced modulo n in integers and the
// e^{-i pi k} = (-1)^k taken out exactly.
inline void reference_line(std::vector<LongComplex>& line, const std::vector<LongComplex>& roots)
{
    const size_t n = line.size();
    std::vector<LongComplex> out(n);
    const long double scale = 1.0L / std::sqrt(static_cast<long double>(n));
    for (size_t k = 0; k < n; ++k) {
        long double re = 0.0L, im = 0.0L;
        size_t j = 0; // k m modulo n
        for (size_t m = 0; m < n; ++m) {
            // Written out: std::complex's operator* checks every product for NaN.
            re += line[m].real() * roots[j].real() - line[m].imag() * roots[j].imag();
            im += line[m].real() * roots[j].imag() + line[m].imag() * roots[j].real();
            j += k;
            if (j >= n)
                j -= n;
        }
        const long double s = k % 2 ? -scale : scale;
        out[k] = LongComplex(s * re, s * im);
    }
    line = std::move(out);
}

// The inverse transform of `input` in long double, rows then columns.
inline std::vector<std::complex<double>> reference_inverse(const ComplexImage& input)
{
    const int w = input.width, h = input.height;
    const long double pi = 3.141592653589793238462643383279502884L;
    auto roots_of = [&](int n) {
        std::vector<LongComplex> roots(static_cast<size_t>(n));
        for (int j = 0; j < n; ++j)
            roots[static_cast<size_t>(j)] = std::polar(1.0L, 2.0L * pi * j / n);
        return roots;
    };
    std::vector<LongComplex> data(input.values.begin(), input.values.end());
    const std::vector<LongComplex> row_roots = roots_of(w), column_roots = roots_of(h);
    std::vector<LongComplex> line(static_cast<size_t>(w));
    for (int y = 0; y < h; ++y) {
        std::copy(data.begin() + std::ptrdiff_t(y) * w, data.begin() + std::ptrdiff_t(y + 1) * w, line.begin());
        reference_line(line, row_roots);
        std::copy(line.begin(), line.end(), data.begin() + std::ptrdiff_t(y) * w);
    }
    line.resize(static_cast<size_t>(h));
    for (int x = 0; x < w; ++x) {
        for (int y = 0; y < h; ++y)
            line[static_cast<size_t>(y)] = data[static_cast<size_t>(y) * w + x];
        reference_line(line, column_roots);
        for (int y = 0; y < h; ++y)
            data[static_cast<size_t>(y) * w + x] = line[static_cast<size_t>(y)];
    }
    return std::vector<std::complex<double>>(data.begin(), data.end());
}

struct Method {
    const char* name;
    ComplexImage (*inverse)(const ComplexImage&);
};

inline ComplexImage dft_float(const ComplexImage& x)
{
    return DiscreteFourier2D::transform(x, DiscreteFourier2D::INVERSE, DiscreteFourier2D::FLOAT);
}

inline ComplexImage dft_double(const ComplexImage& x)
{
    return DiscreteFourier2D::transform(x, DiscreteFourier2D::INVERSE, DiscreteFourier2D::DOUBLE);
}

inline ComplexImage fft(const ComplexImage& x)
{
    return cglib::fft_2d(x, DiscreteFourier2D::INVERSE);
}

inline std::vector<Method> fourier_methods()
{
    return { { "dft float", dft_float }, { "dft double", dft_double }, { "fft", fft } };
}

} // namespace cglib::jobs::tradeoffs
