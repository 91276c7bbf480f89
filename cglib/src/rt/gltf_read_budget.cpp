// The glTF loader's reading within its budget: the file itself, checked before it is opened,
// and the external buffers its JSON declares, found and summed before tinygltf reads any.
#include "gltf_loader.h"

#include <cglib/core/input_file.h>
#include <cglib/core/printable.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cglib::gltf {

// =========================================================================================
// Reading the file
// =========================================================================================

namespace {

/// The sentence that ends every refusal for the budget: what the limit is and how to lift it.
std::string over_the_limit(const ReadBudget& budget)
{
    return "more than the limit of " + describe_bytes(budget.max_bytes) + " (" + std::to_string(budget.max_bytes)
        + " bytes) of what a scene may make cglib read; raise it with SceneLoadOptions::max_bytes or the "
          "environment variable CGLIB_MAX_SCENE_BYTES";
}

} // namespace

/// The whole file, after checking, without opening it, that it is a regular file (a named
/// pipe would block the read, a device never end) whose size fits in the budget.
std::vector<unsigned char> read_file(const std::string& path, ReadBudget& budget)
{
    if (const std::string problem = regular_file_problem(path); !problem.empty())
        fail(problem);
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error)
        fail("cannot read the file: " + error.message());
    // tinygltf takes sizes as unsigned int, and a GLB header cannot describe more.
    if (size > UINT_MAX)
        fail("the file is larger than 4 GiB, the limit of glTF");
    if (size > budget.max_bytes - budget.bytes_read)
        fail("the file is " + describe_bytes(size) + ", " + over_the_limit(budget));
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail("cannot open the file");
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
        fail("cannot read the file");
    // A file that grew after its size was taken is read no further than that size.
    budget.bytes_read += size;
    return bytes;
}

