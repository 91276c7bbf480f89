// Image::load on broken input: files cut at every length, empty files, damaged data, headers
// that claim more than the file holds or the memory allows, formats cglib does not read.
// Each must end in a clean std::runtime_error that names the file, or in a valid image;
// under AddressSanitizer none may leave a report.
//
// Sections: helpers · truncated and empty files · sizes and memory · formats
#include "test_support.h"

#include <cglib/core/image.h>
#include <cglib/core/input_file.h>
#include <cglib/core/pfm.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

using cglib_test::ScopedEnvironment;

using cglib_test::scratch_dir;

// =========================================================================================
// Helpers
// =========================================================================================

std::string read_bytes(const std::filesystem::path& path)
{
    std::ifstream file(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

std::string write_bytes(const std::filesystem::path& path, const std::string& bytes)
{
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path.string();
}

/// A `w x h` image of seeded noise (noise does not compress, so the data spans many bytes).
Image noise_image(int w, int h)
{
    std::mt19937 random(7);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    Image image(w, h);
    for (glm::vec4& p : image.pixels())
        p = glm::vec4(value(random), value(random), value(random), 1.0f);
    return image;
}

/// The message of the std::runtime_error that loading `path` throws, or "" if it loads;
/// a loaded image must have the size `w x h`.
std::string load_error(const std::string& path, int w, int h)
{
    try {
        const Image image = Image::load(path);
        EXPECT_EQ(image.width(), w) << path << " loaded with a wrong size";
        EXPECT_EQ(image.height(), h) << path << " loaded with a wrong size";
        return "";
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << "the message does not start with the path: " << message;
        return message.empty() ? "(empty message)" : message;
    }
}

/// Lengths to cut a file of `size` bytes at: every length in the first `head` bytes and the
/// last `tail`, and `spread` more spread over the rest.
std::set<std::size_t> cut_lengths(std::size_t size, std::size_t head = 64, std::size_t tail = 16, int spread = 60)
{
    std::set<std::size_t> lengths;
    for (std::size_t n = 0; n < std::min(size, head); ++n)
        lengths.insert(n);
    for (std::size_t n = size > tail ? size - tail : 0; n < size; ++n)
        lengths.insert(n);
    for (int i = 1; i < spread; ++i)
        lengths.insert(size * static_cast<std::size_t>(i) / static_cast<std::size_t>(spread));
    lengths.erase(size);
    return lengths;
}

std::string big_endian(std::uint32_t v)
{
    return { static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v) };
}

/// CRC-32 of PNG (ISO 3309), bit by bit.
std::uint32_t crc32(const std::string& bytes)
{
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char byte : bytes) {
        crc ^= byte;
        for (int k = 0; k < 8; ++k)
            crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xffffffffu;
}

std::string png_chunk(const std::string& type, const std::string& data)
{
    return big_endian(static_cast<std::uint32_t>(data.size())) + type + data + big_endian(crc32(type + data));
}

/// A PNG whose IHDR says `w x h` RGBA at 8 bits, with a token IDAT: complete in its chunk
/// structure, so only the size can stop a reader before the pixel data.
std::string png_claiming(std::uint32_t w, std::uint32_t h)
{
    return std::string("\x89PNG\r\n\x1a\n", 8)
        + png_chunk("IHDR", big_endian(w) + big_endian(h) + std::string("\x08\x06\0\0\0", 5))
        + png_chunk("IDAT", std::string("\x78\x9c\x03\0", 4)) + png_chunk("IEND", "");
}

} // namespace

// =========================================================================================
// Truncated and empty files
// =========================================================================================

TEST(ImageInput, PngCutAtAnyLengthGivesACleanError)
{
    // The shipped photo (its chunks include iCCP and many IDATs) and a small noise image.
    const auto dir = scratch_dir();
    const std::string small = (dir / "small.png").string();
    noise_image(40, 30).save(small);
    for (const auto& [source, w, h] :
        { std::tuple<std::string, int, int> { CGLIB_ASSETS_DIR "/astronaut.png", 512, 512 }, { small, 40, 30 } }) {
        const std::string whole = read_bytes(source);
        ASSERT_GT(whole.size(), 1000u) << source;
        for (std::size_t n : cut_lengths(whole.size())) {
            const std::string path = write_bytes(dir / "cut.png", whole.substr(0, n));
            const std::string message = load_error(path, w, h);
            EXPECT_NE(message, "") << source << " cut to " << n << " bytes loaded";
            if (n >= 8) {
                EXPECT_NE(message.find("truncated PNG"), std::string::npos)
                    << source << " cut to " << n << ": " << message;
            }
        }
        EXPECT_EQ(load_error(write_bytes(dir / "whole.png", whole), w, h), "") << source;
    }
}

TEST(ImageInput, PngWithDamagedDataGivesACleanErrorOrAnImage)
{
    // Whole chunks with wrong bytes inside: libpng's own checks (CRC, zlib) must report them.
    const auto dir = scratch_dir();
    noise_image(40, 30).save((dir / "small.png").string());
    const std::string whole = read_bytes(dir / "small.png");
    int errors = 0;
    for (std::size_t at = 8; at < whole.size(); at += 211) {
        std::string damaged = whole;
        damaged[at] = static_cast<char>(damaged[at] ^ 0x5a);
        if (load_error(write_bytes(dir / "damaged.png", damaged), 40, 30) != "")
            ++errors;
    }
    // Critical chunks carry a CRC that libpng checks: damage there is always caught (an
    // ancillary chunk with a bad CRC is only skipped with a warning).
    EXPECT_GT(errors, 0);
}

