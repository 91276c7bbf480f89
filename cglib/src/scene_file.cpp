// load_scene: a glTF 2.0 file through tinygltf into a world-space triangle soup.
//
// Sections: errors and warnings · reading the file · buffers the JSON declares ·
//           external URIs · accessors · node graph · primitives · camera · load_scene
//
// tinygltf parses the JSON and loads the buffers; it checks little of what the accessors
// say about them. Everything here therefore checks each offset, stride and count against
// its buffer before reading a byte, in 64-bit arithmetic that cannot overflow.
#include "finite.h"

#include <cglib/core/input_file.h>
#include <cglib/core/printable.h>
#include <cglib/rt/scene_file.h>

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cglib {
namespace {

// =========================================================================================
// Errors and warnings
// =========================================================================================

/// A problem with the file; `load_scene` prefixes the path.
struct BadFile : std::runtime_error {
    using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& problem)
{
    throw BadFile(problem);
}

/// tinygltf separates its messages by newlines; one line reads better in an error. Each
/// message quotes the file's text as it is, so it is escaped, and cut short, since
/// tinygltf quotes whole data URIs, which may be megabytes.
std::string one_line(const std::string& text)
{
    std::string line;
    std::istringstream lines(text);
    std::string part;
    while (std::getline(lines, part)) {
        if (part.empty())
            continue;
        if (!line.empty())
            line += "; ";
        line += printable(part);
    }
    return line;
}

/// Counts of what was skipped, turned into warnings at the end.
struct SkipCounts {
    std::size_t non_finite = 0;
    std::size_t index_out_of_range = 0;
    std::size_t degenerate = 0;
    std::size_t trailing_indices = 0;
    std::size_t non_triangle_primitives = 0;
    std::size_t primitives_without_positions = 0;
    std::size_t missing_materials = 0;
    std::size_t unusable_normal_accessors = 0;
};

/// `v` in single precision. A double beyond the float range becomes an infinity of its
/// sign (a plain conversion would be undefined behaviour), so such values are caught as
/// non-finite like any infinity in the file.
glm::vec3 to_float(const glm::dvec3& v)
{
    auto narrow = [](double x) {
        constexpr double largest = std::numeric_limits<float>::max();
        if (x > largest)
            return std::numeric_limits<float>::infinity();
        if (x < -largest)
            return -std::numeric_limits<float>::infinity();
        return static_cast<float>(x); // NaN stays NaN
    };
    return glm::vec3(narrow(v.x), narrow(v.y), narrow(v.z));
}

// =========================================================================================
// Reading the file
// =========================================================================================

/// How much a scene may make the loader read, and how much it has read.
struct ReadBudget {
    std::uint64_t max_bytes = default_max_scene_bytes;
    std::uint64_t bytes_read = 0;
};

/// The sentence that ends every refusal for the budget: what the limit is and how to lift it.
std::string over_the_limit(const ReadBudget& budget)
{
    return "more than the limit of " + describe_bytes(budget.max_bytes) + " (" + std::to_string(budget.max_bytes)
        + " bytes) of what a scene may make cglib read; raise it with SceneLoadOptions::max_bytes or the "
          "environment variable CGLIB_MAX_SCENE_BYTES";
}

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

constexpr std::size_t max_json_nesting = 256;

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

/// An external buffer as the JSON declares it: its URI as tinygltf looks the file up (JSON
/// escapes and percent-encoding decoded) and its byteLength, if that is a plain integer.
struct DeclaredBuffer {
    std::string uri;
    std::optional<std::uint64_t> byte_length;
};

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

// =========================================================================================
// External URIs
// =========================================================================================
//
// tinygltf resolves a buffer or image URI by joining it to the base folder (and then to
// "."), and asks its file-system callbacks whether the result exists. cglib's callbacks see
// the joined path, recover the URI from it, and refuse it before any file is opened if it
// could name a file outside the glTF file's folder. The search in "." (the working
// folder) is never allowed.

struct UriPolicy {
    std::string base_dir; ///< the glTF file's folder, absolute, ending in '/'
    std::string canonical_base_dir; ///< the same with symbolic links resolved, ending in '/'
    /// The external buffers' URIs (decoded) with the byteLengths declared for them; no
    /// other file is opened.
    std::map<std::string, std::set<std::uint64_t>> buffer_lengths;
    std::set<std::string> skipped_images; ///< URIs of other files (textures), never opened
    ReadBudget* budget = nullptr;
    std::string refused_uri; ///< the first URI refused, if any
    std::string refusal; ///< why it was refused, with file text already escaped
    std::string missing_uri; ///< the first buffer URI that names no file, if any

    void refuse(const std::string& uri, const std::string& reason)
    {
        if (refused_uri.empty()) {
            refused_uri = uri;
            refusal = reason;
        }
    }
};

/// Why a URI (already percent-decoded) must not be opened, or "" if it may.
std::string why_refused(const std::string& uri)
{
    if (uri.empty())
        return "it is empty";
    if (uri.find('\0') != std::string::npos)
        return "it contains a NUL byte";
    if (uri.find('\\') != std::string::npos)
        return "it contains a backslash";
    if (uri.front() == '/')
        return "it is an absolute path";
    // A scheme is letters, digits, '+', '-', '.' before the first ':' (data: URIs never
    // get here, tinygltf decodes them itself). This also refuses Windows drive letters.
    const std::size_t colon = uri.find(':');
    if (colon != std::string::npos && std::isalpha(static_cast<unsigned char>(uri[0]))) {
        const std::string scheme = uri.substr(0, colon);
        const bool is_scheme = std::all_of(scheme.begin(), scheme.end(),
            [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.'; });
        if (is_scheme) {
            std::string lower = scheme;
            std::transform(lower.begin(), lower.end(), lower.begin(),
                [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); });
            return lower == "file" ? "file: URIs are not allowed"
                                   : "it has the scheme '" + scheme + ":' (only relative file names are allowed)";
        }
    }
    // Walk the path's components: ".." may not climb above the file's folder.
    int depth = 0;
    std::size_t start = 0;
    while (start <= uri.size()) {
        const std::size_t end = std::min(uri.find('/', start), uri.size());
        const std::string component = uri.substr(start, end - start);
        if (component == "..") {
            if (--depth < 0)
                return "it leaves the file's folder";
        } else if (!component.empty() && component != ".") {
            ++depth;
        }
        start = end + 1;
    }
    return "";
}

/// The URI of a path tinygltf joined to the base folder, or nothing for any other path
/// (its search in the working folder).
std::optional<std::string> uri_of(const std::string& joined, const UriPolicy& policy)
{
    if (joined.empty() || joined.compare(0, policy.base_dir.size(), policy.base_dir) != 0)
        return std::nullopt;
    return joined.substr(policy.base_dir.size());
}

std::string expand_file_path(const std::string& joined, void* user_data)
{
    auto* policy = static_cast<UriPolicy*>(user_data);
    const std::optional<std::string> uri = uri_of(joined, *policy);
    if (!uri)
        return ""; // the search in the working folder
    if (policy->buffer_lengths.count(*uri) == 0) {
        // Not a buffer: a texture image, which is never needed. An empty path makes
        // tinygltf skip it with a warning, which load() drops.
        policy->skipped_images.insert(*uri);
        return "";
    }
    std::string reason = why_refused(*uri);
    if (reason.empty()) {
        // A symbolic link inside the folder may still lead out of it; resolving links reads
        // only directory entries, never the file.
        std::error_code error;
        const std::filesystem::path target = std::filesystem::canonical(joined, error);
        if (error)
            return joined; // does not exist: tinygltf reports it as not found
        if (target.string().compare(0, policy->canonical_base_dir.size(), policy->canonical_base_dir) == 0)
            return joined;
        reason = "a symbolic link leads out of the file's folder";
    }
    policy->refuse(*uri, reason);
    return "";
}

bool file_exists(const std::string& path, void* user_data)
{
    auto* policy = static_cast<UriPolicy*>(user_data);
    if (path.empty())
        return false;
    const std::string problem = regular_file_problem(path);
    // A named pipe, device or folder is refused here by name, before anything opens it.
    if (!problem.empty() && problem != "no such file")
        policy->refuse(uri_of(path, *policy).value_or(path), "it " + problem);
    else if (!problem.empty() && policy->missing_uri.empty())
        policy->missing_uri = uri_of(path, *policy).value_or(path);
    return problem.empty();
}

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user_data)
{
    auto* policy = static_cast<UriPolicy*>(user_data);
    const std::optional<std::string> uri = uri_of(path, *policy);
    auto refuse = [&](const std::string& reason) {
        policy->refuse(uri.value_or(path), reason);
        if (err)
            *err += reason;
        return false;
    };
    if (!uri || !why_refused(*uri).empty() || policy->buffer_lengths.count(*uri) == 0)
        return refuse("refused to open '" + printable(path) + "'");
    // Sizes are checked before a byte is read: tinygltf would read the whole file first and
    // only then compare its size with the buffer's byteLength.
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error)
        return refuse("cannot read the file: " + error.message());
    const std::set<std::uint64_t>& lengths = policy->buffer_lengths.at(*uri);
    if (!lengths.empty() && lengths.count(size) == 0)
        return refuse("size mismatch: the file is " + std::to_string(size) + " bytes, but the buffer's byteLength is "
            + std::to_string(*lengths.begin()));
    try {
        *out = read_file(path, *policy->budget);
    } catch (const BadFile& e) {
        return refuse(e.what());
    }
    return true;
}

bool refuse_writing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*)
{
    if (err)
        *err += "cglib never writes while loading";
    return false;
}

