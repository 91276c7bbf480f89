// printable: what a message shows of text from a file.
#include <cglib/core/printable.h>

#include <gtest/gtest.h>

#include <string>

using cglib::printable;

namespace {

/// True if `text` holds no byte a terminal would obey instead of showing.
bool has_no_control_bytes(const std::string& text)
{
    for (char c : text)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f)
            return false;
    return true;
}

} // namespace

TEST(Printable, PlainTextIsUnchanged)
{
    EXPECT_EQ(printable("scenes/hall.glb"), "scenes/hall.glb");
    EXPECT_EQ(printable("a 'quoted' name, 100% \"done\""), "a 'quoted' name, 100% \"done\"");
    EXPECT_EQ(printable(""), "");
}

TEST(Printable, ValidUtf8IsUnchanged)
{
    const std::string text = "Gr\xc3\xbc\xc3\x9f"
                             "e \xe2\x82\xac \xf0\x9f\x99\x82"; // Grüße € and an emoji
    EXPECT_EQ(printable(text), text);
}

TEST(Printable, ControlCharactersBecomeEscapes)
{
    EXPECT_EQ(printable("a\nb"), "a\\nb");
    EXPECT_EQ(printable("a\rb\tc"), "a\\rb\\tc");
    EXPECT_EQ(printable("\x1b[31mred"), "\\x1b[31mred");
    EXPECT_EQ(printable("\x07\x08\x7f"), "\\x07\\x08\\x7f");
}

TEST(Printable, NulDoesNotEndTheText)
{
    EXPECT_EQ(printable(std::string("cut\0here", 8)), "cut\\0here");
}

TEST(Printable, BackslashIsDoubled)
{
    EXPECT_EQ(printable("C:\\scenes\\n"), "C:\\\\scenes\\\\n");
}

TEST(Printable, InvalidUtf8BytesBecomeHexEscapes)
{
    EXPECT_EQ(printable("a\x80z"), "a\\x80z"); // a stray continuation byte
    EXPECT_EQ(printable("a\xc3"), "a\\xc3"); // a sequence cut short by the end
    EXPECT_EQ(printable("\xc3(z"), "\\xc3(z"); // ... or by a byte that does not continue it
    EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf"); // an overlong '/'
    EXPECT_EQ(printable("\xe0\x80\xaf"), "\\xe0\\x80\\xaf"); // the same in three bytes
    EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80"); // a UTF-16 surrogate
    EXPECT_EQ(printable("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80"); // beyond U+10FFFF
    EXPECT_EQ(printable("\xff\xfe"), "\\xff\\xfe");
}

TEST(Printable, ControlCharactersBeyondAsciiBecomeEscapes)
{
    EXPECT_EQ(printable("a\xc2\x9b"
                        "31m"),
        "a\\u009b31m"); // the C1 control CSI
    EXPECT_EQ(printable("a\xe2\x80\xae"
                        "b"),
        "a\\u202eb"); // right-to-left override
    EXPECT_EQ(printable("a\xe2\x80\xa8"
                        "b"),
        "a\\u2028b"); // line separator
}

TEST(Printable, LongTextIsCutAndSaysSo)
{
    const std::string text(1000, 'x');
    const std::string shown = printable(text);
    EXPECT_EQ(shown, std::string(200, 'x') + "... (cut, 1000 bytes in all)");
    EXPECT_EQ(printable(std::string(200, 'x')), std::string(200, 'x')) << "200 bytes fit";
    EXPECT_EQ(printable("abcdef", 3), "abc... (cut, 6 bytes in all)");
}

TEST(Printable, CutNeverSplitsAnEscapeOrACharacter)
{
    // 199 bytes, then an escape of two and a character of two bytes: neither fits whole.
    EXPECT_EQ(printable(std::string(199, 'x') + "\n"), std::string(199, 'x') + "... (cut, 200 bytes in all)");
    EXPECT_EQ(printable(std::string(199, 'x') + "\xc3\xbc"), std::string(199, 'x') + "... (cut, 201 bytes in all)");
}

TEST(Printable, EveryByteGivesPrintableText)
{
    std::string all;
    for (int byte = 0; byte < 256; ++byte)
        all += static_cast<char>(byte);
    const std::string shown = printable(all, 10000);
    EXPECT_TRUE(has_no_control_bytes(shown)) << shown;
    // Shown again, only its backslashes change: it is valid UTF-8 without control characters.
    std::string doubled;
    for (char c : shown)
        doubled += c == '\\' ? std::string("\\\\") : std::string(1, c);
    EXPECT_EQ(printable(shown, 10000), doubled);
}
