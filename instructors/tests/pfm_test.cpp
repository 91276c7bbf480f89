// Portable Float Map reading and writing: round trips in both byte orders and both channel
// layouts, hand-made files checked byte by byte, and every malformed header the reader
// must reject with a message naming the file.
#include "test_support.h"

#include <cglib/core/image.h>
#include <cglib/core/pfm.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

namespace {

using cglib_test::scratch_dir;

void write_bytes(const std::filesystem::path& path, const std::string& bytes)
{
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string read_bytes(const std::filesystem::path& path)
{
    std::ifstream file(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

// The four bytes of `value` in the given byte order, assembled from its bit pattern (so the
// test does not depend on the host's byte order).
std::string float_bytes(float value, bool little_endian)
{
    std::uint32_t bits;
    std::memcpy(&bits, &value, 4);
    std::string bytes(4, '\0');
    for (int i = 0; i < 4; ++i) {
        const int shift = little_endian ? 8 * i : 8 * (3 - i);
        bytes[static_cast<size_t>(i)] = static_cast<char>((bits >> shift) & 0xffu);
    }
    return bytes;
}

float float_from_bits(std::uint32_t bits)
{
    float value;
    std::memcpy(&value, &bits, 4);
    return value;
}

// A 3x2 image whose values are all different, including awkward floats: negative, tiny
// (denormal), huge, and one whose first little-endian byte is '\n' and one whose first
// big-endian byte is ' ' (0x20), which a careless reader skips as header white space.
Image awkward_image()
{
    const float values[] = { 1.0f, -2.5f, 1e-40f, 3.0e38f, float_from_bits(0x3f80000au), float_from_bits(0x20345678u),
        0.0f, -0.0f, 0.1f, 7.0f, -1e-3f, 65504.0f, 1.5f, 2.5f, 3.5f, 4.5f, 5.5f, 6.5f };
    Image image(3, 2);
    size_t i = 0;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x, i += 3)
            image.setPixel(x, y, glm::vec4(values[i], values[i + 1], values[i + 2], 1.0f));
    return image;
}

void expect_same_bits(const Image& a, const Image& b, int channels)
{
    ASSERT_EQ(a.width(), b.width());
    ASSERT_EQ(a.height(), b.height());
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            for (int c = 0; c < channels; ++c) {
                const float u = a.pixel(x, y)[c], v = b.pixel(x, y)[c];
                EXPECT_EQ(std::memcmp(&u, &v, 4), 0)
                    << "pixel (" << x << ", " << y << ") channel " << c << ": " << u << " vs " << v;
            }
}

// Reading `bytes` as a PFM must throw std::runtime_error whose message names the file and
// contains `reason`.
void expect_rejected(const std::string& bytes, const std::string& reason)
{
    const auto path = scratch_dir() / "bad.pfm";
    write_bytes(path, bytes);
    try {
        cglib::read_pfm(path.string());
        ADD_FAILURE() << "accepted a file that should fail with '" << reason << "'";
    } catch (const std::runtime_error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find(path.string()), std::string::npos) << "message does not name the file: " << message;
        EXPECT_NE(message.find(reason), std::string::npos) << "message does not say '" << reason << "': " << message;
    }
    // Image::load takes the same path for .pfm files.
    EXPECT_THROW(Image::load(path.string()), std::runtime_error);
}

} // namespace

TEST(PFM, ColourRoundTripLittleEndian)
{
    const auto path = scratch_dir() / "little.pfm";
    cglib::write_pfm(awkward_image(), path.string(), cglib::PfmByteOrder::LittleEndian);
    EXPECT_EQ(read_bytes(path).substr(0, 12), "PF\n3 2\n-1.0\n");
    expect_same_bits(cglib::read_pfm(path.string()), awkward_image(), 3);
}

TEST(PFM, ColourRoundTripBigEndian)
{
    const auto path = scratch_dir() / "big.pfm";
    cglib::write_pfm(awkward_image(), path.string(), cglib::PfmByteOrder::BigEndian);
    EXPECT_EQ(read_bytes(path).substr(0, 11), "PF\n3 2\n1.0\n");
    expect_same_bits(cglib::read_pfm(path.string()), awkward_image(), 3);
}

TEST(PFM, GreyRoundTripInBothByteOrders)
{
    for (auto order : { cglib::PfmByteOrder::LittleEndian, cglib::PfmByteOrder::BigEndian }) {
        const auto path = scratch_dir() / "grey.pfm";
        Image grey = awkward_image();
        for (auto& p : grey.pixels())
            p = glm::vec4(p.r, p.r, p.r, 1.0f);
        cglib::write_pfm(grey, path.string(), order, cglib::PfmChannels::Grey);
        const std::string bytes = read_bytes(path);
        EXPECT_EQ(bytes.substr(0, 2), "Pf");
        EXPECT_EQ(bytes.size(), bytes.find("1.0\n") + 4 + 3 * 2 * 4) << "one float per pixel";
        expect_same_bits(cglib::read_pfm(path.string()), grey, 4);
    }
}

TEST(PFM, WrittenRowsGoBottomToTopInTheRequestedByteOrder)
{
    const auto path = scratch_dir() / "layout.pfm";
    const Image image = awkward_image();
    cglib::write_pfm(image, path.string(), cglib::PfmByteOrder::BigEndian);
    const std::string bytes = read_bytes(path);
    const std::string header = "PF\n3 2\n1.0\n";
    ASSERT_EQ(bytes.size(), header.size() + 3 * 2 * 3 * 4);
    size_t offset = header.size();
    for (int y = 1; y >= 0; --y)
        for (int x = 0; x < 3; ++x)
            for (int c = 0; c < 3; ++c, offset += 4)
                EXPECT_EQ(bytes.substr(offset, 4), float_bytes(image.pixel(x, y)[c], false))
                    << "pixel (" << x << ", " << y << ") channel " << c;
}

TEST(PFM, ReadsHandMadeColourFileInBothByteOrders)
{
    for (bool little : { true, false }) {
        // 2x2, stored bottom row first: bottom (1,2,3) (4,5,6), top (7,8,9) (10,11,12).
        std::string bytes = std::string("PF\n2 2\n") + (little ? "-1.000000" : "1") + "\n";
        for (int v = 1; v <= 12; ++v)
            bytes += float_bytes(float(v), little);
        const auto path = scratch_dir() / "hand.pfm";
        write_bytes(path, bytes);
        const Image image = cglib::read_pfm(path.string());
        ASSERT_EQ(image.width(), 2);
        ASSERT_EQ(image.height(), 2);
        EXPECT_EQ(image.pixel(0, 1), glm::vec4(1, 2, 3, 1)) << (little ? "little" : "big") << " endian";
        EXPECT_EQ(image.pixel(1, 1), glm::vec4(4, 5, 6, 1));
        EXPECT_EQ(image.pixel(0, 0), glm::vec4(7, 8, 9, 1));
        EXPECT_EQ(image.pixel(1, 0), glm::vec4(10, 11, 12, 1));
    }
}

TEST(PFM, ReadsHandMadeGreyFileIntoAllColourChannels)
{
    std::string bytes = "Pf 3 1 -2.5 ";
    for (float v : { 0.25f, -4.0f, 1e30f })
        bytes += float_bytes(v, true);
    const auto path = scratch_dir() / "grey.pfm";
    write_bytes(path, bytes);
    const Image image = cglib::read_pfm(path.string());
    ASSERT_EQ(image.width(), 3);
    ASSERT_EQ(image.height(), 1);
    EXPECT_EQ(image.pixel(0, 0), glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
    EXPECT_EQ(image.pixel(1, 0), glm::vec4(-4.0f, -4.0f, -4.0f, 1.0f));
    EXPECT_EQ(image.pixel(2, 0), glm::vec4(1e30f, 1e30f, 1e30f, 1.0f));
}

TEST(PFM, PixelDataMayBeginWithWhiteSpaceBytes)
{
    // The first float's first byte is '\n' and the second's is ' ': only the single byte
    // after the scale belongs to the header.
    std::string bytes = "Pf\n2 1\n-1\n";
    const float first = float_from_bits(0x3f80000au), second = float_from_bits(0x3f800020u);
    bytes += float_bytes(first, true) + float_bytes(second, true);
    const auto path = scratch_dir() / "space.pfm";
    write_bytes(path, bytes);
    const Image image = cglib::read_pfm(path.string());
    EXPECT_EQ(image.pixel(0, 0).r, first);
    EXPECT_EQ(image.pixel(1, 0).r, second);
}

TEST(PFM, ImageSaveAndLoadUseThePfmCode)
{
    const auto path = scratch_dir() / "via_image.PFM";
    awkward_image().save(path.string());
    expect_same_bits(Image::load(path.string()), awkward_image(), 3);
}

TEST(PFM, WritingAnEmptyImageFailsAndLeavesNoFile)
{
    const auto dir = scratch_dir();
    EXPECT_THROW(cglib::write_pfm(Image(), (dir / "empty.pfm").string()), std::runtime_error);
    EXPECT_TRUE(cglib_test::files_in(dir).empty());
}

TEST(PFM, RejectsMissingFile)
{
    const auto path = scratch_dir() / "missing.pfm";
    EXPECT_THROW(cglib::read_pfm(path.string()), std::runtime_error);
}

TEST(PFM, RejectsEmptyFile)
{
    expect_rejected("", "not a PFM file");
}
TEST(PFM, RejectsWrongMagic)
{
    expect_rejected("P6\n2 2\n255\n", "not a PFM file");
}
TEST(PFM, RejectsMagicWithoutSeparator)
{
    expect_rejected("PF2 2\n-1\n", "not a PFM file");
}
TEST(PFM, RejectsZeroWidth)
{
    expect_rejected("PF\n0 2\n-1\n", "width must be positive");
}
TEST(PFM, RejectsZeroHeight)
{
    expect_rejected("PF\n2 0\n-1\n", "height must be positive");
}
TEST(PFM, RejectsNegativeWidth)
{
    expect_rejected("PF\n-2 2\n-1\n", "width is not a positive integer");
}
TEST(PFM, RejectsNegativeHeight)
{
    expect_rejected("Pf\n2 -2\n-1\n", "height is not a positive integer");
}
TEST(PFM, RejectsNonNumericSize)
{
    expect_rejected("PF\n2x 2\n-1\n", "width is not a positive integer");
}
TEST(PFM, RejectsMissingSize)
{
    expect_rejected("PF\n2", "height is not a positive integer");
}
TEST(PFM, RejectsZeroScale)
{
    expect_rejected("PF\n1 1\n0\n" + std::string(12, 'a'), "scale must be finite and non-zero");
}
TEST(PFM, RejectsNegativeZeroScale)
{
    expect_rejected("PF\n1 1\n-0.0\n" + std::string(12, 'a'), "scale must be finite and non-zero");
}
TEST(PFM, RejectsNonNumericScale)
{
    expect_rejected("PF\n1 1\nabc\n" + std::string(12, 'a'), "scale is not a number");
}
TEST(PFM, RejectsInfiniteScale)
{
    expect_rejected("PF\n1 1\n1e999\n" + std::string(12, 'a'), "scale");
}
TEST(PFM, RejectsHeaderWithoutFinalWhiteSpace)
{
    expect_rejected("PF\n1 1\n-1", "does not end in white space");
}

TEST(PFM, RejectsSizesAboveTheLimit)
{
    // 100000 x 100000 is what makes OpenImageIO throw std::bad_alloc.
    expect_rejected("PF\n100000 100000\n-1\n", "exceeds the limit");
}

TEST(PFM, RejectsSizesWhoseProductOverflows)
{
    // 2^32 x 2^32 overflows 64-bit arithmetic after the channel and byte factors; each
    // alone also exceeds the limit.
    expect_rejected("PF\n4294967296 4294967296\n-1\n", "exceeds the limit");
    expect_rejected("PF\n268435456 268435456\n-1\n", "exceeds the limit");
    expect_rejected("Pf\n99999999999999999999999 1\n-1\n", "exceeds the limit");
}

TEST(PFM, AcceptsLeadingZerosInSizes)
{
    const auto path = scratch_dir() / "zeros.pfm";
    write_bytes(path, "Pf\n000000000000000000001 0002\n-1\n" + float_bytes(1.0f, true) + float_bytes(2.0f, true));
    const Image image = cglib::read_pfm(path.string());
    EXPECT_EQ(image.width(), 1);
    EXPECT_EQ(image.height(), 2);
    EXPECT_EQ(image.pixel(0, 0).r, 2.0f);
}

TEST(PFM, RejectsTruncatedPixelData)
{
    // 2x2 colour needs 48 bytes of pixels; 47 are there.
    expect_rejected("PF\n2 2\n-1\n" + std::string(47, '\x01'), "truncated PFM data: expected 48 bytes");
    expect_rejected("Pf\n3 3\n1\n", "truncated PFM data");
}