// Textures are never needed: images are neither decoded nor required.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*)
{
    return true;
}

// =========================================================================================
// Accessors
// =========================================================================================

std::size_t component_size(int component_type)
{
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
        return 8;
    default:
        return 0;
    }
}

bool is_unsigned_index_type(int component_type)
{
    return component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE
        || component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
        || component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

/// One component at `p`, converted to double; normalised integers map to [0, 1] or [-1, 1]
/// as glTF defines.
double read_component(const unsigned char* p, int component_type, bool normalized)
{
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        std::int8_t v;
        std::memcpy(&v, p, 1);
        return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        std::uint8_t v;
        std::memcpy(&v, p, 1);
        return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
        std::int32_t v;
        std::memcpy(&v, p, 4);
        return normalized ? std::max(v / 2147483647.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return normalized ? v / 4294967295.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    default: {
        double v;
        std::memcpy(&v, p, 8);
        return v;
    }
    }
}

/// Where `count` elements of `element_size` bytes, `stride` bytes apart, lie in a buffer
/// view, after checking that all of them lie inside the view and the view inside its buffer.
struct ElementSpan {
    const unsigned char* first = nullptr;
    std::size_t stride = 0;
};

ElementSpan checked_span(const tinygltf::Model& model, long long view_index, unsigned long long byte_offset,
    std::size_t count, std::size_t element_size, bool use_view_stride, const std::string& what)
{
    if (view_index < 0 || static_cast<unsigned long long>(view_index) >= model.bufferViews.size())
        fail(what + ": buffer view " + std::to_string(view_index) + " does not exist");
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(view_index)];
    const std::string view_name = "buffer view " + std::to_string(view_index);
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
        fail(view_name + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        fail(view_name + " (bytes " + std::to_string(view.byteOffset) + " to "
            + std::to_string(static_cast<unsigned long long>(view.byteOffset) + view.byteLength)
            + ") does not fit in buffer " + std::to_string(view.buffer) + " of " + std::to_string(data.size())
            + " bytes");
    std::size_t stride = element_size;
    if (use_view_stride && view.byteStride != 0) {
        if (view.byteStride < element_size)
            fail(what + ": byteStride " + std::to_string(view.byteStride) + " of " + view_name
                + " is smaller than an element (" + std::to_string(element_size) + " bytes)");
        stride = view.byteStride;
    }
    const unsigned long long offset = byte_offset;
    if (count > 0) {
        // The last element ends at offset + (count-1) * stride + element_size, which must
        // not pass the view's end; the divisions keep the arithmetic from overflowing.
        const unsigned long long length = view.byteLength;
        const bool fits = offset <= length && element_size <= length - offset
            && (count - 1) <= (length - offset - element_size) / stride;
        if (!fits)
            fail(what + ": " + std::to_string(count) + " elements of " + std::to_string(element_size)
                + " bytes (stride " + std::to_string(stride) + ") from byte " + std::to_string(offset)
                + " do not fit in " + view_name + " of " + std::to_string(length) + " bytes");
    }
    return { data.data() + view.byteOffset + offset, stride };
}

/// The most elements an accessor without a buffer view (all zeros, perhaps with sparse
/// values) may have: such a count costs no bytes in the file, so it is bounded here.
constexpr std::size_t max_elements_without_data = std::size_t(1) << 22;

/// The most accessor elements one file may make cglib decode in all. Many accessors (or
/// meshes) may name the same bytes, so a small file could otherwise demand any amount of
/// memory; the shipped hall decodes about 0.6 million.
constexpr std::size_t max_decoded_elements = std::size_t(1) << 27;

/// How many accessor elements may still be decoded.
struct DecodeBudget {
    std::size_t elements_left = max_decoded_elements;
};

/// All `count` x `components` values of an accessor as doubles, sparse substitution
/// applied. `what` names the accessor in error messages.
std::vector<double> read_accessor(const tinygltf::Model& model, int accessor_index, const std::string& what,
    DecodeBudget& budget, bool apply_normalized = true)
{
    if (accessor_index < 0 || static_cast<std::size_t>(accessor_index) >= model.accessors.size())
        fail(what + ": accessor " + std::to_string(accessor_index) + " does not exist");
    const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(accessor_index)];
    const std::string name = what + " (accessor " + std::to_string(accessor_index) + ")";
    const int components_signed = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
    const std::size_t size = component_size(accessor.componentType);
    if (components_signed <= 0 || size == 0)
        fail(name + ": unknown type or component type");
    const auto components = static_cast<std::size_t>(components_signed);
    // Matrix columns are padded to 4 bytes in glTF; no mesh attribute used here is a matrix.
    if (accessor.type == TINYGLTF_TYPE_MAT2 || accessor.type == TINYGLTF_TYPE_MAT3
        || accessor.type == TINYGLTF_TYPE_MAT4)
        fail(name + ": matrix accessors are not vertex data");
    const std::size_t element_size = components * size;
    const std::size_t count = accessor.count;
    const bool normalized = apply_normalized && accessor.normalized; // indices are never normalised

    // Without a buffer view the values are zeros (to be replaced by sparse values); the
    // count is then not backed by data, so bound it before allocating.
    if (accessor.bufferView < 0 && count > max_elements_without_data)
        fail(name + ": " + std::to_string(count) + " elements without a buffer view is more than cglib accepts");
    if (count > budget.elements_left)
        fail(name + ": the file's accessors hold more than " + std::to_string(max_decoded_elements)
            + " elements in all, more than cglib accepts");
    budget.elements_left -= count;
    std::vector<double> values;
    if (accessor.bufferView < 0) {
        values.assign(count * components, 0.0);
    } else {
        const ElementSpan span
            = checked_span(model, accessor.bufferView, accessor.byteOffset, count, element_size, true, name);
        values.resize(count * components);
        for (std::size_t i = 0; i < count; ++i) {
            const unsigned char* element = span.first + i * span.stride;
            for (std::size_t c = 0; c < components; ++c)
                values[i * components + c] = read_component(element + c * size, accessor.componentType, normalized);
        }
    }

    if (accessor.sparse.isSparse) {
        const auto& sparse = accessor.sparse;
        if (sparse.count < 0 || sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
            fail(name + ": negative sparse count or byteOffset");
        const auto sparse_count = static_cast<std::size_t>(sparse.count);
        if (!is_unsigned_index_type(sparse.indices.componentType))
            fail(name + ": sparse indices must be unsigned byte, short or int");
        const std::size_t index_size = component_size(sparse.indices.componentType);
        const ElementSpan indices
            = checked_span(model, sparse.indices.bufferView, static_cast<unsigned long long>(sparse.indices.byteOffset),
                sparse_count, index_size, false, name + " sparse indices");
        const ElementSpan substitutes
            = checked_span(model, sparse.values.bufferView, static_cast<unsigned long long>(sparse.values.byteOffset),
                sparse_count, element_size, false, name + " sparse values");
        for (std::size_t s = 0; s < sparse_count; ++s) {
            const double target
                = read_component(indices.first + s * indices.stride, sparse.indices.componentType, false);
            if (target >= static_cast<double>(count))
                fail(name + ": sparse index " + std::to_string(static_cast<unsigned long long>(target))
                    + " is beyond its " + std::to_string(count) + " elements");
            const auto i = static_cast<std::size_t>(target);
            for (std::size_t c = 0; c < components; ++c)
                values[i * components + c] = read_component(
                    substitutes.first + s * substitutes.stride + c * size, accessor.componentType, normalized);
        }
    }
    return values;
}

const tinygltf::Accessor& accessor_at(const tinygltf::Model& model, int index, const std::string& what)
{
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
        fail(what + ": accessor " + std::to_string(index) + " does not exist");
    return model.accessors[static_cast<std::size_t>(index)];
}

// =========================================================================================
// Node graph
// =========================================================================================

/// The node's transform relative to its parent: `matrix` (column-major) if given, else
/// translation * rotation * scale.
glm::dmat4 local_transform(const tinygltf::Node& node, int index)
{
    const std::string name = "node " + std::to_string(index);
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16)
            fail(name + ": matrix has " + std::to_string(node.matrix.size()) + " numbers instead of 16");
        return glm::make_mat4(node.matrix.data());
    }
    glm::dmat4 transform(1.0);
    if (!node.translation.empty()) {
        if (node.translation.size() != 3)
            fail(name + ": translation has " + std::to_string(node.translation.size()) + " numbers instead of 3");
        transform
            = glm::translate(transform, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4)
            fail(name + ": rotation has " + std::to_string(node.rotation.size()) + " numbers instead of 4");
        // glTF stores (x, y, z, w); glm's constructor takes w first.
        const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        const double length = glm::length(q);
        if (!(length > 0.0) || !std::isfinite(length))
            fail(name + ": rotation is not a unit quaternion");
        transform = transform * glm::mat4_cast(q / length);
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3)
            fail(name + ": scale has " + std::to_string(node.scale.size()) + " numbers instead of 3");
        transform = glm::scale(transform, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    return transform;
}

