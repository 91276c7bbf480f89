// The heatmaps' colour map: inferno's known end points, rising lightness, clamping.
#include <cglib/core/colormap.h>
#include <cglib/oracles/srgb.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

// CIE L* (D65) of a linear-light sRGB colour, in double: the lightness a viewer perceives.
double lightness(const glm::vec3& linear)
{
    const double y = 0.2126729 * linear.r + 0.7151522 * linear.g + 0.0721750 * linear.b;
    const double f = y > 216.0 / 24389.0 ? std::cbrt(y) : (24389.0 / 27.0 * y + 16.0) / 116.0;
    return 116.0 * f - 16.0;
}

} // namespace

TEST(Colormap, EndsMatchMatplotlibsInfernoTable)
{
    // matplotlib's _inferno_data, first and last entries. The polynomial fit stays within
    // 0.01 of the table; 0.02 leaves room for that, not for a wrong map.
    const glm::vec3 first(0.001462f, 0.000466f, 0.013866f), last(0.988362f, 0.998364f, 0.644924f);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(cglib::inferno_srgb(0.0f)[c], first[c], 0.02) << "channel " << c << " at t = 0";
        EXPECT_NEAR(cglib::inferno_srgb(1.0f)[c], last[c], 0.02) << "channel " << c << " at t = 1";
    }
}

TEST(Colormap, LightnessRisesStrictlyFromZeroToOne)
{
    constexpr int steps = 1000;
    double previous = lightness(cglib::inferno(0.0f));
    for (int i = 1; i <= steps; ++i) {
        const float t = static_cast<float>(i) / steps;
        const double l = lightness(cglib::inferno(t));
        ASSERT_GT(l, previous) << "lightness does not rise at t = " << t;
        previous = l;
    }
    EXPECT_LT(lightness(cglib::inferno(0.0f)), 5.0) << "inferno starts near black";
    EXPECT_GT(lightness(cglib::inferno(1.0f)), 95.0) << "inferno ends near white";
}

TEST(Colormap, OutOfRangeAndNanAreClamped)
{
    EXPECT_EQ(cglib::inferno(-3.0f), cglib::inferno(0.0f));
    EXPECT_EQ(cglib::inferno(7.0f), cglib::inferno(1.0f));
    EXPECT_EQ(cglib::inferno(std::numeric_limits<float>::infinity()), cglib::inferno(1.0f));
    EXPECT_EQ(cglib::inferno(std::numeric_limits<float>::quiet_NaN()), cglib::inferno(0.0f));
    for (int i = 0; i <= 100; ++i) {
        const glm::vec3 c = cglib::inferno_srgb(i / 100.0f);
        for (int k = 0; k < 3; ++k)
            ASSERT_TRUE(c[k] >= 0.0f && c[k] <= 1.0f) << "channel " << k << " at t = " << i / 100.0f << ": " << c[k];
    }
}

TEST(Colormap, LinearIsTheSrgbDecodingOfTheDisplayValues)
{
    for (int i = 0; i <= 20; ++i) {
        const float t = i / 20.0f;
        const glm::vec3 display = cglib::inferno_srgb(t), linear = cglib::inferno(t);
        for (int k = 0; k < 3; ++k) {
            const double d = display[k];
            const double expected = cglib::oracles::srgb_decode(d);
            ASSERT_NEAR(linear[k], expected, 1e-6) << "channel " << k << " at t = " << t;
        }
    }
}
