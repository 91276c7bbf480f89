// Internal to the fuzz targets: each input becomes a file, since cglib's readers read files.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace cglib_fuzz {

/// Where a target stores a sum over what it read, so the compiler keeps the reads.
inline volatile float sink = 0.0f;

/// A folder of this process's own for its input files (several fuzzers may run at once).
inline const std::filesystem::path& work_dir()
{
    static const std::filesystem::path dir = [] {
        auto path = std::filesystem::temp_directory_path() / ("cglib_fuzz_" + std::to_string(::getpid()));
        std::filesystem::create_directories(path);
        return path;
    }();
    return dir;
}

/// Writes the input to `name` in the work folder and returns its path.
inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size)
{
    const std::string path = (work_dir() / name).string();
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

} // namespace cglib_fuzz