/// A node reached by the traversal, with its world transform.
struct NodeInstance {
    int node;
    glm::dmat4 world;
};

/// The nodes of the scene to show in depth-first order (parents before children, children
/// in file order), each with its world transform. Throws on indices out of range, on a
/// cycle and on a node reached twice (glTF nodes form disjoint trees; allowing a node twice
/// would let a small file instance a subtree exponentially often).
std::vector<NodeInstance> scene_nodes(const tinygltf::Model& model)
{
    const std::size_t node_count = model.nodes.size();
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        int scene = model.defaultScene;
        if (scene < 0)
            scene = 0; // a file without a default scene shows scene 0
        if (static_cast<std::size_t>(scene) >= model.scenes.size())
            fail("the default scene " + std::to_string(scene) + " does not exist (the file has "
                + std::to_string(model.scenes.size()) + ")");
        roots = model.scenes[static_cast<std::size_t>(scene)].nodes;
        for (int root : roots)
            if (root < 0 || static_cast<std::size_t>(root) >= node_count)
                fail("scene " + std::to_string(scene) + " names node " + std::to_string(root)
                    + ", which does not exist");
    } else {
        // No scenes at all: show every node that is no other node's child.
        std::vector<char> is_child(node_count, 0);
        for (const tinygltf::Node& node : model.nodes)
            for (int child : node.children)
                if (child >= 0 && static_cast<std::size_t>(child) < node_count)
                    is_child[static_cast<std::size_t>(child)] = 1;
        for (std::size_t n = 0; n < node_count; ++n)
            if (!is_child[n])
                roots.push_back(static_cast<int>(n));
    }

    std::vector<int> parent_of(node_count, -1);
    std::vector<char> reached(node_count, 0);
    std::vector<std::size_t> instance_of(node_count, 0);
    std::vector<NodeInstance> instances;
    struct Pending {
        int node;
        int parent;
    };
    std::vector<Pending> stack;
    for (auto root = roots.rbegin(); root != roots.rend(); ++root)
        stack.push_back({ *root, -1 });
    while (!stack.empty()) {
        const Pending pending = stack.back();
        stack.pop_back();
        const auto n = static_cast<std::size_t>(pending.node);
        if (reached[n]) {
            for (int ancestor = pending.parent; ancestor != -1;
                 ancestor = parent_of[static_cast<std::size_t>(ancestor)])
                if (ancestor == pending.node)
                    fail("the node graph has a cycle through node " + std::to_string(pending.node));
            fail("node " + std::to_string(pending.node) + " is reached twice (glTF nodes must form trees)");
        }
        reached[n] = 1;
        parent_of[n] = pending.parent;
        const tinygltf::Node& node = model.nodes[n];
        const glm::dmat4 local = local_transform(node, pending.node);
        const glm::dmat4 world = pending.parent < 0
            ? local
            : instances[instance_of[static_cast<std::size_t>(pending.parent)]].world * local;
        instance_of[n] = instances.size();
        instances.push_back({ pending.node, world });
        for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) {
            if (*child < 0 || static_cast<std::size_t>(*child) >= node_count)
                fail("node " + std::to_string(pending.node) + " has child " + std::to_string(*child)
                    + ", which does not exist");
            stack.push_back({ *child, pending.node });
        }
    }
    return instances;
}

