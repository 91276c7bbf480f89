/// \file
/// The oracle of sRGB: IEC 61966-2-1's transfer functions in double, written apart from
/// cglib's srgb8.h, which the tests check against them.
#pragma once

#include <cmath>

namespace cglib::oracles {

/// Linear light in [0, 1] to the sRGB value in [0, 1].
inline double srgb_encode(double linear)
{
    return linear <= 0.0031308 ? linear * 12.92 : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

/// The sRGB value in [0, 1] to linear light.
inline double srgb_decode(double value)
{
    return value <= 0.04045 ? value / 12.92 : std::pow((value + 0.055) / 1.055, 2.4);
}

} // namespace cglib::oracles
