// The built-in 5x7 font: every glyph present and distinct, exact pixel coverage, clipping.
#include <cglib/core/bitmap_font.h>

#include <gtest/gtest.h>

#include <bitset>
#include <climits>
#include <map>
#include <string>

namespace {

const std::string promised = " 0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZemnsux.-+[]()/:%=";

int glyph_pixels(char c)
{
    int n = 0;
    for (int row = 0; row < cglib::glyph_height; ++row)
        n += static_cast<int>(std::bitset<8>(cglib::glyph_rows(c)[row]).count());
    return n;
}

int painted(const Image& image, const glm::vec4& color)
{
    int n = 0;
    for (const glm::vec4& p : image.pixels())
        n += (p == color);
    return n;
}

} // namespace

TEST(BitmapFont, HasEveryPromisedGlyphInsideTheFiveColumns)
{
    for (char c : promised) {
        ASSERT_TRUE(cglib::has_glyph(c)) << "no glyph for '" << c << "'";
        for (int row = 0; row < cglib::glyph_height; ++row) {
            ASSERT_EQ(cglib::glyph_rows(c)[row] & ~0b11111, 0) << "'" << c << "' row " << row << " is wider than 5";
        }
        if (c != ' ') {
            ASSERT_GT(glyph_pixels(c), 0) << "'" << c << "' is blank";
        }
    }
}

TEST(BitmapFont, GlyphsAreDistinct)
{
    std::map<std::string, char> seen;
    for (char c : promised) {
        const unsigned char* rows = cglib::glyph_rows(c);
        const std::string key(rows, rows + cglib::glyph_height);
        const auto [it, inserted] = seen.emplace(key, c);
        ASSERT_TRUE(inserted) << "'" << c << "' looks exactly like '" << it->second << "'";
    }
}

TEST(BitmapFont, UnknownCharacterIsRejectedBeforeDrawing)
{
    EXPECT_FALSE(cglib::has_glyph('?'));
    EXPECT_THROW(cglib::glyph_rows('\x01'), std::invalid_argument);
    Image image(40, 10);
    EXPECT_THROW(cglib::draw_text(image, 0, 0, "12?", glm::vec4(1.0f)), std::invalid_argument);
    EXPECT_EQ(painted(image, glm::vec4(1.0f)), 0) << "nothing may be drawn when the text is rejected";
}

TEST(BitmapFont, DrawsExactlyTheGlyphPixelsScaled)
{
    const std::string text = "1.5e-3 AABB";
    int expected = 0;
    for (char c : text)
        expected += glyph_pixels(c);
    for (int scale : { 1, 2, 3 }) {
        Image image(cglib::text_width(text, scale), cglib::glyph_height * scale);
        cglib::draw_text(image, 0, 0, text, glm::vec4(1.0f), scale);
        EXPECT_EQ(painted(image, glm::vec4(1.0f)), expected * scale * scale) << "at scale " << scale;
    }
}

TEST(BitmapFont, TextWidthCountsGapsBetweenGlyphsOnly)
{
    EXPECT_EQ(cglib::text_width(""), 0);
    EXPECT_EQ(cglib::text_width("8"), 5);
    EXPECT_EQ(cglib::text_width("88"), 11);
    EXPECT_EQ(cglib::text_width("88", 3), 33);
    EXPECT_THROW(cglib::text_width("8", 0), std::invalid_argument);
}

TEST(BitmapFont, TextOffTheImageIsClippedNotCrashing)
{
    Image image(8, 8);
    for (int x : { INT_MIN, -20, -3, 0, 5, 7, 100, INT_MAX })
        for (int y : { INT_MIN, -5, 0, 6, INT_MAX })
            cglib::draw_text(image, x, y, "88", glm::vec4(1.0f), 2);
    // The one placement fully inside at the origin drew something; the rest only clipped.
    Image inside(8, 8);
    cglib::draw_text(inside, -3, 0, "8", glm::vec4(1.0f));
    EXPECT_GT(painted(inside, glm::vec4(1.0f)), 0);
    EXPECT_LT(painted(inside, glm::vec4(1.0f)), glyph_pixels('8'));
}
