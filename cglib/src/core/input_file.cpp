#include <cglib/core/input_file.h>

#include <cglib/core/platform.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace cglib {

std::string regular_file_problem(const std::string& path)
{
    if (path.empty())
        return "no such file (the name is empty)";
    // The directory entry, not the file: opening a named pipe for reading blocks until a
    // writer comes.
    const platform::FileStatus status = platform::file_status(path);
    using Kind = platform::FileStatus::Kind;
    switch (status.kind) {
    case Kind::regular:
        return "";
    case Kind::folder:
        return "is a folder, not a regular file";
    case Kind::named_pipe:
        return "is a named pipe, not a regular file";
    case Kind::character_device:
        return "is a character device, not a regular file";
    case Kind::block_device:
        return "is a block device, not a regular file";
    case Kind::socket:
        return "is a socket, not a regular file";
    case Kind::other:
        return "is not a regular file";
    case Kind::missing:
        return "no such file";
    case Kind::unknown:
        break;
    }
    return "cannot be examined: " + status.problem;
}

void require_regular_file(const std::string& path)
{
    if (const std::string problem = regular_file_problem(path); !problem.empty())
        throw std::runtime_error(path + ": " + problem);
}

std::uint64_t regular_file_size(const std::string& path)
{
    require_regular_file(path);
    const platform::FileStatus status = platform::file_status(path);
    if (status.kind == platform::FileStatus::Kind::missing || status.kind == platform::FileStatus::Kind::unknown)
        throw std::runtime_error(path + ": cannot be examined: " + status.problem);
    return status.size;
}

std::uint64_t physical_memory_bytes()
{
    return platform::physical_memory_bytes(); // 0 if unknown: only the readers' own size limits apply
}

std::uint64_t image_memory_limit()
{
    std::uint64_t limit = physical_memory_bytes();
    if (const char* text = std::getenv("CGLIB_MAX_IMAGE_BYTES"); text && *text) {
        const std::uint64_t lowered = parse_byte_count("CGLIB_MAX_IMAGE_BYTES", text);
        if (limit == 0 || lowered < limit)
            limit = lowered;
    }
    return limit;
}

std::string image_memory_problem(const std::string& what, std::uint64_t bytes)
{
    const std::uint64_t limit = image_memory_limit();
    if (limit == 0 || bytes <= limit)
        return "";
    const bool lowered = limit != physical_memory_bytes();
    return "decoding " + what + " needs " + describe_bytes(bytes) + ", more than "
        + (lowered ? "the " + describe_bytes(limit) + " that CGLIB_MAX_IMAGE_BYTES allows"
                   : "the " + describe_bytes(limit) + " of memory this machine has");
}

std::uint64_t parse_byte_count(const std::string& name, const std::string& text)
{
    auto malformed = [&]() {
        return std::runtime_error(
            name + ": '" + text + "' is not a byte count (digits, optionally followed by K, M, G or T)");
    };
    std::size_t digits = 0;
    std::uint64_t value = 0;
    while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits]))) {
        const unsigned digit = static_cast<unsigned>(text[digits] - '0');
        if (value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10)
            throw std::runtime_error(name + ": '" + text + "' does not fit in 64 bits");
        value = value * 10 + digit;
        ++digits;
    }
    if (digits == 0)
        throw malformed();
    std::string unit = text.substr(digits);
    for (char& c : unit)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    int shift = 0;
    if (!unit.empty()) {
        const std::string prefixes = "KMGT";
        const std::size_t at = prefixes.find(unit[0]);
        const std::string rest = unit.substr(1);
        if (at == std::string::npos || !(rest.empty() || rest == "B" || rest == "IB"))
            throw malformed();
        shift = 10 * static_cast<int>(at + 1);
    }
    if (shift > 0 && value > (std::numeric_limits<std::uint64_t>::max() >> shift))
        throw std::runtime_error(name + ": '" + text + "' does not fit in 64 bits");
    return value << shift;
}

std::string describe_bytes(std::uint64_t bytes)
{
    if (bytes < 1024)
        return std::to_string(bytes) + " bytes";
    const char* units[] = { "KiB", "MiB", "GiB", "TiB", "PiB", "EiB" };
    double value = static_cast<double>(bytes) / 1024.0;
    int unit = 0;
    while (value >= 1024.0 && unit < 5) {
        value /= 1024.0;
        ++unit;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
    return text;
}

} // namespace cglib
