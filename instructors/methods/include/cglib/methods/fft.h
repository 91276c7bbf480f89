/// \file
/// `cglib::fft_2d`: the fast end of the speed/accuracy trade for the bonus task's
/// transform. Same convention as `DiscreteFourier2D::transform` (centred, unitary, see
/// discrete_fourier_2d.h), any size in O(MN log MN):
///  - mixed radix (Stockham autosort, radices 4, 2, 3, 5 and any prime up to 13) when the
///    length has only small prime factors;
///  - Bluestein's chirp-z algorithm otherwise: a length-n transform becomes a cyclic
///    convolution of length L >= 2n - 1 with only factors 2, 3, 5, done by the mixed radix
///    (L. Bluestein, "A linear filtering approach to the computation of the discrete
///    Fourier transform", 1970).
/// Arithmetic is in float; twiddle factors and chirps are computed in double from exactly
/// reduced integer phases, so the error stays near float rounding times log(MN).
#pragma once

#include <cglib/core/complex_image.h>
#include <cglib/core/discrete_fourier_2d.h>

namespace cglib {

/// The centred, unitary 2D transform (1) (`FORWARD`) or (2) (`INVERSE`) of `input`,
/// computed with fast 1D transforms along rows and columns on `thread_count()` threads.
/// An empty input gives an empty result. Throws `std::invalid_argument` if `input.values`
/// does not hold `width * height` numbers or a side is longer than 2^28.
ComplexImage fft_2d(const ComplexImage& input, DiscreteFourier2D::Direction direction);

} // namespace cglib
