/// \file
/// The pictures of a spectrum that `cg --fourier` writes and the viewer shows beside the
/// reconstruction: its amplitude on a log scale and its phase, as grey images.
#pragma once

#include <cglib/core/complex_image.h>
#include <cglib/core/image.h>

namespace cglib {

/// Decades of amplitude that `amplitude_image` shows between black and white by default.
constexpr double amplitude_decades = 5.0;

/// The amplitude |X| of a spectrum as a grey image on a log scale: the largest amplitude
/// is white, amplitudes `decades` decades below it or smaller are black, grey level
/// 1 + log10(|X| / max |X|) / decades in between, so the faint high frequencies show beside
/// the strong centre. The PNG written from it holds that level as its grey value (the pixel
/// is stored so that the sRGB encoding of `Image::save` gives the level back). An all-zero
/// spectrum is black. Throws `std::invalid_argument` for `decades` not finite and > 0, or a
/// spectrum whose size does not match its values.
Image amplitude_image(const ComplexImage& spectrum, double decades = amplitude_decades);

/// The phase arg(X) of a spectrum as a grey image: -pi is black, +pi is white (grey level
/// in the PNG, as for `amplitude_image`). A zero coefficient has phase 0 (mid grey).
Image phase_image(const ComplexImage& spectrum);

} // namespace cglib
