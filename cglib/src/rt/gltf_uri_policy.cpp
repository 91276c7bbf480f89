// The glTF loader's policy for external URIs: tinygltf's file-system callbacks, which open
// only the declared buffers inside the glTF file's folder, and its image loader, which skips.
#include "gltf_loader.h"

#include <cglib/core/input_file.h>
#include <cglib/core/printable.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace cglib::gltf {

// =========================================================================================
// External URIs
// =========================================================================================
//
// tinygltf resolves a buffer or image URI by joining it to the base folder (and then to
// "."), and asks its file-system callbacks whether the result exists. cglib's callbacks see
// the joined path, recover the URI from it, and refuse it before any file is opened if it
// could name a file outside the glTF file's folder. The search in "." (the working
// folder) is never allowed.

namespace {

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

} // namespace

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

} // namespace cglib::gltf
