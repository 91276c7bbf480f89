// Internal to the Fourier study and extremes: the reference of the inverse transform, and
// the methods measured.
#pragma once

#include <cglib/core/complex_image.h>
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/methods/fft.h>
#include <cglib/oracles/dft.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

namespace cglib::jobs::tradeoffs {

// The inverse transform of `input` in long double (the oracle's, dft.h).
inline std::vector<std::complex<double>> reference_inverse(const ComplexImage& input)
{
    return oracles::dft_separable(input, DiscreteFourier2D::INVERSE);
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
