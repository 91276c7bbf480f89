// Image: construction, getPixel's wrap modes for every integer coordinate, file I/O.
#include "test_support.h"

#include <cglib/core/image.h>
#include <cglib/oracles/srgb.h>

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <fstream>
#include <random>

namespace {

// A w x h image whose pixel (x, y) is (x, y, x + 10 y, 1): every pixel tells where it is.
Image coordinate_image(int w, int h)
{
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.setPixel(x, y, glm::vec4(float(x), float(y), float(x + 10 * y), 1.0f));
    return image;
}

int floor_mod(long long c, int n)
{
    const long long r = c % n;
    return static_cast<int>(r < 0 ? r + n : r);
}

const int probe_coordinates[]
    = { INT_MIN, INT_MIN + 1, -1000003, -14, -7, -6, -1, 0, 1, 5, 6, 7, 13, 1000003, INT_MAX - 1, INT_MAX };

} // namespace

TEST(Image, NewImageIsZeroAndHasItsSize)
{
    const Image image(7, 3);
    ASSERT_EQ(image.width(), 7);
    ASSERT_EQ(image.height(), 3);
    for (const glm::vec4& p : image.pixels())
        ASSERT_EQ(p, glm::vec4(0.0f));
}

TEST(Image, NegativeSizeIsRejected)
{
    EXPECT_THROW(Image(-1, 4), std::invalid_argument);
}

TEST(Image, GetPixelZeroIsZeroOutside)
{
    const Image image = coordinate_image(7, 5);
    for (int y : probe_coordinates)
        for (int x : probe_coordinates) {
            const bool inside = x >= 0 && x < 7 && y >= 0 && y < 5;
            const glm::vec4 expected = inside ? image.pixel(x, y) : glm::vec4(0.0f);
            ASSERT_EQ(image.getPixel(x, y, Image::ZERO), expected) << "at (" << x << ", " << y << ")";
        }
}

TEST(Image, GetPixelClampRepeatsTheNearestEdge)
{
    const Image image = coordinate_image(7, 5);
    for (int y : probe_coordinates)
        for (int x : probe_coordinates) {
            const glm::vec4 expected = image.pixel(std::clamp(x, 0, 6), std::clamp(y, 0, 4));
            ASSERT_EQ(image.getPixel(x, y, Image::CLAMP), expected) << "at (" << x << ", " << y << ")";
        }
}

TEST(Image, GetPixelRepeatTilesThePlane)
{
    const Image image = coordinate_image(7, 5);
    for (int y : probe_coordinates)
        for (int x : probe_coordinates) {
            const glm::vec4 expected = image.pixel(floor_mod(x, 7), floor_mod(y, 5));
            ASSERT_EQ(image.getPixel(x, y, Image::REPEAT), expected) << "at (" << x << ", " << y << ")";
        }
}