TEST(ImageInput, EmptyFileOfEveryFormatGivesACleanError)
{
    for (const char* name : { "empty.png", "empty.jpg", "empty.exr", "empty.hdr", "empty.tga", "empty.pfm", "empty.bmp",
             "empty.cin", "empty" }) {
        SCOPED_TRACE(name);
        EXPECT_NE(load_error(write_bytes(scratch_dir() / name, ""), 0, 0), "");
    }
}

TEST(ImageInput, OtherFormatsCutAtAnyLengthGiveACleanErrorOrAnImage)
{
    // JPEG readers fill a cut image with grey and only warn, so a cut JPEG may load.
    const auto dir = scratch_dir();
    const Image image = noise_image(40, 30);
    for (const char* name : { "small.jpg", "small.exr", "small.hdr", "small.tga", "small.pfm" }) {
        SCOPED_TRACE(name);
        image.save((dir / name).string());
        const std::string whole = read_bytes(dir / name);
        // Fewer lengths than for PNG: each of these cuts reaches the format's reader.
        for (std::size_t n : cut_lengths(whole.size(), 8, 2, 8))
            load_error(write_bytes(dir / name, whole.substr(0, n)), 40, 30);
        EXPECT_EQ(load_error(write_bytes(dir / name, whole), 40, 30), "");
    }
}

// =========================================================================================
// Sizes and memory
// =========================================================================================

TEST(ImageInput, PngHeaderOfAHugeImageIsRefusedBeforeDecoding)
{
    // 30000 x 30000 RGBA: OpenImageIO's floats and the Image need 32 bytes a pixel, 26.8 GiB.
    const std::string path = write_bytes(scratch_dir() / "huge.png", png_claiming(30000, 30000));
    const std::uint64_t needed = std::uint64_t(30000) * 30000 * 32;
    const std::string expected = needed > cglib::physical_memory_bytes()
        ? "decoding this 30000x30000 image of 4 channels needs 26.8 GiB, more than the"
        : "image of 30000x30000 pixels exceeds the limit of 2^28 pixels";
    const std::string message = load_error(path, 0, 0);
    EXPECT_NE(message.find(expected), std::string::npos) << message;
}

TEST(ImageInput, PngAboveTheImageMemoryLimitIsRefused)
{
    const std::string path = (scratch_dir() / "noise.png").string();
    noise_image(256, 256).save(path);
    // 256 x 256 pixels of 4 channels: 65536 x 32 bytes = 2 MiB.
    {
        const ScopedEnvironment limit("CGLIB_MAX_IMAGE_BYTES", "2047K");
        EXPECT_EQ(load_error(path, 256, 256),
            path
                + ": decoding this 256x256 image of 4 channels needs 2.0 MiB, more than the 2.0 MiB that "
                  "CGLIB_MAX_IMAGE_BYTES allows");
    }
    const ScopedEnvironment limit("CGLIB_MAX_IMAGE_BYTES", "2M");
    EXPECT_EQ(load_error(path, 256, 256), "");
}

TEST(ImageInput, PfmHeaderClaimingMoreThanTheFileHoldsIsRefused)
{
    // 16384 x 16384 colour pixels would be 3 GiB of data, and 4 GiB as an Image.
    const std::string path
        = write_bytes(scratch_dir() / "claims.pfm", "PF\n16384 16384\n-1\n" + std::string(4000, '\0'));
    EXPECT_NE(load_error(path, 0, 0).find("truncated PFM data: expected 3221225472 bytes of pixels, found 4000"),
        std::string::npos);
}

TEST(ImageInput, PfmAboveTheImageMemoryLimitIsRefused)
{
    // 256 x 256 colour pixels: 768 KiB in the file and 1 MiB as an Image.
    const std::string path = (scratch_dir() / "noise.pfm").string();
    noise_image(256, 256).save(path);
    {
        const ScopedEnvironment limit("CGLIB_MAX_IMAGE_BYTES", "1791K");
        EXPECT_EQ(load_error(path, 256, 256),
            path
                + ": decoding this 256x256 PFM image needs 1.8 MiB, more than the "
                  "1.7 MiB that CGLIB_MAX_IMAGE_BYTES allows");
    }
    const ScopedEnvironment limit("CGLIB_MAX_IMAGE_BYTES", "1792K");
    EXPECT_EQ(load_error(path, 256, 256), "");
}

// =========================================================================================
// Formats
// =========================================================================================

TEST(ImageInput, TheFirstBytesChooseTheReader)
{
    // A PNG named .jpg is read as PNG, a PFM named .png as PFM.
    const auto dir = scratch_dir();
    const Image image = noise_image(5, 4);
    image.save((dir / "a.png").string());
    image.save((dir / "a.pfm").string());
    EXPECT_EQ(load_error(write_bytes(dir / "png.jpg", read_bytes(dir / "a.png")), 5, 4), "");
    EXPECT_EQ(load_error(write_bytes(dir / "pfm.png", read_bytes(dir / "a.pfm")), 5, 4), "");
}

TEST(ImageInput, FormatsOutsideTheVettedOnesAreRefused)
{
    // OpenImageIO writes BMP and TIFF, but cglib reads only the formats it checks.
    const auto dir = scratch_dir();
    for (const char* name : { "a.bmp", "a.tif" }) {
        SCOPED_TRACE(name);
        const std::string path = (dir / name).string();
        noise_image(5, 4).save(path);
        EXPECT_NE(load_error(path, 5, 4).find("not an image file cglib reads"), std::string::npos);
    }
    EXPECT_NE(load_error(write_bytes(dir / "text.png", "not an image"), 0, 0).find("not an image file cglib reads"),
        std::string::npos);
}
