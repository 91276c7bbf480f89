// printable: text from a file, escaped and cut for a message (see printable.h).
#include <cglib/core/printable.h>

#include <cstdint>
#include <cstdio>

namespace cglib {
namespace {

/// The length of the valid UTF-8 sequence that `text` starts with, and its code point in
/// `code`; 0 if `text` does not start with one (a stray continuation byte, a sequence cut
/// short, an overlong form, a surrogate or a code point beyond U+10FFFF).
std::size_t utf8_sequence(std::string_view text, std::uint32_t& code)
{
    const auto lead = static_cast<unsigned char>(text[0]);
    std::size_t length = 0;
    std::uint32_t lowest = 0;
    if (lead < 0x80) {
        code = lead;
        return 1;
    }
    if (lead >= 0xc2 && lead <= 0xdf) {
        length = 2;
        code = lead & 0x1fu;
        lowest = 0x80;
    } else if (lead >= 0xe0 && lead <= 0xef) {
        length = 3;
        code = lead & 0x0fu;
        lowest = 0x800;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
        length = 4;
        code = lead & 0x07u;
        lowest = 0x10000;
    } else {
        return 0;
    }
    if (text.size() < length)
        return 0;
    for (std::size_t i = 1; i < length; ++i) {
        const auto next = static_cast<unsigned char>(text[i]);
        if ((next & 0xc0u) != 0x80u)
            return 0;
        code = (code << 6) | (next & 0x3fu);
    }
    if (code < lowest || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff))
        return 0;
    return length;
}

/// Characters a terminal obeys instead of showing, and those that reorder or break the line.
bool is_control(std::uint32_t code)
{
    return code < 0x20 || code == 0x7f || (code >= 0x80 && code <= 0x9f) || code == 0x2028 || code == 0x2029
        || (code >= 0x202a && code <= 0x202e) || (code >= 0x2066 && code <= 0x2069);
}

std::string hex_escape(const char* pattern, std::uint32_t value)
{
    char text[8];
    std::snprintf(text, sizeof text, pattern, static_cast<unsigned>(value));
    return text;
}

} // namespace

std::string printable(std::string_view text, std::size_t max_length)
{
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        std::uint32_t code = 0;
        std::size_t length = utf8_sequence(text.substr(i), code);
        std::string piece;
        if (length == 0) {
            length = 1;
            piece = hex_escape("\\x%02x", static_cast<unsigned char>(text[i]));
        } else if (code == '\\') {
            piece = "\\\\";
        } else if (code == '\n') {
            piece = "\\n";
        } else if (code == '\r') {
            piece = "\\r";
        } else if (code == '\t') {
            piece = "\\t";
        } else if (code == 0) {
            piece = "\\0";
        } else if (is_control(code)) {
            piece = hex_escape(code < 0x80 ? "\\x%02x" : "\\u%04x", code);
        } else {
            piece = std::string(text.substr(i, length));
        }
        if (out.size() + piece.size() > max_length)
            return out + "... (cut, " + std::to_string(text.size()) + " bytes in all)";
        out += piece;
        i += length;
    }
    return out;
}

} // namespace cglib
