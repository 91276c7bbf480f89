// Image::load and Image::save: OpenImageIO for most formats, through the module
// libcglib_image_io.so that is loaded on first use where the build makes one
// (CGLIB_IMAGE_IO_MODULE, image_io_module.h), linked in otherwise; cglib's own PFM code for
// .pfm.
//
// Sections: the module · formats read · PNG structure · Image::load · Image::save
#include <cglib/core/image.h>

#include <cglib/core/atomic_file.h>
#include <cglib/core/input_file.h>
#include <cglib/core/pfm.h>
#include <cglib/core/printable.h>
#include <cglib/core/srgb8.h>

#include "image_io_module.h"

#include <cglib/core/platform.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// Images larger than this are refused before any pixel memory is allocated.
constexpr long long max_pixels = 1LL << 28;

// =========================================================================================
// The module
// =========================================================================================

[[noreturn]] void fail(const std::string& path, const std::string& problem)
{
    throw std::runtime_error(path + ": " + problem);
}

std::string lower_extension(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(
        ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

#if CGLIB_IMAGE_IO_MODULE
// The module, loaded once. It is looked for beside the running program as installed
// (bin/ and lib/), where this build made it, and then by the dynamic linker (the library
// path, and the run path the installed package gives the programs that link cglib).
struct LoadedModule {
    const cglib::image_io_module::Functions* functions = nullptr;
    std::string problem; // why it is missing
};

LoadedModule load_module()
{
    std::vector<std::string> candidates;
    const std::string program = cglib::platform::executable_path();
    if (!program.empty())
        candidates.push_back(
            (std::filesystem::path(program).parent_path() / CGLIB_IMAGE_IO_FROM_BINDIR / CGLIB_IMAGE_IO_FILE).string());
    candidates.push_back(CGLIB_IMAGE_IO_BUILD_PATH);
    candidates.push_back(CGLIB_IMAGE_IO_FILE);
    std::string problem;
    for (const std::string& candidate : candidates) {
        // A name without a folder is the system's to look up (Windows' paths may separate
        // their folders by backslashes alone).
        const bool bare_name = !std::filesystem::path(candidate).has_parent_path();
        std::error_code error;
        if (!bare_name && !std::filesystem::exists(candidate, error))
            continue;
        std::string why;
        void* module = cglib::platform::load_library(candidate, &why);
        void* entry = module ? cglib::platform::library_symbol(module, CGLIB_IMAGE_IO_ENTRY) : nullptr;
        if (entry)
            return { reinterpret_cast<const cglib::image_io_module::Functions* (*)()>(entry)(), {} };
        if (module || !bare_name) // a file that is there but does not load says why
            problem = module ? candidate + " has no " CGLIB_IMAGE_IO_ENTRY : why;
    }
    return { nullptr, problem };
}

// The module, or an error naming the file `path` and what could not be done with it.
const cglib::image_io_module::Functions& image_io(const std::string& path, const std::string& action)
{
    static const LoadedModule module = load_module();
    if (!module.functions)
        fail(path,
            action + ": "
                + (module.problem.empty() ? "the module " CGLIB_IMAGE_IO_FILE
                                            " (OpenImageIO) is not beside the program, "
                                            "in " CGLIB_IMAGE_IO_BUILD_PATH " or on the library path"
                                          : module.problem));
    return *module.functions;
}
#else
// The build links OpenImageIO into cglib: the module's functions are there already.
const cglib::image_io_module::Functions& image_io(const std::string&, const std::string&)
{
    return *cglib_image_io_module_2();
}
#endif

// libpng, inside OpenImageIO's PNG reader, prints its error text straight to stderr and
// also hands it to OpenImageIO, whose message reaches the caller in the exception. While a
// cglib::platform::SilencedStderr lives, stderr goes nowhere, so a broken file yields one
// message, not two.
using cglib::platform::SilencedStderr;

// =========================================================================================
// Formats read
// =========================================================================================
//
// Files are handed to OpenImageIO's reader of the format their first bytes name, and only
// for the formats below, which cglib's tests cover; OpenImageIO's readers of
// other formats (Cineon, DPX, PSD, ...) never see a file. TGA has no signature: a file
// ending in .tga that no signature claims is read as TGA.

enum class Format { Png, Jpeg, OpenExr, Hdr, Tga, Pfm, Unknown };

Format format_of(const std::string& path)
{
    unsigned char head[16] = {};
    std::ifstream file(path, std::ios::binary);
    if (!file)
        fail(path, "cannot open the file");
    file.read(reinterpret_cast<char*>(head), sizeof head);
    const auto n = static_cast<std::size_t>(file.gcount());
    auto starts_with
        = [&](const char* magic, std::size_t length) { return n >= length && std::memcmp(head, magic, length) == 0; };
    if (starts_with("\x89PNG\r\n\x1a\n", 8))
        return Format::Png;
    if (starts_with("\xff\xd8\xff", 3))
        return Format::Jpeg;
    if (starts_with("v/1\x01", 4))
        return Format::OpenExr;
    if (starts_with("#?RADIANCE", 10) || starts_with("#?RGBE", 6))
        return Format::Hdr;
    if (n >= 3 && head[0] == 'P' && (head[1] == 'F' || head[1] == 'f') && std::strchr(" \t\n\r\v\f", head[2])
        && head[2])
        return Format::Pfm;
    if (lower_extension(path) == ".tga")
        return Format::Tga;
    return Format::Unknown;
}

const char* oiio_format_name(Format format)
{
    switch (format) {
    case Format::Png:
        return "png";
    case Format::Jpeg:
        return "jpeg";
    case Format::OpenExr:
        return "openexr";
    case Format::Hdr:
        return "hdr";
    default:
        return "targa";
    }
}

// =========================================================================================
// PNG structure
// =========================================================================================
//
// OpenImageIO 2.4's PNG reader leaks when the file ends early: its libpng read callback
// reports a short read with png_chunk_error(png, geterror().c_str()), and libpng's longjmp
// out of the callback skips the destructor of that temporary std::string (reported and
// fixed upstream: OpenImageIO pull request 5289, "avoid leaking error string across
// png_chunk_error longjmp"). A PNG is therefore handed over only if its chunks, from the
// signature to IEND, lie wholly inside the file: libpng then never reads past its end.
// libpng checks the rest (CRCs, IHDR's fields, the compressed data) and reports those
// errors from its own code, where a longjmp skips no C++ destructor.

std::uint32_t big_endian_u32(const unsigned char* p)
{
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
}

std::string chunk_type_text(const unsigned char* type)
{
    std::string text;
    for (int i = 0; i < 4; ++i)
        text += std::isalpha(type[i]) ? static_cast<char>(type[i]) : '?';
    return text;
}

/// Why the PNG file `path` of `size` bytes is cut or malformed in its chunk structure, or "".
std::string png_structure_problem(const std::string& path, std::uint64_t size)
{
    std::ifstream file(path, std::ios::binary);
    if (!file)
        return "cannot open the file";
    constexpr std::uint64_t max_chunk_length = 0x7fffffff; // PNG's own limit
    std::uint64_t offset = 8; // after the signature
    for (bool first = true;; first = false) {
        if (offset == size)
            return "truncated PNG: the file ends after " + std::to_string(size) + " bytes without an IEND chunk";
        if (size - offset < 12)
            return "truncated PNG: the file ends after " + std::to_string(size)
                + " bytes, inside the chunk header at byte " + std::to_string(offset);
        unsigned char header[8];
        file.seekg(static_cast<std::streamoff>(offset));
        file.read(reinterpret_cast<char*>(header), 8);
        if (!file)
            return "read error at byte " + std::to_string(offset);
        const std::uint64_t length = big_endian_u32(header);
        const std::string type = chunk_type_text(header + 4);
        if (type.find('?') != std::string::npos)
            return "malformed PNG: the chunk at byte " + std::to_string(offset) + " has no valid type";
        if (length > max_chunk_length)
            return "malformed PNG: chunk " + type + " at byte " + std::to_string(offset) + " declares "
                + std::to_string(length) + " bytes, more than PNG allows";
        if (length > size - offset - 12)
            return "truncated PNG: chunk " + type + " at byte " + std::to_string(offset) + " needs "
                + std::to_string(12 + length) + " bytes, the file ends after " + std::to_string(size);
        if (first) {
            if (type != "IHDR" || length != 13)
                return "malformed PNG: the first chunk is " + type + " of " + std::to_string(length)
                    + " bytes, not IHDR of 13";
            unsigned char size_bytes[8];
            if (!file.read(reinterpret_cast<char*>(size_bytes), 8))
                return "read error at byte " + std::to_string(offset + 8);
            const std::uint32_t width = big_endian_u32(size_bytes), height = big_endian_u32(size_bytes + 4);
            if (width == 0 || height == 0 || width > max_chunk_length || height > max_chunk_length)
                return "malformed PNG: IHDR gives the size " + std::to_string(width) + "x" + std::to_string(height);
        }
        if (type == "IEND")
            return "";
        offset += 12 + length;
    }
}

// =========================================================================================
// Image::load
// =========================================================================================

// The module asks this with an image's size before it sets memory aside for the pixels:
// OpenImageIO's buffer of floats and the Image live at the same time.
std::string size_problem(long long width, long long height, long long channels)
{
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    const auto pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
    const std::uint64_t bytes_per_pixel = static_cast<std::uint64_t>(channels) * sizeof(float) + sizeof(glm::vec4);
    const std::uint64_t bytes = pixels > UINT64_MAX / bytes_per_pixel ? UINT64_MAX : pixels * bytes_per_pixel;
    if (std::string problem
        = cglib::image_memory_problem("this " + size + " image of " + std::to_string(channels) + " channels", bytes);
        !problem.empty())
        return problem;
    if (static_cast<long long>(pixels) > max_pixels)
        return "image of " + size + " pixels exceeds the limit of 2^28 pixels";
    return "";
}

} // namespace

Image Image::load(const std::string& path)
{
    cglib::require_regular_file(path); // before it is opened: a named pipe would block
    const Format format = lower_extension(path) == ".pfm" ? Format::Pfm : format_of(path);
    if (format == Format::Pfm)
        return cglib::read_pfm(path);
    if (format == Format::Unknown)
        fail(path,
            "not an image file cglib reads: its first bytes are those of no PNG, JPEG, OpenEXR, Radiance HDR "
            "or PFM file, and its name does not end in .tga");
    if (format == Format::Png)
        if (const std::string problem = png_structure_problem(path, cglib::regular_file_size(path)); !problem.empty())
            fail(path, problem);

    const cglib::image_io_module::Functions& io = image_io(path, "cannot read image");
    cglib::image_io_module::Pixels spec;
    {
        const SilencedStderr silenced;
        // OpenImageIO's and libpng's messages may quote what the file holds. The whole
        // message is longer than a quoted name, so it is cut later.
        if (const std::string problem = io.read(path, oiio_format_name(format), &size_problem, spec); !problem.empty())
            fail(path, cglib::printable(problem, 4 * cglib::max_printable_length));
    }
    const std::vector<float>& data = spec.data;

    const int channels = spec.channels;
    const bool srgb = spec.integer_format;
    const int alpha
        = spec.alpha_channel >= 0 ? spec.alpha_channel : (channels == 2 || channels >= 4 ? channels - 1 : -1);
    Image image(spec.width, spec.height);
    for (size_t i = 0; i < image.m_pixels.size(); ++i) {
        const float* p = data.data() + i * channels;
        auto colour = [&](int c) { return srgb ? cglib::srgb_to_linear(p[c]) : p[c]; };
        glm::vec4 value;
        if (channels < 3) {
            const float grey = colour(0);
            value = glm::vec4(grey, grey, grey, 1.0f);
        } else {
            value = glm::vec4(colour(0), colour(1), colour(2), 1.0f);
        }
        if (alpha >= 0)
            value.a = p[alpha];
        image.m_pixels[i] = value;
    }
    return image;
}

// =========================================================================================
// Image::save
// =========================================================================================

void Image::save(const std::string& path) const
{
    if (empty())
        fail(path, "cannot write an empty image");
    const std::string ext = lower_extension(path);
    if (ext == ".pfm") {
        cglib::write_pfm(*this, path);
        return;
    }

    const cglib::image_io_module::Functions& io = image_io(path, "cannot write image");
    if (const std::string problem = io.check_writable(path); !problem.empty())
        fail(path, problem);
    // 8-bit formats hold sRGB; JPEG and HDR have no alpha channel.
    const bool eight_bit = ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tga" || ext == ".bmp";
    const bool has_alpha = !(ext == ".jpg" || ext == ".jpeg" || ext == ".hdr" || ext == ".bmp");
    const int channels = has_alpha ? 4 : 3;

    std::vector<unsigned char> bytes;
    std::vector<float> floats;
    if (eight_bit) {
        bytes.resize(m_pixels.size() * channels);
        for (size_t i = 0; i < m_pixels.size(); ++i)
            for (int c = 0; c < channels; ++c)
                bytes[i * channels + c]
                    = c < 3 ? cglib::linear_to_srgb8(m_pixels[i][c]) : cglib::unit_to_8bit(m_pixels[i][c]);
    } else {
        floats.resize(m_pixels.size() * channels);
        for (size_t i = 0; i < m_pixels.size(); ++i)
            for (int c = 0; c < channels; ++c)
                floats[i * channels + c] = m_pixels[i][c];
    }

    cglib::write_atomically(path, [&](const std::string& temporary) {
        const void* pixels
            = eight_bit ? static_cast<const void*>(bytes.data()) : static_cast<const void*>(floats.data());
        if (const std::string problem
            = io.write(path, temporary, m_width, m_height, channels, has_alpha, eight_bit, pixels);
            !problem.empty())
            fail(path, problem);
    });
}
