#include <cglib/core/heatmap.h>

#include <cglib/core/bitmap_font.h>
#include <cglib/core/colormap.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace cglib {
namespace {

int legend_scale(int width)
{
    return width >= 640 ? 2 : 1;
}

void check_max_value(double max_value)
{
    if (!(std::isfinite(max_value) && max_value > 0.0))
        throw std::invalid_argument("heatmap: max value must be finite and > 0, got " + std::to_string(max_value));
}

double tick_step(double max_value, bool integer_ticks)
{
    // Walk the 1-2-5 sequence up from a power of ten below max / 5.
    double decade = std::pow(10.0, std::floor(std::log10(max_value / 5.0)));
    for (;;) {
        for (double mantissa : { 1.0, 2.0, 5.0 }) {
            const double step = mantissa * decade;
            if (integer_ticks && step < 1.0)
                continue;
            if (max_value / step <= 5.0 * (1.0 + 1e-9))
                return step;
        }
        decade *= 10.0;
    }
}

void fill_rect(Image& image, int x0, int y0, int x1, int y1, const glm::vec4& color)
{
    for (int y = std::max(0, y0); y < std::min(image.height(), y1); ++y)
        for (int x = std::max(0, x0); x < std::min(image.width(), x1); ++x)
            image.pixel(x, y) = color;
}

glm::vec4 heat_color(float value, double max_value)
{
    const float t = (value > 0.0f) ? static_cast<float>(value / max_value) : 0.0f; // NaN fails value > 0
    return glm::vec4(inferno(t), 1.0f);
}

} // namespace

int heatmap_legend_height(int width)
{
    const int s = legend_scale(width);
    // padding, title, gap, bar, tick, gap, numbers, padding
    return s * (4 + glyph_height + 3 + 8 + 2 + 1 + glyph_height + 4);
}

std::vector<double> legend_ticks(double max_value, bool integer_ticks)
{
    check_max_value(max_value);
    const double step = tick_step(max_value, integer_ticks);
    std::vector<double> ticks;
    for (int i = 0; i * step <= max_value * (1.0 + 1e-9); ++i)
        ticks.push_back(i * step);
    return ticks;
}

std::string format_tick(double value, double step)
{
    char text[32];
    if (step >= 1e5 || step < 1e-3) {
        std::snprintf(text, sizeof text, "%.3g", value);
    } else {
        const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
        std::snprintf(text, sizeof text, "%.*f", decimals, value);
    }
    return text;
}

Image heatmap_image(const std::vector<float>& values, int width, int height, const HeatmapLegend& legend)
{
    if (width < 0 || height < 0)
        throw std::invalid_argument("heatmap: negative size " + std::to_string(width) + "x" + std::to_string(height));
    if (values.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
        throw std::invalid_argument("heatmap: " + std::to_string(values.size()) + " values for a "
            + std::to_string(width) + "x" + std::to_string(height) + " image");
    check_max_value(legend.max_value);
    for (char c : legend.title)
        glyph_rows(c); // throws for a character the font lacks

    const int s = legend_scale(width);
    Image image(width, height + heatmap_legend_height(width));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.pixel(x, y) = heat_color(values[static_cast<size_t>(y) * width + x], legend.max_value);

    // The legend: dark grey ground, title, colour bar, ticks and numbers.
    const glm::vec4 ground(0.01f, 0.01f, 0.01f, 1.0f);
    const glm::vec4 ink(0.9f, 0.9f, 0.9f, 1.0f);
    fill_rect(image, 0, height, width, image.height(), ground);
    const int margin = 8 * s;
    const int title_y = height + 4 * s;
    draw_text(image, margin, title_y, legend.title, ink, s);

    const int bar_y0 = title_y + (glyph_height + 3) * s;
    const int bar_y1 = bar_y0 + 8 * s;
    const int bar_x0 = margin;
    const int bar_x1 = std::max(bar_x0 + 1, width - margin);
    const int bar_length = bar_x1 - bar_x0;
    for (int x = bar_x0; x < bar_x1; ++x) {
        const float t = (static_cast<float>(x - bar_x0) + 0.5f) / static_cast<float>(bar_length);
        fill_rect(image, x, bar_y0, x + 1, bar_y1, glm::vec4(inferno(t), 1.0f));
    }

    const std::vector<double> ticks = legend_ticks(legend.max_value, legend.integer_ticks);
    const double step = ticks.size() > 1 ? ticks[1] : legend.max_value;
    const int numbers_y = bar_y1 + 3 * s;
    for (double tick : ticks) {
        const int x = bar_x0 + static_cast<int>(std::lround(tick / legend.max_value * (bar_length - 1)));
        fill_rect(image, x - (s - 1) / 2, bar_y1, x - (s - 1) / 2 + s, bar_y1 + 2 * s, ink);
        const std::string label = format_tick(tick, step);
        // Centred under the tick, but kept inside the image.
        const int label_width = text_width(label, s);
        const int label_x = std::clamp(x - label_width / 2, 0, std::max(0, width - label_width));
        draw_text(image, label_x, numbers_y, label, ink, s);
    }
    return image;
}

double value_quantile(const std::vector<float>& values, double quantile)
{
    if (!(quantile >= 0.0 && quantile <= 1.0))
        throw std::invalid_argument("value_quantile: quantile must be in [0, 1], got " + std::to_string(quantile));
    std::vector<float> finite;
    finite.reserve(values.size());
    for (float v : values)
        if (std::isfinite(v))
            finite.push_back(v);
    if (finite.empty())
        return 0.0;
    const size_t k
        = std::min(finite.size() - 1, static_cast<size_t>(quantile * static_cast<double>(finite.size() - 1) + 0.5));
    std::nth_element(finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(k), finite.end());
    return finite[k];
}

} // namespace cglib
