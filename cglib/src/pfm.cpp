#include <cglib/core/pfm.h>

#include <cglib/core/atomic_file.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cglib {
namespace {

constexpr long long max_pfm_pixels = 1LL << 28;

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
    if (token.empty() || token.size() > 18 || token.find_first_not_of("0123456789") != std::string::npos)
        fail(path, std::string("PFM ") + what + " is not a positive integer: '" + token + "'");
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
    unsigned char b[4] = {p[0], p[1], p[2], p[3]};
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
    std::ifstream file(path, std::ios::binary);
    if (!file)
        fail(path, "cannot open file");
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (file.bad())
        fail(path, "read error");

    size_t pos = 0;
    const std::string magic = next_token(bytes, pos);
    int channels = 0;
    if (magic == "PF")
        channels = 3;
    else if (magic == "Pf")
        channels = 1;
    else
        fail(path, "not a PFM file (magic is '" + magic.substr(0, 8) + "', expected 'PF' or 'Pf')");

    const long long width = parse_size(path, next_token(bytes, pos), "width");
    const long long height = parse_size(path, next_token(bytes, pos), "height");
    if (width > max_pfm_pixels || height > max_pfm_pixels || width * height > max_pfm_pixels)
        fail(path, "PFM size " + std::to_string(width) + "x" + std::to_string(height) +
                       " exceeds the limit of 2^28 pixels");

    const std::string scale_token = next_token(bytes, pos);
    double scale = 0.0;
    {
        std::istringstream parse(scale_token);
        parse.imbue(std::locale::classic());
        if (!(parse >> scale) || !parse.eof())
            fail(path, "PFM scale is not a number: '" + scale_token + "'");
    }
    if (scale == 0.0 || !std::isfinite(scale))
        fail(path, "PFM scale must be finite and non-zero, got " + scale_token);
    // Exactly one white-space byte ends the header; the pixel data may begin with a byte
    // that looks like white space, so nothing more is skipped.
    if (pos >= bytes.size() || !is_space(bytes[pos]))
        fail(path, "PFM header does not end in white space");
    ++pos;

    const long long expected = width * height * channels * 4;
    const long long available = static_cast<long long>(bytes.size() - pos);
    if (available < expected)
        fail(path, "truncated PFM data: expected " + std::to_string(expected) + " bytes of pixels, found " +
                       std::to_string(available));

    const bool file_little_endian = scale < 0.0;
    const bool swap = file_little_endian != host_is_little_endian();
    Image image(static_cast<int>(width), static_cast<int>(height));
    const unsigned char* data = bytes.data() + pos;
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

void write_pfm(const Image& image, const std::string& path, PfmByteOrder byte_order)
{
    if (image.empty())
        fail(path, "cannot write an empty image");
    const bool little = byte_order == PfmByteOrder::LittleEndian;
    const bool swap = little != host_is_little_endian();

    std::string out = "PF\n" + std::to_string(image.width()) + " " + std::to_string(image.height()) + "\n" +
                      (little ? "-1.0" : "1.0") + "\n";
    out.reserve(out.size() + image.pixels().size() * 12);
    for (int y = image.height() - 1; y >= 0; --y)
        for (int x = 0; x < image.width(); ++x) {
            const glm::vec4& p = image.pixel(x, y);
            append_float(out, p.r, swap);
            append_float(out, p.g, swap);
            append_float(out, p.b, swap);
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