TEST(Image, GetPixelOnOneByOneImage)
{
    Image image(1, 1);
    image.setPixel(0, 0, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    for (int c : probe_coordinates) {
        EXPECT_EQ(image.getPixel(c, c, Image::CLAMP), image.pixel(0, 0)) << "at " << c;
        EXPECT_EQ(image.getPixel(c, c, Image::REPEAT), image.pixel(0, 0)) << "at " << c;
    }
}

TEST(ImageFile, PngRoundTripKeepsEightBitValues)
{
    // Every 8-bit sRGB code must survive decode-to-linear and encode-back exactly.
    Image image(256, 2);
    for (int x = 0; x < 256; ++x) {
        const double c = x / 255.0;
        const float linear = static_cast<float>(cglib::oracles::srgb_decode(c));
        image.setPixel(x, 0, glm::vec4(linear, linear, linear, x / 255.0f));
        image.setPixel(x, 1, glm::vec4(0.0f, linear, 1.0f, 1.0f));
    }
    const auto path = (cglib_test::scratch_dir() / "round_trip.png").string();
    image.save(path);
    const Image back = Image::load(path);
    ASSERT_EQ(back.width(), 256);
    ASSERT_EQ(back.height(), 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 256; ++x)
            for (int c = 0; c < 4; ++c)
                ASSERT_NEAR(back.pixel(x, y)[c], image.pixel(x, y)[c], 1e-6f)
                    << "pixel (" << x << ", " << y << ") channel " << c;
}

TEST(ImageFile, PngDecodesSrgbToLinear)
{
    // sRGB code 128 is linear 0.2158605 (IEC 61966-2-1).
    Image image(1, 1);
    image.setPixel(0, 0, glm::vec4(0.2158605f, 0.0f, 1.0f, 1.0f));
    const auto path = (cglib_test::scratch_dir() / "grey.png").string();
    image.save(path);
    const Image back = Image::load(path);
    EXPECT_NEAR(back.pixel(0, 0).r, 0.2158605f, 1e-6f);
    EXPECT_EQ(back.pixel(0, 0).g, 0.0f);
    EXPECT_EQ(back.pixel(0, 0).b, 1.0f);
}

TEST(ImageFile, FloatFormatsKeepFloatsExactly)
{
    std::mt19937 random(42);
    std::uniform_real_distribution<float> value(-4.0f, 4.0f);
    Image image(13, 7);
    for (glm::vec4& p : image.pixels())
        p = glm::vec4(value(random), value(random), value(random), 1.0f);
    const auto dir = cglib_test::scratch_dir();
    for (const char* name : { "floats.exr", "floats.pfm" }) {
        const auto path = (dir / name).string();
        image.save(path);
        const Image back = Image::load(path);
        ASSERT_EQ(back.width(), 13) << name;
        for (size_t i = 0; i < image.pixels().size(); ++i)
            ASSERT_EQ(back.pixels()[i], image.pixels()[i]) << name << " pixel " << i;
    }
}

TEST(ImageFile, OtherFormatsRoundTrip)
{
    Image image(5, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x)
            image.setPixel(x, y, glm::vec4(x / 4.0f, y / 2.0f, 0.5f, 1.0f));
    const auto dir = cglib_test::scratch_dir();
    // TGA stores 8-bit sRGB: half a code step is at most 0.5/255 * 2.4 (the steepest slope
    // of the sRGB decode) = 0.0047 in linear. HDR's RGBE keeps 8 mantissa bits: 1/256 of 1.
    for (const auto& [name, tolerance] : { std::pair { "a.tga", 0.0048f }, { "a.hdr", 0.004f } }) {
        const auto path = (dir / name).string();
        image.save(path);
        const Image back = Image::load(path);
        ASSERT_EQ(back.width(), 5) << name;
        ASSERT_EQ(back.height(), 3) << name;
        for (size_t i = 0; i < image.pixels().size(); ++i)
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(back.pixels()[i][c], image.pixels()[i][c], tolerance) << name << " pixel " << i;
    }
}

TEST(ImageFile, JpegKeepsAFlatColour)
{
    // JPEG is lossy and subsamples chroma, so only a flat colour comes back (nearly) exactly.
    Image image(16, 16);
    for (glm::vec4& p : image.pixels())
        p = glm::vec4(0.2f, 0.4f, 0.6f, 1.0f);
    const auto path = (cglib_test::scratch_dir() / "flat.jpg").string();
    image.save(path);
    const Image back = Image::load(path);
    for (size_t i = 0; i < image.pixels().size(); ++i)
        for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(back.pixels()[i][c], image.pixels()[i][c], 0.01f) << "pixel " << i << " channel " << c;
}

TEST(ImageFile, MissingFileNamesTheFile)
{
    try {
        Image::load("/nonexistent/photo.png");
        FAIL() << "no exception";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(std::string(error.what()).find("/nonexistent/photo.png"), std::string::npos) << error.what();
    }
}

TEST(ImageFile, UnreadableFileNamesTheFile)
{
    const auto path = (cglib_test::scratch_dir() / "garbage.png").string();
    std::ofstream(path) << "this is not a PNG file";
    try {
        Image::load(path);
        FAIL() << "no exception";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    }
}

TEST(ImageFile, SaveFailureLeavesNoFile)
{
    const auto dir = cglib_test::scratch_dir();
    Image image(2, 2);
    EXPECT_THROW(image.save((dir / "no_such_folder" / "x.png").string()), std::runtime_error);
    EXPECT_THROW(Image().save((dir / "empty.png").string()), std::runtime_error);
    EXPECT_TRUE(cglib_test::files_in(dir).empty());
}

TEST(ImageFile, SaveLeavesNoTemporaryFile)
{
    const auto dir = cglib_test::scratch_dir();
    Image(3, 3).save((dir / "done.png").string());
    EXPECT_EQ(cglib_test::files_in(dir), std::vector<std::string> { "done.png" });
}
