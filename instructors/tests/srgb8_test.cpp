// 8-bit sRGB: the conversion PNG files and the viewer share, against a double-precision
// reference.
#include "test_support.h"

#include <cglib/core/srgb8.h>
#include <cglib/oracles/srgb.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <random>
#include <vector>

namespace {

double reference_encode(double linear)
{
    return cglib::oracles::srgb_encode(std::clamp(linear, 0.0, 1.0));
}

double reference_decode(double code)
{
    return cglib::oracles::srgb_decode(code);
}

} // namespace

TEST(Srgb8, EveryCodeRoundTrips)
{
    for (int code = 0; code < 256; ++code)
        ASSERT_EQ(cglib::linear_to_srgb8(cglib::srgb8_to_linear(std::uint8_t(code))), code) << "code " << code;
}

TEST(Srgb8, DecodingMatchesDoubleReference)
{
    for (int code = 0; code < 256; ++code)
        ASSERT_NEAR(cglib::srgb8_to_linear(std::uint8_t(code)), reference_decode(code / 255.0), 1e-7)
            << "code " << code;
}

TEST(Srgb8, EncodingIsTheNearestCode)
{
    // Random values and values right beside every rounding boundary: the chosen code is
    // the nearest in sRGB space, as 255 * encode(v) rounded in double says; within 1e-4 of
    // a code below a half, the documented tolerance for halves, it may already round up.
    std::mt19937 random(4);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<float> values;
    for (int i = 0; i < 100000; ++i)
        values.push_back(unit(random));
    for (int code = 1; code < 256; ++code) {
        const float boundary = float(reference_decode((code - 0.5) / 255.0));
        values.push_back(std::nextafter(boundary, 0.0f));
        values.push_back(std::nextafter(boundary, 2.0f));
    }
    for (const float v : values) {
        const double exact = 255.0 * reference_encode(v);
        const int code = cglib::linear_to_srgb8(v);
        // Float noise of the linear value is about 1e-5 of a code: near the ends of the
        // tolerance band either code is right.
        const double below_half = 0.5 - (exact - std::floor(exact));
        if (below_half > -2e-5 && below_half < 0.8e-4)
            ASSERT_EQ(code, int(std::floor(exact)) + 1) << "value " << v << " is " << exact << ": a half rounds up";
        else if (std::abs(below_half) <= 2e-5 || std::abs(below_half - 1e-4) < 2e-5)
            ASSERT_NEAR(code, exact, 0.5 + 1.2e-4) << "value " << v;
        else
            ASSERT_EQ(code, int(std::lround(exact))) << "value " << v << " is " << exact << " in 8-bit sRGB";
    }
}

TEST(Srgb8, EncodingIsTheSearchOfTheBoundaries)
{
    // The encoding starts from a table indexed by the value's top bits: it must give what
    // a plain search of the 255 rounding boundaries (halves 1e-4 of a code early) gives, at
    // every table entry's first float and its neighbours and right beside every boundary.
    std::vector<float> boundaries;
    for (int code = 1; code < 256; ++code)
        boundaries.push_back(float(reference_decode((code - 0.5 - 1e-4) / 255.0)));
    const auto search
        = [&](float v) { return int(std::upper_bound(boundaries.begin(), boundaries.end(), v) - boundaries.begin()); };
    std::vector<float> values;
    for (std::uint32_t bits = 0; bits <= 0x3f800000u; bits += 1u << 16)
        for (std::uint32_t near = std::max(bits, 2u) - 2; near <= bits + 2; ++near) {
            float v = 0.0f;
            std::memcpy(&v, &near, sizeof v);
            values.push_back(v);
        }
    for (float boundary : boundaries) {
        float v = boundary;
        for (int i = 0; i < 4; ++i)
            v = std::nextafter(v, 0.0f);
        for (int i = 0; i < 9; ++i, v = std::nextafter(v, 2.0f))
            values.push_back(v);
    }
    for (const float v : values)
        ASSERT_EQ(cglib::linear_to_srgb8(v), search(v)) << "value " << v;
}

TEST(Srgb8, EncodingIsMonotone)
{
    int previous = 0;
    for (float v = 0.0f; v <= 1.0f; v += 1.0f / 65536.0f) {
        const int code = cglib::linear_to_srgb8(v);
        ASSERT_GE(code, previous) << "at " << v;
        previous = code;
    }
}

TEST(Srgb8, ExtremesClampAndNanIsZero)
{
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(cglib::linear_to_srgb8(-1.0f), 0);
    EXPECT_EQ(cglib::linear_to_srgb8(-inf), 0);
    EXPECT_EQ(cglib::linear_to_srgb8(std::numeric_limits<float>::denorm_min()), 0);
    EXPECT_EQ(cglib::linear_to_srgb8(1.0f), 255);
    EXPECT_EQ(cglib::linear_to_srgb8(1e30f), 255);
    EXPECT_EQ(cglib::linear_to_srgb8(inf), 255);
    EXPECT_EQ(cglib::linear_to_srgb8(std::nanf("")), 0);
    EXPECT_EQ(cglib::unit_to_8bit(std::nanf("")), 0);
    EXPECT_EQ(cglib::unit_to_8bit(-0.5f), 0);
    EXPECT_EQ(cglib::unit_to_8bit(0.5f), 128);
    EXPECT_EQ(cglib::unit_to_8bit(7.0f), 255);
}