// =========================================================================================
// Primitives
// =========================================================================================

/// A primitive decoded once from its accessors and then instanced by every node that uses
/// its mesh.
struct DecodedPrimitive {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; ///< empty: flat normals are computed
    std::vector<std::array<std::uint32_t, 3>> triangles;
    int material = -1; ///< index into the file's materials, -1 for none
    std::size_t index_out_of_range = 0;
    std::size_t trailing_indices = 0;
};

std::vector<glm::vec3> read_vec3s(
    const tinygltf::Model& model, int accessor_index, const std::string& what, DecodeBudget& budget)
{
    if (accessor_at(model, accessor_index, what).type != TINYGLTF_TYPE_VEC3)
        fail(what + " (accessor " + std::to_string(accessor_index) + ") is not of type VEC3");
    const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(accessor_index)];
    if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && !accessor.sparse.isSparse
        && accessor.bufferView >= 0) {
        // The common case, read directly: plain floats, checked like any other accessor.
        const std::string name = what + " (accessor " + std::to_string(accessor_index) + ")";
        if (accessor.count > budget.elements_left)
            fail(name + ": the file's accessors hold more than " + std::to_string(max_decoded_elements)
                + " elements in all, more than cglib accepts");
        budget.elements_left -= accessor.count;
        const ElementSpan span = checked_span(
            model, accessor.bufferView, accessor.byteOffset, accessor.count, sizeof(float) * 3, true, name);
        std::vector<glm::vec3> vectors(accessor.count);
        for (std::size_t i = 0; i < accessor.count; ++i) {
            float xyz[3];
            std::memcpy(xyz, span.first + i * span.stride, sizeof xyz);
            vectors[i] = glm::vec3(xyz[0], xyz[1], xyz[2]);
        }
        return vectors;
    }
    const std::vector<double> values = read_accessor(model, accessor_index, what, budget);
    std::vector<glm::vec3> vectors(values.size() / 3);
    for (std::size_t i = 0; i < vectors.size(); ++i)
        vectors[i] = to_float(glm::dvec3(values[3 * i], values[3 * i + 1], values[3 * i + 2]));
    return vectors;
}

