// Outputs written all or nothing, and the report's formatting (see jobs/batch.h).
#include <cglib/jobs/batch.h>

#include <cglib/core/platform.h>

#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace cglib::jobs {
namespace {

constexpr std::string_view staging_prefix = ".cg-staging-";

/// Removes the staging folders in `folder` that runs left behind when they were killed:
/// folders named exactly ".cg-staging-PID" (PID in decimal, as `write_outputs` names them)
/// whose process no longer runs. A file or link of that name, another name, and the
/// folder of a process that still runs (or may) are left alone.
void remove_stale_staging_folders(const std::filesystem::path& folder)
{
    namespace fs = std::filesystem;
    std::error_code error;
    std::vector<fs::path> stale;
    for (fs::directory_iterator entry(folder, error), end; !error && entry != end; entry.increment(error)) {
        const std::string name = entry->path().filename().string();
        if (name.compare(0, staging_prefix.size(), staging_prefix) != 0)
            continue;
        // Process ids have at most seven digits on Linux; nine fit in an unsigned long everywhere.
        const std::string digits = name.substr(staging_prefix.size());
        if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
            continue;
        const unsigned long pid = std::stoul(digits);
        std::error_code type_error;
        const bool is_folder = entry->symlink_status(type_error).type() == fs::file_type::directory;
        if (std::to_string(pid) == digits && is_folder && !cglib::platform::process_is_running(pid))
            stale.push_back(entry->path());
    }
    // An old folder that cannot be removed stands in no one's way: this run stages in its own.
    for (const fs::path& path : stale)
        fs::remove_all(path, error);
}

} // namespace

void write_outputs(const std::string& folder_name, const std::vector<Output>& outputs)
{
    namespace fs = std::filesystem;
    const fs::path folder = folder_name;
    std::error_code error;
    fs::create_directories(folder, error);
    if (error || !fs::is_directory(folder, error))
        throw std::runtime_error(folder.string() + ": cannot create the output folder"
            + (error ? ": " + error.message() : std::string(": a file of that name is in the way")));

    remove_stale_staging_folders(folder);
    const fs::path staging = folder / (std::string(staging_prefix) + std::to_string(cglib::platform::process_id()));
    std::error_code ignored;
    std::vector<fs::path> placed;
    try {
        throw_if_interrupted();
        fs::create_directories(staging, error);
        if (error)
            throw std::runtime_error(folder.string() + ": cannot write into the output folder: " + error.message());
        for (const Output& output : outputs) {
            const fs::path path = staging / output.file_name;
            if (output.text) {
                std::ofstream file(path, std::ios::binary);
                file << *output.text;
                file.close();
                if (!file)
                    throw std::runtime_error((folder / output.file_name).string() + ": cannot write the text file");
            } else {
                output.image.save(path.string());
            }
            throw_if_interrupted();
        }
        for (const Output& output : outputs)
            if (fs::is_directory(folder / output.file_name, ignored))
                throw std::runtime_error(
                    (folder / output.file_name).string() + ": is a folder, cannot write the image there");
        for (const Output& output : outputs) {
            fs::rename(staging / output.file_name, folder / output.file_name, error);
            if (error)
                throw std::runtime_error((folder / output.file_name).string() + ": cannot write: " + error.message());
            placed.push_back(folder / output.file_name);
        }
    } catch (...) {
        for (const fs::path& file : placed)
            fs::remove(file, ignored);
        fs::remove_all(staging, ignored);
        throw;
    }
    fs::remove_all(staging, ignored);
}

void check_output_folder(const std::string& folder_name)
{
    namespace fs = std::filesystem;
    const fs::path folder = folder_name;
    std::error_code error;
    // The folder, or the part of its path where write_outputs would start creating folders.
    fs::path existing = folder;
    while (!existing.empty() && !fs::exists(existing, error))
        existing = existing.parent_path();
    if (existing.empty())
        existing = ".";
    if (!fs::is_directory(existing, error)) {
        if (existing == folder)
            throw std::runtime_error(folder.string() + ": cannot write the results there: it is a file, not a folder");
        throw std::runtime_error(
            folder.string() + ": cannot create the output folder: " + existing.string() + " is a file, not a folder");
    }
    // Permissions alone do not tell (read-only file systems, access control lists): try it.
    const fs::path probe = existing / (".cg-probe-" + std::to_string(cglib::platform::process_id()));
    const bool made = fs::create_directory(probe, error);
    if (error)
        throw std::runtime_error(folder.string() + ": cannot "
            + (existing == folder ? std::string("write into the output folder")
                                  : "create the output folder in " + existing.string())
            + ": " + error.message());
    if (made)
        fs::remove(probe, error);
}

std::string format(const char* pattern, ...)
{
    std::va_list arguments;
    va_start(arguments, pattern);
    std::va_list copy;
    va_copy(copy, arguments);
    const int size = std::vsnprintf(nullptr, 0, pattern, copy);
    va_end(copy);
    std::string text(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
    if (size > 0)
        std::vsnprintf(text.data(), text.size() + 1, pattern, arguments);
    va_end(arguments);
    return text;
}

} // namespace cglib::jobs
