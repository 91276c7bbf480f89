/// \file
/// The perceptually ordered colour map of cglib's heatmaps: matplotlib's *inferno*
/// (S. van der Walt and N. Smith, 2015), whose lightness rises steadily from black through
/// purple and orange to pale yellow, so larger values always read as brighter, also in grey
/// print and for colour-blind readers.
#pragma once

#include <cglib/core/srgb8.h> // srgb_to_linear, which callers of the colour maps use

#include <glm/vec3.hpp>

namespace cglib {

/// Inferno at `t` in [0, 1] (values outside are clamped, NaN counts as 0), as sRGB-encoded
/// display values in [0, 1]. Evaluated as Matt Zucker's degree-6 polynomial fit of the
/// matplotlib table (public domain, https://www.shadertoy.com/view/WlfXRN), which stays
/// within about 0.01 of the table.
glm::vec3 inferno_srgb(float t);

/// The same colour in linear light, ready to store in an `Image` (whose PNG writer encodes
/// to sRGB again, so the file shows exactly `inferno_srgb(t)` up to 8-bit rounding).
glm::vec3 inferno(float t);

} // namespace cglib