std::vector<std::uint32_t> read_indices(
    const tinygltf::Model& model, int accessor_index, const std::string& what, DecodeBudget& budget)
{
    const tinygltf::Accessor& accessor = accessor_at(model, accessor_index, what);
    if (accessor.type != TINYGLTF_TYPE_SCALAR)
        fail(what + " (accessor " + std::to_string(accessor_index) + ") is not of type SCALAR");
    if (!is_unsigned_index_type(accessor.componentType))
        fail(what + " (accessor " + std::to_string(accessor_index)
            + ") must be unsigned byte, unsigned short or unsigned int");
    const std::vector<double> values = read_accessor(model, accessor_index, what, budget, false);
    std::vector<std::uint32_t> indices(values.size());
    std::transform(
        values.begin(), values.end(), indices.begin(), [](double v) { return static_cast<std::uint32_t>(v); });
    return indices;
}

DecodedPrimitive decode_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
    const std::string& name, SkipCounts& skipped, DecodeBudget& budget)
{
    DecodedPrimitive decoded;
    decoded.material = primitive.material;
    switch (primitive.mode) {
    case TINYGLTF_MODE_TRIANGLES:
    case TINYGLTF_MODE_TRIANGLE_STRIP:
    case TINYGLTF_MODE_TRIANGLE_FAN:
        break;
    case TINYGLTF_MODE_POINTS:
    case TINYGLTF_MODE_LINE:
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP:
        ++skipped.non_triangle_primitives;
        return decoded;
    default:
        fail(name + ": unsupported primitive mode " + std::to_string(primitive.mode));
    }

    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) {
        ++skipped.primitives_without_positions;
        return decoded;
    }
    decoded.positions = read_vec3s(model, position->second, name + " POSITION", budget);

    const auto normal = primitive.attributes.find("NORMAL");
    if (normal != primitive.attributes.end()) {
        const tinygltf::Accessor& accessor = accessor_at(model, normal->second, name + " NORMAL");
        if (accessor.type == TINYGLTF_TYPE_VEC3 && accessor.count == decoded.positions.size())
            decoded.normals = read_vec3s(model, normal->second, name + " NORMAL", budget);
        else
            ++skipped.unusable_normal_accessors;
    }

    std::vector<std::uint32_t> indices;
    if (primitive.indices >= 0) {
        indices = read_indices(model, primitive.indices, name + " indices", budget);
    } else {
        indices.resize(decoded.positions.size());
        for (std::size_t i = 0; i < indices.size(); ++i)
            indices[i] = static_cast<std::uint32_t>(i);
    }

    const std::size_t n = indices.size();
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const std::size_t vertex_count = decoded.positions.size();
        if (a >= vertex_count || b >= vertex_count || c >= vertex_count)
            ++decoded.index_out_of_range;
        else
            decoded.triangles.push_back({ a, b, c });
    };
    if (primitive.mode == TINYGLTF_MODE_TRIANGLES) {
        decoded.triangles.reserve(n / 3);
        for (std::size_t i = 0; i + 2 < n; i += 3)
            add(indices[i], indices[i + 1], indices[i + 2]);
        decoded.trailing_indices = n % 3;
    } else if (n < 3) {
        decoded.trailing_indices = n;
    } else if (primitive.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        // Every second triangle of a strip is reversed so that all keep the same winding.
        for (std::size_t i = 0; i + 2 < n; ++i)
            if (i % 2 == 0)
                add(indices[i], indices[i + 1], indices[i + 2]);
            else
                add(indices[i + 1], indices[i], indices[i + 2]);
    } else {
        for (std::size_t i = 1; i + 1 < n; ++i)
            add(indices[i], indices[i + 1], indices[0]);
    }
    return decoded;
}

