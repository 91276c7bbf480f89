// Heatmaps: pixels are the colour map of value / max, the legend's bar and its numbers.
#include <cglib/core/bitmap_font.h>
#include <cglib/core/colormap.h>
#include <cglib/core/heatmap.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

TEST(Heatmap, PixelsAreTheColourMapOfValueOverMax)
{
    const int w = 50, h = 4;
    std::vector<float> values(static_cast<size_t>(w * h));
    for (size_t i = 0; i < values.size(); ++i)
        values[i] = static_cast<float>(i) * 0.1f - 2.0f; // negative, in range and saturated values
    values[7] = std::numeric_limits<float>::quiet_NaN();
    cglib::HeatmapLegend legend { "COUNT", 12.5, false };
    const Image image = cglib::heatmap_image(values, w, h, legend);
    ASSERT_EQ(image.width(), w);
    ASSERT_EQ(image.height(), h + cglib::heatmap_legend_height(w));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float v = values[static_cast<size_t>(y * w + x)];
            const float t = (v > 0.0f) ? static_cast<float>(v / 12.5) : 0.0f;
            ASSERT_EQ(image.pixel(x, y), glm::vec4(cglib::inferno(t), 1.0f))
                << "pixel (" << x << ", " << y << "), value " << v;
        }
}

TEST(Heatmap, LegendBarRunsFromDarkToBright)
{
    const int w = 200, h = 10;
    const Image image = cglib::heatmap_image(std::vector<float>(w * h, 0.0f), w, h, { "T", 1.0, false });
    // Find the bar: the legend row with the most distinct colours.
    int bar_row = -1;
    for (int y = h; y < image.height() && bar_row < 0; ++y)
        if (image.pixel(w / 2, y) != image.pixel(w / 2 + 1, y) && image.pixel(10, y) != image.pixel(w - 10, y))
            bar_row = y;
    ASSERT_GE(bar_row, 0) << "no colour bar in the legend";
    const glm::vec4 left = image.pixel(10, bar_row), right = image.pixel(w - 11, bar_row);
    EXPECT_LT(left.r + left.g + left.b, right.r + right.g + right.b) << "the bar must go from dark to bright";
}

TEST(Heatmap, TicksAreNiceStepsWithinTheRange)
{
    for (double max : { 1e-7, 3e-4, 0.01, 0.3, 1.0, 7.0, 9.99, 10.0, 37.0, 123.0, 5e6 }) {
        const std::vector<double> ticks = cglib::legend_ticks(max, false);
        ASSERT_GE(ticks.size(), 3u) << "max " << max;
        ASSERT_LE(ticks.size(), 6u) << "max " << max;
        EXPECT_EQ(ticks[0], 0.0);
        const double step = ticks[1];
        const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
        EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
            << "step " << step << " for max " << max;
        EXPECT_LE(ticks.back(), max * (1 + 1e-9)) << "max " << max;
        EXPECT_GT(ticks.back() + step, max) << "a tick is missing below max " << max;
    }
}

TEST(Heatmap, IntegerTicksAreWholeNumbers)
{
    for (double max : { 1.0, 2.0, 3.0, 17.0, 250.0 }) {
        for (double tick : cglib::legend_ticks(max, true))
            ASSERT_EQ(tick, std::round(tick)) << "max " << max;
    }
    EXPECT_EQ(cglib::legend_ticks(1.0, true), (std::vector<double> { 0.0, 1.0 }));
}

TEST(Heatmap, TickLabelsReadBackAndUseOnlyFontGlyphs)
{
    for (double max : { 2e-6, 4e-3, 0.07, 1.0, 55.0, 9000.0, 3e7 }) {
        const std::vector<double> ticks = cglib::legend_ticks(max, false);
        for (double tick : ticks) {
            const std::string label = cglib::format_tick(tick, ticks[1]);
            for (char c : label)
                ASSERT_TRUE(cglib::has_glyph(c)) << "label '" << label << "' has no glyph for '" << c << "'";
            EXPECT_NEAR(std::stod(label), tick, 1e-9 + 1e-6 * tick) << "label '" << label << "'";
        }
    }
    EXPECT_EQ(cglib::format_tick(0.25, 0.05), "0.25");
    EXPECT_EQ(cglib::format_tick(40.0, 20.0), "40");
}

TEST(Heatmap, BadArgumentsAreRejected)
{
    EXPECT_THROW(cglib::heatmap_image(std::vector<float>(5), 2, 3, { "X", 1.0, false }), std::invalid_argument);
    EXPECT_THROW(cglib::heatmap_image(std::vector<float>(6), 2, 3, { "X", 0.0, false }), std::invalid_argument);
    EXPECT_THROW(
        cglib::heatmap_image(std::vector<float>(6), 2, 3, { "X", std::nan(""), false }), std::invalid_argument);
    EXPECT_THROW(cglib::heatmap_image(std::vector<float>(6), 2, 3, { "what?", 1.0, false }), std::invalid_argument);
    EXPECT_THROW(cglib::legend_ticks(-1.0, false), std::invalid_argument);
}

TEST(Heatmap, TinyImagesStillGetALegend)
{
    for (int w : { 1, 3, 16 })
        EXPECT_EQ(cglib::heatmap_image(std::vector<float>(static_cast<size_t>(w), 1.0f), w, 1, { "AABB", 2.0, true })
                      .height(),
            1 + cglib::heatmap_legend_height(w));
    EXPECT_EQ(cglib::heatmap_image({}, 0, 0, { "", 1.0, false }).width(), 0);
}

TEST(Heatmap, QuantileIgnoresNonFiniteValues)
{
    std::vector<float> values;
    for (int i = 0; i <= 100; ++i)
        values.push_back(static_cast<float>(i));
    values.push_back(std::numeric_limits<float>::infinity());
    values.push_back(std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(cglib::value_quantile(values, 0.99), 99.0);
    EXPECT_EQ(cglib::value_quantile(values, 1.0), 100.0);
    EXPECT_EQ(cglib::value_quantile(values, 0.0), 0.0);
    EXPECT_EQ(cglib::value_quantile({}, 0.5), 0.0);
    EXPECT_THROW(cglib::value_quantile(values, 1.5), std::invalid_argument);
}