TEST(Srgb8, ImageConversionKeepsLayoutAndRoundTrips)
{
    // 411 pixels: a row of 1644 bytes, not a multiple of 8; row order must survive.
    cglib::Srgb8Image bytes;
    bytes.width = 411;
    bytes.height = 3;
    std::mt19937 random(5);
    for (int i = 0; i < bytes.width * bytes.height * 4; ++i)
        bytes.rgba.push_back(std::uint8_t(random() & 0xff));
    const Image linear = cglib::from_srgb8(bytes);
    ASSERT_EQ(linear.width(), 411);
    ASSERT_EQ(linear.height(), 3);
    const cglib::Srgb8Image back = cglib::to_srgb8(linear);
    ASSERT_EQ(back.width, 411);
    ASSERT_EQ(back.height, 3);
    for (size_t i = 0; i < bytes.rgba.size(); ++i)
        ASSERT_EQ(back.rgba[i], bytes.rgba[i])
            << "pixel " << (i / 4) % 411 << ", " << i / 4 / 411 << " channel " << i % 4;
}

TEST(Srgb8, PartialRowsLeaveTheOthers)
{
    Image image(2, 3);
    for (glm::vec4& p : image.pixels())
        p = glm::vec4(1.0f);
    cglib::Srgb8Image out;
    cglib::to_srgb8_rows(image, 1, 2, out);
    ASSERT_EQ(out.rgba.size(), 2u * 3u * 4u);
    for (size_t i = 0; i < out.rgba.size(); ++i)
        ASSERT_EQ(out.rgba[i], (i / 8 == 1) ? 255 : 0) << "byte " << i;
}

TEST(Srgb8, PngFileHoldsTheseBytes)
{
    // Alpha below 1 too: colour must be stored as it is, not divided by alpha.
    Image image(5, 2);
    std::mt19937 random(6);
    std::uniform_real_distribution<float> unit(-0.1f, 1.1f);
    for (glm::vec4& p : image.pixels())
        p = glm::vec4(unit(random), unit(random), unit(random), std::clamp(unit(random), 0.0f, 1.0f));
    const auto path = (cglib_test::scratch_dir() / "bytes.png").string();
    image.save(path);
    const cglib::Srgb8Image expected = cglib::to_srgb8(image);
    const cglib::Srgb8Image read = cglib::to_srgb8(Image::load(path));
    ASSERT_EQ(read.rgba.size(), expected.rgba.size());
    for (size_t i = 0; i < read.rgba.size(); ++i)
        ASSERT_EQ(read.rgba[i], expected.rgba[i]) << "byte " << i;
}

TEST(Srgb8, WrongByteCountIsRejected)
{
    cglib::Srgb8Image bad;
    bad.width = 2;
    bad.height = 2;
    bad.rgba.resize(15);
    EXPECT_THROW(cglib::from_srgb8(bad), std::invalid_argument);
}

// The image conversion encodes every channel exactly as linear_to_srgb8 and unit_to_8bit
// do, for values all over the float range and the special ones.
TEST(Srgb8, ImageConversionEqualsTheEncodingOfEachValue)
{
    const float inf = std::numeric_limits<float>::infinity();
    const float special[]
        = { 0.0f, -0.0f, 1.0f, 0.5f, -1.0f, inf, -inf, std::nanf(""), 1e-30f, 0.9999999f, 1.0000001f };
    Image image(97, 13);
    std::mt19937 random(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_int_distribution<int> pick(0, int(std::size(special)) - 1);
    for (size_t i = 0; i < image.pixels().size(); ++i) {
        glm::vec4& p = image.pixels()[i];
        for (int c = 0; c < 4; ++c)
            p[c] = i % 7 == 0 ? special[pick(random)] : std::pow(unit(random), 3.0f) * 1.1f;
    }
    const cglib::Srgb8Image bytes = cglib::to_srgb8(image);
    for (size_t i = 0; i < image.pixels().size(); ++i) {
        const glm::vec4& p = image.pixels()[i];
        for (int c = 0; c < 3; ++c)
            ASSERT_EQ(bytes.rgba[4 * i + size_t(c)], cglib::linear_to_srgb8(p[c])) << "pixel " << i << " channel " << c;
        ASSERT_EQ(bytes.rgba[4 * i + 3], cglib::unit_to_8bit(p.a)) << "pixel " << i << " alpha " << p.a;
    }
}