/// Appends the triangles of one primitive, transformed by `world`, to the soup.
void instance_primitive(const DecodedPrimitive& primitive, const glm::dmat4& world, int material_id, TriangleSoup& soup,
    SkipCounts& skipped)
{
    const glm::dmat3 linear(world);
    const double determinant = glm::determinant(linear);
    const bool flip = determinant < 0.0; // a mirror: keep counter-clockwise seen from the front
    const bool invertible = determinant != 0.0 && std::isfinite(determinant);
    const glm::dmat3 normal_matrix = invertible ? glm::transpose(glm::inverse(linear)) : glm::dmat3(0.0);

    // Each vertex is transformed once (in double), however many triangles share it.
    const std::size_t vertex_count = primitive.positions.size();
    std::vector<glm::vec3> positions(vertex_count);
    std::vector<char> finite(vertex_count);
    for (std::size_t v = 0; v < vertex_count; ++v) {
        positions[v] = to_float(glm::dvec3(world * glm::dvec4(glm::dvec3(primitive.positions[v]), 1.0)));
        finite[v] = is_finite(positions[v]);
    }
    // A normal that the transform makes zero or not finite is marked by (0, 0, 0) and
    // replaced by the flat normal below.
    std::vector<glm::vec3> normals;
    if (!primitive.normals.empty() && invertible) {
        normals.resize(vertex_count);
        for (std::size_t v = 0; v < vertex_count; ++v) {
            const glm::dvec3 transformed = normal_matrix * glm::dvec3(primitive.normals[v]);
            const double length = glm::length(transformed);
            normals[v] = length > 0.0 && std::isfinite(length) ? to_float(transformed / length) : glm::vec3(0.0f);
        }
    }

    skipped.index_out_of_range += primitive.index_out_of_range;
    skipped.trailing_indices += primitive.trailing_indices;
    for (const auto& corners : primitive.triangles) {
        std::array<std::uint32_t, 3> c = corners;
        if (flip)
            std::swap(c[1], c[2]);
        if (!finite[c[0]] || !finite[c[1]] || !finite[c[2]]) {
            ++skipped.non_finite;
            continue;
        }
        // The face normal of the float vertices that are stored, computed in double.
        const glm::dvec3 p0(positions[c[0]]);
        const glm::dvec3 face = glm::cross(glm::dvec3(positions[c[1]]) - p0, glm::dvec3(positions[c[2]]) - p0);
        const double face_length = glm::length(face);
        if (!(face_length > 0.0) || !std::isfinite(face_length)) {
            ++skipped.degenerate;
            continue;
        }
        const glm::vec3 flat = to_float(face / face_length);
        for (std::uint32_t corner : c) {
            soup.vertices.push_back(positions[corner]);
            const bool usable = !normals.empty() && normals[corner] != glm::vec3(0.0f);
            soup.normals.push_back(usable ? normals[corner] : flat);
        }
        soup.material_ids.push_back(material_id);
    }
}

// =========================================================================================
// Camera
// =========================================================================================

/// The camera of a node, or nothing (with a warning) if it cannot be used.
std::optional<CameraView> node_camera(
    const tinygltf::Model& model, const NodeInstance& instance, std::vector<std::string>& warnings)
{
    const int index = model.nodes[static_cast<std::size_t>(instance.node)].camera;
    const std::string name = "camera " + std::to_string(index) + " of node " + std::to_string(instance.node);
    if (static_cast<std::size_t>(index) >= model.cameras.size()) {
        warnings.push_back(name + " does not exist; ignored");
        return std::nullopt;
    }
    const tinygltf::Camera& camera = model.cameras[static_cast<std::size_t>(index)];
    if (camera.type != "perspective") {
        warnings.push_back(name + " is " + (camera.type.empty() ? "of no type" : printable(camera.type))
            + ", only perspective cameras are used; ignored");
        return std::nullopt;
    }
    const double yfov = camera.perspective.yfov;
    if (!(yfov > 0.0 && yfov < glm::pi<double>())) {
        warnings.push_back(
            name + " has a vertical field of view of " + std::to_string(yfov) + " radians, outside (0, pi); ignored");
        return std::nullopt;
    }
    // glTF cameras look down their local -Z with +Y up.
    const glm::dvec3 eye(instance.world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    const glm::dmat3 linear(instance.world);
    const glm::dvec3 forward = linear * glm::dvec3(0.0, 0.0, -1.0);
    const glm::dvec3 up_hint = linear * glm::dvec3(0.0, 1.0, 0.0);
    const double forward_length = glm::length(forward);
    const glm::dvec3 direction = forward / forward_length;
    const glm::dvec3 up_orthogonal = up_hint - glm::dot(up_hint, direction) * direction;
    const double up_length = glm::length(up_orthogonal);
    const glm::vec3 eye_f = to_float(eye);
    const glm::vec3 target_f = to_float(eye + direction);
    const glm::vec3 up_f = to_float(up_orthogonal / up_length);
    if (!(forward_length > 0.0) || !(up_length > 1e-9 * forward_length) || !is_finite(eye_f) || !is_finite(target_f)
        || !is_finite(up_f)) {
        warnings.push_back(name + " has a degenerate or non-finite transform; ignored");
        return std::nullopt;
    }
    return CameraView { eye_f, target_f, up_f, static_cast<float>(glm::degrees(yfov)) };
}

} // namespace
// =========================================================================================
// load_scene
// =========================================================================================