/// The deepest nesting of JSON arrays and objects in [begin, end), strings skipped. The
/// JSON parser and tinygltf recurse once per level, so a file of a few megabytes of
/// brackets would overflow the stack; `load_scene` refuses such files first.
std::size_t json_nesting_depth(const unsigned char* begin, const unsigned char* end)
{
    std::size_t depth = 0, deepest = 0;
    bool in_string = false;
    for (const unsigned char* p = begin; p < end; ++p) {
        if (in_string) {
            if (*p == '\\')
                ++p; // skip the escaped character
            else if (*p == '"')
                in_string = false;
        } else if (*p == '"') {
            in_string = true;
        } else if (*p == '[' || *p == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((*p == ']' || *p == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

/// The JSON part of a file: all of a .gltf, the first chunk of a .glb (if its header is
/// sane; otherwise tinygltf reports the broken header).
std::pair<const unsigned char*, const unsigned char*> json_part(const std::vector<unsigned char>& bytes, bool binary)
{
    const unsigned char* begin = bytes.data();
    const unsigned char* end = bytes.data() + bytes.size();
    if (!binary)
        return { begin, end };
    if (bytes.size() < 20)
        return { end, end };
    std::uint32_t length;
    std::memcpy(&length, begin + 12, 4);
    if (length > bytes.size() - 20)
        return { end, end };
    return { begin + 20, begin + 20 + length };
}

// =========================================================================================
// Buffers the JSON declares
// =========================================================================================
//
// tinygltf reads every external file a URI names, textures too, before it hands anything
// back. The JSON is therefore read here first, far enough to know which files are buffers
// and how long each says it is: only those files are opened, the sum of their lengths is
// checked against the budget before any is read, and texture images are never read at
// all. cglib has no JSON parser of its own (tinygltf's is hidden inside its library), so a
// small scanner reads the top-level "buffers" array and skips everything else. On JSON it
// cannot follow it stops with what it has found; tinygltf then reports the syntax error.

namespace {

/// tinygltf's own percent-decoding of a URI (dlib::urldecode in tiny_gltf.h): "+" is a
/// space, "%" and two more characters are one byte, whatever those characters are.
std::string url_decode(const std::string& text)
{
    auto hex = [](unsigned char c) -> unsigned {
        if (c >= '0' && c <= '9')
            return c - '0';
        if (c >= 'a' && c <= 'f')
            return c - 'a' + 10;
        if (c >= 'A' && c <= 'F')
            return c - 'A' + 10;
        return 0;
    };
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '+') {
            out += ' ';
        } else if (text[i] == '%' && text.size() > i + 2) {
            out += static_cast<char>(
                (hex(static_cast<unsigned char>(text[i + 1])) << 4) | hex(static_cast<unsigned char>(text[i + 2])));
            i += 2;
        } else {
            out += text[i];
        }
    }
    return out;
}

class BufferScan
{
public:
    BufferScan(const unsigned char* begin, const unsigned char* end)
        : m_p(begin)
        , m_end(end)
    {
    }

    /// The external buffers of the top-level "buffers" array (of every such array, should
    /// the key repeat), in file order.
    std::vector<DeclaredBuffer> external_buffers()
    {
        std::vector<DeclaredBuffer> found;
        if (!next_is('{'))
            return found;
        ++m_p;
        while (next_is('"')) {
            std::string key;
            if (!string(&key) || !next_is(':'))
                break;
            ++m_p;
            const bool ok = key == "buffers" && next_is('[') ? buffers(found) : skip_value();
            if (!ok || !next_is(','))
                break;
            ++m_p;
        }
        return found;
    }

private:
    /// Skips white space; true if the next character is `c`.
    bool next_is(char c)
    {
        while (m_p < m_end && (*m_p == ' ' || *m_p == '\t' || *m_p == '\n' || *m_p == '\r'))
            ++m_p;
        return m_p < m_end && *m_p == c;
    }

    static void append_utf8(std::string& out, std::uint32_t code)
    {
        if (code < 0x80) {
            out += static_cast<char>(code);
        } else if (code < 0x800) {
            out += static_cast<char>(0xc0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3f));
        } else if (code < 0x10000) {
            out += static_cast<char>(0xe0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3f));
            out += static_cast<char>(0x80 | (code & 0x3f));
        } else {
            out += static_cast<char>(0xf0 | (code >> 18));
            out += static_cast<char>(0x80 | ((code >> 12) & 0x3f));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3f));
            out += static_cast<char>(0x80 | (code & 0x3f));
        }
    }

    bool hex4(std::uint32_t& code)
    {
        if (m_end - m_p < 4)
            return false;
        code = 0;
        for (int i = 0; i < 4; ++i, ++m_p) {
            const unsigned char c = *m_p;
            code <<= 4;
            if (c >= '0' && c <= '9')
                code |= c - '0';
            else if (c >= 'a' && c <= 'f')
                code |= c - 'a' + 10;
            else if (c >= 'A' && c <= 'F')
                code |= c - 'A' + 10;
            else
                return false;
        }
        return true;
    }

    /// A string starting at the opening quote; its decoded text into `out` unless null.
    bool string(std::string* out)
    {
        ++m_p;
        while (m_p < m_end) {
            const unsigned char c = *m_p++;
            if (c == '"')
                return true;
            if (c != '\\') {
                if (out)
                    *out += static_cast<char>(c);
                continue;
            }
            if (m_p == m_end)
                return false;
            const unsigned char escaped = *m_p++;
            std::uint32_t code = escaped;
            switch (escaped) {
            case 'b':
                code = '\b';
                break;
            case 'f':
                code = '\f';
                break;
            case 'n':
                code = '\n';
                break;
            case 'r':
                code = '\r';
                break;
            case 't':
                code = '\t';
                break;
            case 'u': {
                if (!hex4(code))
                    return false;
                std::uint32_t low = 0;
                if (code >= 0xd800 && code < 0xdc00 && m_end - m_p >= 6 && m_p[0] == '\\' && m_p[1] == 'u') {
                    m_p += 2;
                    if (!hex4(low))
                        return false;
                    code = 0x10000 + ((code - 0xd800) << 10) + (low - 0xdc00);
                }
                break;
            }
            default:
                break; // '"', '\\', '/' stand for themselves
            }
            if (out)
                append_utf8(*out, code);
        }
        return false;
    }

    /// Skips one value of any kind: strings and brackets are followed, without recursion.
    bool skip_value()
    {
        if (next_is('"'))
            return string(nullptr);
        if (m_p < m_end && (*m_p == '{' || *m_p == '[')) {
            std::size_t depth = 0;
            while (m_p < m_end) {
                if (*m_p == '"') {
                    if (!string(nullptr))
                        return false;
                    continue;
                }
                if (*m_p == '{' || *m_p == '[') {
                    ++depth;
                } else if (*m_p == '}' || *m_p == ']') {
                    if (--depth == 0) {
                        ++m_p;
                        return true;
                    }
                }
                ++m_p;
            }
            return false;
        }
        const unsigned char* start = m_p;
        while (m_p < m_end && *m_p != ',' && *m_p != '}' && *m_p != ']' && *m_p != ' ' && *m_p != '\t' && *m_p != '\n'
            && *m_p != '\r')
            ++m_p;
        return m_p > start;
    }

    /// A plain unsigned integer, or nothing (for a fraction, exponent, sign or overflow),
    /// skipping the value either way.
    bool length(std::optional<std::uint64_t>& value)
    {
        next_is('0');
        const unsigned char* start = m_p;
        if (!skip_value())
            return false;
        std::uint64_t number = 0;
        for (const unsigned char* q = start; q < m_p; ++q) {
            if (*q < '0' || *q > '9' || number > (UINT64_MAX - 9) / 10) {
                value.reset();
                return true;
            }
            number = number * 10 + (*q - '0');
        }
        value = number;
        return true;
    }

    /// The array at '[': each object's "uri" and "byteLength".
    bool buffers(std::vector<DeclaredBuffer>& found)
    {
        ++m_p;
        if (next_is(']')) {
            ++m_p;
            return true;
        }
        while (true) {
            if (next_is('{')) {
                ++m_p;
                std::vector<std::string> uris;
                std::optional<std::uint64_t> byte_length;
                while (next_is('"')) {
                    std::string key;
                    if (!string(&key) || !next_is(':'))
                        return false;
                    ++m_p;
                    bool ok = true;
                    if (key == "uri" && next_is('"')) {
                        uris.emplace_back();
                        ok = string(&uris.back());
                    } else if (key == "byteLength") {
                        ok = length(byte_length);
                    } else {
                        ok = skip_value();
                    }
                    if (!ok)
                        return false;
                    if (!next_is(','))
                        break;
                    ++m_p;
                }
                if (!next_is('}'))
                    return false;
                ++m_p;
                for (const std::string& uri : uris)
                    if (!tinygltf::IsDataURI(uri))
                        found.push_back({ url_decode(uri), byte_length });
            } else if (!skip_value()) {
                return false;
            }
            if (next_is(']')) {
                ++m_p;
                return true;
            }
            if (!next_is(','))
                return false;
            ++m_p;
        }
    }

    const unsigned char* m_p;
    const unsigned char* m_end;
};

} // namespace

std::vector<DeclaredBuffer> external_buffers(const unsigned char* begin, const unsigned char* end)
{
    return BufferScan(begin, end).external_buffers();
}

/// Fails if the file and the external buffers it declares come to more than the budget.
void check_declared_bytes(const std::vector<DeclaredBuffer>& buffers, const ReadBudget& budget)
{
    std::uint64_t total = budget.bytes_read;
    const DeclaredBuffer* largest = nullptr;
    for (const DeclaredBuffer& buffer : buffers) {
        const std::uint64_t length = buffer.byte_length.value_or(0);
        total = length > UINT64_MAX - total ? UINT64_MAX : total + length;
        if (!largest || length > largest->byte_length.value_or(0))
            largest = &buffer;
    }
    if (total > budget.max_bytes)
        fail("the file and the " + std::to_string(buffers.size()) + " external buffers it declares come to "
            + describe_bytes(total) + " (the largest, '" + printable(largest->uri) + "', "
            + describe_bytes(largest->byte_length.value_or(0)) + "), " + over_the_limit(budget));
}

} // namespace cglib::gltf
