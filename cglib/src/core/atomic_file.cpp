#include <cglib/core/atomic_file.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <cglib/core/platform.h>

namespace cglib {

std::string temporary_path_for(const std::string& path)
{
    static std::atomic<unsigned> counter { 0 };
    const std::filesystem::path target(path);
    std::filesystem::path temporary = target.parent_path();
    temporary /= "." + target.stem().string() + ".tmp" + std::to_string(platform::process_id()) + "-"
        + std::to_string(counter.fetch_add(1)) + target.extension().string();
    return temporary.string();
}

void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write)
{
    const std::string temporary = temporary_path_for(path);
    try {
        write(temporary);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw;
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw std::runtime_error(path + ": cannot write: " + error.message());
    }
}

} // namespace cglib