namespace {

std::vector<Material> convert_materials(const tinygltf::Model& model)
{
    std::vector<Material> materials;
    for (const tinygltf::Material& source : model.materials) {
        Material material;
        material.name = source.name;
        const std::vector<double>& factor = source.pbrMetallicRoughness.baseColorFactor;
        material.base_color = glm::vec3(1.0f); // glTF's default factor
        if (factor.size() >= 3) {
            const glm::vec3 color = to_float(glm::dvec3(factor[0], factor[1], factor[2]));
            if (is_finite(color))
                material.base_color = glm::clamp(color, 0.0f, 1.0f);
        }
        materials.push_back(material);
    }
    return materials;
}

/// Throws if the file requires an extension that changes geometry in a way cglib does not
/// read (compressed or GPU-instanced meshes, for example). Material, texture and light
/// extensions only change appearance beyond the base colour and are safe to ignore.
void check_required_extensions(const tinygltf::Model& model)
{
    for (const std::string& extension : model.extensionsRequired) {
        const bool supported = extension == "KHR_mesh_quantization" || extension == "KHR_lights_punctual"
            || extension.rfind("KHR_materials_", 0) == 0 || extension.rfind("KHR_texture_", 0) == 0
            || extension.rfind("EXT_texture_", 0) == 0;
        if (!supported)
            fail("the file requires the extension " + printable(extension) + ", which cglib does not support");
    }
}

void add_count_warning(std::vector<std::string>& warnings, std::size_t count, const std::string& text)
{
    if (count > 0)
        warnings.push_back(std::to_string(count) + " " + text);
}

/// tinygltf's warnings less those about the texture images `skipped` on purpose.
std::string without_skipped_images(const std::string& warn, const std::set<std::string>& skipped)
{
    std::string kept;
    std::istringstream lines(warn);
    std::string line;
    while (std::getline(lines, line)) {
        const std::string not_found = "File not found : ";
        const bool skipped_image = line.rfind("Failed to load external 'uri' for image[", 0) == 0
            || (line.rfind(not_found, 0) == 0 && skipped.count(line.substr(not_found.size())) > 0);
        if (!skipped_image)
            kept += line + "\n";
    }
    return kept;
}

/// The budget's limit: the option if given, else CGLIB_MAX_SCENE_BYTES if set, else the default.
std::uint64_t max_scene_bytes(const SceneLoadOptions& options)
{
    if (options.max_bytes)
        return *options.max_bytes;
    if (const char* text = std::getenv("CGLIB_MAX_SCENE_BYTES"); text && *text)
        return parse_byte_count("CGLIB_MAX_SCENE_BYTES", text);
    return default_max_scene_bytes;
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

SceneFile load(const std::string& path, const SceneLoadOptions& options)
{
    ReadBudget read_budget;
    read_budget.max_bytes = max_scene_bytes(options);
    const std::vector<unsigned char> bytes = read_file(path, read_budget);

    UriPolicy policy;
    policy.budget = &read_budget;
    std::error_code error;
    std::filesystem::path folder = std::filesystem::absolute(std::filesystem::path(path), error).parent_path();
    policy.base_dir = folder.lexically_normal().string();
    if (policy.base_dir.empty() || policy.base_dir.back() != '/')
        policy.base_dir += '/';
    policy.canonical_base_dir = std::filesystem::canonical(folder, error).string();
    if (policy.canonical_base_dir.empty() || policy.canonical_base_dir.back() != '/')
        policy.canonical_base_dir += '/';

    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    const auto [json_begin, json_end] = json_part(bytes, binary);
    if (json_nesting_depth(json_begin, json_end) > max_json_nesting)
        fail("the JSON nests arrays and objects more than " + std::to_string(max_json_nesting) + " levels deep");
    const std::vector<DeclaredBuffer> declared = BufferScan(json_begin, json_end).external_buffers();
    check_declared_bytes(declared, read_budget);
    for (const DeclaredBuffer& buffer : declared) {
        std::set<std::uint64_t>& lengths = policy.buffer_lengths[buffer.uri];
        if (buffer.byte_length)
            lengths.insert(*buffer.byte_length);
    }

    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(&skip_image, nullptr);
    gltf.SetFsCallbacks({ &file_exists, &expand_file_path, &read_whole_file, &refuse_writing, &policy });

    tinygltf::Model model;
    std::string err;
    std::string warn;
    bool loaded = false;
    if (binary) {
        loaded = gltf.LoadBinaryFromMemory(
            &model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()), policy.base_dir);
    } else {
        // tinygltf's JSON parser needs at least one byte to look at.
        if (bytes.empty())
            fail("the file is empty");
        loaded = gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
            static_cast<unsigned int>(bytes.size()), policy.base_dir);
    }
    if (!policy.refused_uri.empty() && !loaded)
        fail("refused the external URI '" + printable(policy.refused_uri) + "': " + policy.refusal);
    // tinygltf's message would quote the URI with its newlines, which separate its messages.
    if (!policy.missing_uri.empty() && !loaded)
        fail("cannot load the external buffer '" + printable(policy.missing_uri)
            + "': no such file in the scene file's folder");
    if (!loaded)
        fail(err.empty() ? std::string("tinygltf could not load the file") : one_line(err));

