#include <cglib/core/pfm.h>

#include <cglib/core/atomic_file.h>
#include <cglib/core/input_file.h>
#include <cglib/core/printable.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cglib {
namespace {

constexpr long long max_pfm_pixels = 1LL << 28;
// Magic, two sizes and a scale with generous room; a longer header is malformed anyway.
constexpr size_t max_header_bytes = 256;

[[noreturn]] void fail(const std::string& path, const std::string& problem)
{
    throw std::runtime_error(path + ": " + problem);
}

bool is_space(unsigned char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Reads one white-space separated header token starting at `pos`, skipping white space before.
std::string next_token(const std::vector<unsigned char>& bytes, size_t& pos)
{
    while (pos < bytes.size() && is_space(bytes[pos]))
        ++pos;
    std::string token;
    while (pos < bytes.size() && !is_space(bytes[pos]) && token.size() < 64)
        token.push_back(static_cast<char>(bytes[pos++]));
    return token;
}

long long parse_size(const std::string& path, const std::string& token, const char* what)
{
    if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos)
        fail(path, std::string("PFM ") + what + " is not a positive integer: '" + printable(token) + "'");
    // More digits than 2^28 has cannot be a size within the limit (and would overflow stoll).
    if (token.find_first_not_of('0') != std::string::npos && token.size() - token.find_first_not_of('0') > 9)
        fail(path, std::string("PFM ") + what + " " + token + " exceeds the limit of 2^28 pixels");
    const long long value = std::stoll(token);
    if (value <= 0)
        fail(path, std::string("PFM ") + what + " must be positive, got " + token);
    return value;
}

bool host_is_little_endian()
{
    const std::uint32_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
}

float read_float(const unsigned char* p, bool swap)
{
    unsigned char b[4] = { p[0], p[1], p[2], p[3] };
    if (swap) {
        std::swap(b[0], b[3]);
        std::swap(b[1], b[2]);
    }
    float value;
    std::memcpy(&value, b, 4);
    return value;
}

void append_float(std::string& out, float value, bool swap)
{
    unsigned char b[4];
    std::memcpy(b, &value, 4);
    if (swap) {
        std::swap(b[0], b[3]);
        std::swap(b[1], b[2]);
    }
    out.append(reinterpret_cast<const char*>(b), 4);
}

} // namespace

Image read_pfm(const std::string& path)
{
    require_regular_file(path); // before it is opened: a named pipe would block
    std::ifstream file(path, std::ios::binary);
    if (!file)
        fail(path, "cannot open file");
    // The header is read first and checked against the file's size, so a lying header can
    // neither make the reader allocate more than the file holds nor read past its end.
    std::vector<unsigned char> header(max_header_bytes);
    file.read(reinterpret_cast<char*>(header.data()), static_cast<std::streamsize>(header.size()));
    if (file.bad())
        fail(path, "read error");
    header.resize(static_cast<size_t>(file.gcount()));

    size_t pos = 0;
    const std::string magic = next_token(header, pos);
    int channels = 0;
    if (magic == "PF")
        channels = 3;
    else if (magic == "Pf")
        channels = 1;
    else
        fail(path, "not a PFM file (magic is '" + printable(magic.substr(0, 8)) + "', expected 'PF' or 'Pf')");

    const long long width = parse_size(path, next_token(header, pos), "width");
    const long long height = parse_size(path, next_token(header, pos), "height");
    if (width > max_pfm_pixels || height > max_pfm_pixels || width * height > max_pfm_pixels)
        fail(path,
            "PFM size " + std::to_string(width) + "x" + std::to_string(height) + " exceeds the limit of 2^28 pixels");

    const std::string scale_token = next_token(header, pos);
    double scale = 0.0;
    {
        std::istringstream parse(scale_token);
        parse.imbue(std::locale::classic());
        if (!(parse >> scale) || !parse.eof())
            fail(path, "PFM scale is not a number: '" + printable(scale_token) + "'");
    }
    if (scale == 0.0 || !std::isfinite(scale))
        fail(path, "PFM scale must be finite and non-zero, got " + printable(scale_token));
    // Exactly one white-space byte ends the header; the pixel data may begin with a byte
    // that looks like white space, so nothing more is skipped.
    if (pos >= header.size() || !is_space(header[pos]))
        fail(path, "PFM header does not end in white space");
    ++pos;

    const long long expected = width * height * channels * 4;
    file.clear();
    file.seekg(0, std::ios::end);
    const long long file_size = static_cast<long long>(file.tellg());
    const long long available = file_size - static_cast<long long>(pos);
    if (file_size < 0 || available < expected)
        fail(path,
            "truncated PFM data: expected " + std::to_string(expected) + " bytes of pixels, found "
                + std::to_string(std::max(available, 0LL)));
    // The file's bytes and the image live at the same time.
    const auto memory
        = static_cast<std::uint64_t>(expected) + static_cast<std::uint64_t>(width * height) * sizeof(glm::vec4);
    if (const std::string problem
        = image_memory_problem("this " + std::to_string(width) + "x" + std::to_string(height) + " PFM image", memory);
        !problem.empty())
        fail(path, problem);
    std::vector<unsigned char> bytes(static_cast<size_t>(expected));
    file.seekg(static_cast<std::streamoff>(pos));
    file.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(expected));
    if (!file)
        fail(path, "read error in PFM pixel data");

    const bool file_little_endian = scale < 0.0;
    const bool swap = file_little_endian != host_is_little_endian();
    Image image(static_cast<int>(width), static_cast<int>(height));
    const unsigned char* data = bytes.data();
    for (long long row = 0; row < height; ++row) {
        const int y = static_cast<int>(height - 1 - row); // stored bottom to top
        for (long long x = 0; x < width; ++x) {
            const unsigned char* p = data + ((row * width + x) * channels) * 4;
            glm::vec4& out = image.pixel(static_cast<int>(x), y);
            if (channels == 3)
                out = glm::vec4(read_float(p, swap), read_float(p + 4, swap), read_float(p + 8, swap), 1.0f);
            else {
                const float v = read_float(p, swap);
                out = glm::vec4(v, v, v, 1.0f);
            }
        }
    }
    return image;
}

void write_pfm(const Image& image, const std::string& path, PfmByteOrder byte_order, PfmChannels channels)
{
    if (image.empty())
        fail(path, "cannot write an empty image");
    const bool little = byte_order == PfmByteOrder::LittleEndian;
    const bool swap = little != host_is_little_endian();
    const bool grey = channels == PfmChannels::Grey;

    std::string out = std::string(grey ? "Pf" : "PF") + "\n" + std::to_string(image.width()) + " "
        + std::to_string(image.height()) + "\n" + (little ? "-1.0" : "1.0") + "\n";
    out.reserve(out.size() + image.pixels().size() * (grey ? 4 : 12));
    for (int y = image.height() - 1; y >= 0; --y)
        for (int x = 0; x < image.width(); ++x) {
            const glm::vec4& p = image.pixel(x, y);
            append_float(out, p.r, swap);
            if (!grey) {
                append_float(out, p.g, swap);
                append_float(out, p.b, swap);
            }
        }

    write_atomically(path, [&](const std::string& temporary) {
        std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
        if (!file)
            fail(path, "cannot create file");
        file.write(out.data(), static_cast<std::streamsize>(out.size()));
        file.close();
        if (!file)
            fail(path, "write error");
    });
}

} // namespace cglib
