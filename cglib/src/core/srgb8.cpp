#include <cglib/core/srgb8.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace cglib {
namespace {

double srgb_to_linear(double c)
{
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// thresholds[b - 1] is the linear value where the nearest code changes from b - 1 to b:
// the sRGB curve is increasing, so rounding to the nearest code is a search in this
// table, exact and without a pow() per pixel. A half code rounds up, as std::lround does;
// the boundary sits a ten-thousandth of a code low so that a value meant as exactly
// b - 0.5 codes, off by float rounding on its way to linear light, still rounds up.
constexpr double half_code_tolerance = 1e-4;

const std::array<float, 255>& code_thresholds()
{
    static const std::array<float, 255> thresholds = [] {
        std::array<float, 255> t {};
        for (int b = 1; b <= 255; ++b)
            t[static_cast<size_t>(b - 1)] = static_cast<float>(srgb_to_linear((b - 0.5 - half_code_tolerance) / 255.0));
        return t;
    }();
    return thresholds;
}

const std::array<float, 256>& code_values()
{
    static const std::array<float, 256> values = [] {
        std::array<float, 256> v {};
        for (int b = 0; b < 256; ++b)
            v[static_cast<size_t>(b)] = static_cast<float>(srgb_to_linear(b / 255.0));
        return v;
    }();
    return values;
}

// The search above, started near its answer: the code of the smallest float whose bits
// share their top 16 (sign, exponent and 7 bits of mantissa) with the value. Such a group
// of floats spans less than one code, so at most a step or two remain; the result is
// exactly the search's.
constexpr int bucket_shift = 16;
constexpr std::uint32_t one_bits = 0x3f800000u; // 1.0f

const std::vector<std::uint8_t>& bucket_codes()
{
    static const std::vector<std::uint8_t> codes = [] {
        const auto& t = code_thresholds();
        std::vector<std::uint8_t> c((one_bits >> bucket_shift) + 1);
        for (std::uint32_t bucket = 0; bucket < c.size(); ++bucket) {
            float lowest = 0.0f;
            const std::uint32_t bits = bucket << bucket_shift;
            std::memcpy(&lowest, &bits, sizeof lowest);
            c[bucket] = static_cast<std::uint8_t>(std::upper_bound(t.begin(), t.end(), lowest) - t.begin());
        }
        return c;
    }();
    return codes;
}

// The encoding with both tables at hand: an image's conversion looks them up once, not
// (through the guards of their static initialisation) twice per channel.
struct Encoder {
    const std::array<float, 255>& thresholds = code_thresholds();
    const std::uint8_t* buckets = bucket_codes().data();

    std::uint8_t operator()(float value) const
    {
        if (!(value > 0.0f)) // also NaN
            return 0;
        if (value >= 1.0f)
            return 255;
        std::uint32_t bits = 0;
        std::memcpy(&bits, &value, sizeof bits);
        unsigned code = buckets[bits >> bucket_shift];
        while (code < thresholds.size() && thresholds[code] <= value)
            ++code;
        return static_cast<std::uint8_t>(code);
    }
};

} // namespace

std::uint8_t linear_to_srgb8(float value)
{
    return Encoder()(value);
}

float srgb_to_linear(double value)
{
    const double c = std::clamp(value, 0.0, 1.0);
    return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

float srgb8_to_linear(std::uint8_t code)
{
    return code_values()[code];
}

std::uint8_t unit_to_8bit(float value)
{
    if (!(value > 0.0f))
        return 0;
    return static_cast<std::uint8_t>(std::lround(std::min(value, 1.0f) * 255.0f));
}

void to_srgb8_rows(const Image& image, int first_row, int end_row, Srgb8Image& out)
{
    if (out.width != image.width() || out.height != image.height()) {
        out.width = image.width();
        out.height = image.height();
        out.rgba.assign(static_cast<size_t>(out.width) * out.height * 4, 0);
    }
    first_row = std::clamp(first_row, 0, image.height());
    end_row = std::clamp(end_row, first_row, image.height());
    const size_t begin = static_cast<size_t>(first_row) * image.width();
    const size_t end = static_cast<size_t>(end_row) * image.width();
    const Encoder encode;
    for (size_t i = begin; i < end; ++i) {
        const glm::vec4& p = image.pixels()[i];
        std::uint8_t* o = &out.rgba[i * 4];
        o[0] = encode(p.r);
        o[1] = encode(p.g);
        o[2] = encode(p.b);
        o[3] = p.a == 1.0f ? 255 : unit_to_8bit(p.a); // opaque, as nearly every picture is
    }
}

Srgb8Image to_srgb8(const Image& image)
{
    Srgb8Image out;
    to_srgb8_rows(image, 0, image.height(), out);
    return out;
}

Image from_srgb8(const Srgb8Image& image)
{
    if (image.width < 0 || image.height < 0
        || image.rgba.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4)
        throw std::invalid_argument("from_srgb8: " + std::to_string(image.rgba.size()) + " bytes do not hold "
            + std::to_string(image.width) + "x" + std::to_string(image.height) + " RGBA pixels");
    Image result(image.width, image.height);
    for (size_t i = 0; i < result.pixels().size(); ++i) {
        const std::uint8_t* p = &image.rgba[i * 4];
        result.pixels()[i]
            = glm::vec4(srgb8_to_linear(p[0]), srgb8_to_linear(p[1]), srgb8_to_linear(p[2]), p[3] / 255.0f);
    }
    return result;
}

} // namespace cglib
