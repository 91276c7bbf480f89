/// \file
/// 8-bit sRGB pixels: what PNG files hold and what the viewer puts on screen. Both use the
/// conversion here, so a picture on screen has exactly the bytes of the PNG file that batch
/// mode writes for it.
#pragma once

#include <cglib/core/image.h>

#include <cstdint>
#include <vector>

namespace cglib {

/// A `width x height` image of 8-bit sRGB red, green, blue and linear alpha, row by row
/// from the top row, four bytes per pixel without padding.
struct Srgb8Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

/// The 8-bit sRGB code of a linear value: the sRGB transfer function (IEC 61966-2-1) of
/// `value` clamped to [0, 1], rounded to the nearest of the 256 codes, halves (within
/// 1e-4 of a code, float noise) upwards. NaN gives 0.
std::uint8_t linear_to_srgb8(float value);
/// The sRGB decoding (IEC 61966-2-1) of a display value, clamped to [0, 1], to linear
/// light, computed in double.
float srgb_to_linear(double value);
/// The linear value of an 8-bit sRGB code; `linear_to_srgb8` maps it back to `code`.
float srgb8_to_linear(std::uint8_t code);
/// A linear value in [0, 1] (alpha) as 8 bits: clamped, times 255, rounded. NaN gives 0.
std::uint8_t unit_to_8bit(float value);

/// The image as 8-bit sRGB (colour through `linear_to_srgb8`, alpha through
/// `unit_to_8bit`); rows `first_row` up to `end_row` only when given (the other rows of
/// `out` are left as they are), so a progressive picture converts just what changed.
Srgb8Image to_srgb8(const Image& image);
void to_srgb8_rows(const Image& image, int first_row, int end_row, Srgb8Image& out);

/// The 8-bit image in linear light (alpha as bytes / 255): `to_srgb8` returns it unchanged.
Image from_srgb8(const Srgb8Image& image);

} // namespace cglib
