/// \file
/// A tiny built-in 5x7 pixel font for labels drawn into images (heatmap legends): digits,
/// the capital letters, the lower-case letters of units and numbers (e, m, n, s, u, x) and
/// the punctuation ` . - + [ ] ( ) / : % =`. Drawing text needs no font file and no library.
#pragma once

#include <cglib/core/image.h>

#include <glm/vec4.hpp>

#include <string>

namespace cglib {

/// Size of one glyph in font pixels; glyphs are set one font pixel apart.
constexpr int glyph_width = 5;
constexpr int glyph_height = 7;

/// True if the font has a glyph for `c`.
bool has_glyph(char c);

/// The glyph of `c` as 7 rows, top row first; bit 4 of a row is its leftmost pixel.
/// Throws `std::invalid_argument` naming the character if the font has no glyph for it.
const unsigned char* glyph_rows(char c);

/// Width in image pixels of `text` drawn at `scale` (>= 1): 6 font pixels per character,
/// minus the gap after the last one; 0 for empty text.
int text_width(const std::string& text, int scale = 1);

/// Draws `text` with the top-left corner of its first glyph at pixel (x, y), each font pixel
/// a `scale x scale` square of `color`. Pixels outside the image are skipped, so text may run
/// off any edge. Throws `std::invalid_argument` for a character without glyph (before drawing
/// anything) or a scale < 1.
void draw_text(Image& image, int x, int y, const std::string& text, const glm::vec4& color, int scale = 1);

} // namespace cglib
