/// \file
/// Heatmaps: one number per pixel shown through the inferno colour map, with a legend (the
/// colour bar, its tick numbers and a title) drawn into a strip below the picture, so a saved
/// PNG says by itself what its colours mean.
#pragma once

#include <cglib/core/image.h>

#include <string>
#include <vector>

namespace cglib {

/// What the legend of a heatmap says, and its scale.
struct HeatmapLegend {
    /// The title above the colour bar, in the characters of `bitmap_font.h`, e.g.
    /// "AABB INTERSECTIONS PER RAY".
    std::string title;
    /// The value at the bright end of the colour map (finite, > 0); larger values saturate.
    double max_value = 1.0;
    /// True for counts: ticks fall on whole numbers only.
    bool integer_ticks = false;
};

/// Height in pixels of the legend strip below a heatmap of the given width (the legend is
/// drawn twice as large for images 640 pixels wide and more).
int heatmap_legend_height(int width);

/// The tick values of a legend for [0, max_value]: 0, s, 2s, ... up to max_value, for the
/// smallest step s from 1, 2, 5 times a power of ten that gives at most 6 ticks (at least 3
/// unless `integer_ticks` forces s >= 1). Throws `std::invalid_argument` unless max_value is
/// finite and > 0.
std::vector<double> legend_ticks(double max_value, bool integer_ticks);

/// The text of tick `value` for ticks `step` apart: as few decimals as the step needs
/// ("0.25", "40"), or exponent form ("2e-05", "3e+06") for very small or large steps.
std::string format_tick(double value, double step);

/// The heatmap of `values` (`width x height`, row by row): pixel (x, y) is
/// inferno(values[y * width + x] / legend.max_value) (NaN and negative values show as 0),
/// followed by the legend strip, so the image is `width x (height + heatmap_legend_height(width))`.
/// Throws `std::invalid_argument` if `values` does not hold `width * height` numbers, for a
/// negative size, an invalid max_value or a title character the font does not have.
Image heatmap_image(const std::vector<float>& values, int width, int height, const HeatmapLegend& legend);

/// The `quantile` (in [0, 1]) of the finite values, e.g. 0.99 for a scale that ignores the
/// slowest 1 % of pixels (timer noise, a preempted thread); 0 if there are none.
/// Throws `std::invalid_argument` for a quantile outside [0, 1].
double value_quantile(const std::vector<float>& values, double quantile);

} // namespace cglib