    check_required_extensions(model);

    SceneFile scene;
    std::vector<std::string>& warnings = scene.warnings;
    if (!policy.refused_uri.empty())
        warnings.push_back("refused the external URI '" + printable(policy.refused_uri) + "': " + policy.refusal);
    if (!err.empty())
        warnings.push_back("tinygltf: " + one_line(err));
    warn = without_skipped_images(warn, policy.skipped_images);
    if (!warn.empty())
        warnings.push_back("tinygltf: " + one_line(warn));

    TriangleSoup& soup = scene.soup;
    soup.materials = convert_materials(model);
    int default_material = -1; // appended when a primitive needs it

    SkipCounts skipped;

    // First pass: decode every mesh the scene uses (once, however often it is instanced),
    // find the camera, and count the triangles before any is built.
    const std::vector<NodeInstance> instances = scene_nodes(model);
    std::vector<std::vector<DecodedPrimitive>> decoded_meshes(model.meshes.size());
    std::vector<char> is_decoded(model.meshes.size(), 0);
    std::size_t candidate_triangles = 0;
    DecodeBudget budget;
    for (const NodeInstance& instance : instances) {
        const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(instance.node)];
        if (node.camera >= 0 && !scene.camera)
            scene.camera = node_camera(model, instance, warnings);
        if (node.mesh < 0)
            continue;
        const auto mesh_index = static_cast<std::size_t>(node.mesh);
        if (mesh_index >= model.meshes.size())
            fail("node " + std::to_string(instance.node) + " uses mesh " + std::to_string(node.mesh)
                + ", which does not exist");
        if (!is_decoded[mesh_index]) {
            const tinygltf::Mesh& mesh = model.meshes[mesh_index];
            for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
                decoded_meshes[mesh_index].push_back(decode_primitive(model, mesh.primitives[p],
                    "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p), skipped, budget));
            is_decoded[mesh_index] = 1;
        }
        for (const DecodedPrimitive& primitive : decoded_meshes[mesh_index]) {
            if (primitive.triangles.size() > max_scene_triangles - candidate_triangles)
                fail("the scene has more than " + std::to_string(max_scene_triangles)
                    + " triangles, more than cglib accepts");
            candidate_triangles += primitive.triangles.size();
        }
    }

    // Second pass: the triangles in world space.
    soup.vertices.reserve(3 * candidate_triangles);
    soup.normals.reserve(3 * candidate_triangles);
    soup.material_ids.reserve(candidate_triangles);
    for (const NodeInstance& instance : instances) {
        const int mesh = model.nodes[static_cast<std::size_t>(instance.node)].mesh;
        if (mesh < 0)
            continue;
        for (const DecodedPrimitive& primitive : decoded_meshes[static_cast<std::size_t>(mesh)]) {
            int material_id = primitive.material;
            if (material_id < 0 || static_cast<std::size_t>(material_id) >= model.materials.size()) {
                if (material_id >= 0)
                    ++skipped.missing_materials;
                if (default_material < 0) {
                    default_material = static_cast<int>(soup.materials.size());
                    soup.materials.push_back(Material { "default", glm::vec3(0.8f) });
                }
                material_id = default_material;
            }
            instance_primitive(primitive, instance.world, material_id, soup, skipped);
        }
    }

    add_count_warning(warnings, skipped.non_finite, "triangles with NaN or infinite vertex positions skipped");
    add_count_warning(
        warnings, skipped.index_out_of_range, "triangles with vertex indices beyond the positions skipped");
    add_count_warning(warnings, skipped.degenerate, "triangles with zero area skipped");
    add_count_warning(warnings, skipped.trailing_indices, "indices after the last whole triangle ignored");
    add_count_warning(
        warnings, skipped.non_triangle_primitives, "point or line primitives skipped (only triangles are kept)");
    add_count_warning(warnings, skipped.primitives_without_positions, "primitives without POSITION skipped");
    add_count_warning(warnings, skipped.missing_materials,
        "primitive instances name a material that does not exist; they use the default material");
    add_count_warning(warnings, skipped.unusable_normal_accessors,
        "primitives have NORMAL data that does not match their positions; flat normals used");
    for (std::string& warning : warnings)
        warning = path + ": " + warning;
    return scene;
}

} // namespace

SceneFile load_scene(const std::string& path, const SceneLoadOptions& options)
{
    try {
        return load(path, options);
    } catch (const BadFile& e) {
        throw std::runtime_error(path + ": " + e.what());
    } catch (const std::bad_alloc&) {
        throw std::runtime_error(path + ": not enough memory to load the file");
    } catch (const std::runtime_error&) {
        throw;
    } catch (const std::exception& e) {
        // tinygltf's JSON parser may throw its own exceptions, which quote what it read.
        throw std::runtime_error(path + ": " + printable(e.what(), 4 * max_printable_length));
    }
}

} // namespace cglib
