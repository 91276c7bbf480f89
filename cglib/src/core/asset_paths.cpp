#include <cglib/core/asset_paths.h>

#include <cglib/core/platform.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace cglib {
namespace fs = std::filesystem;

namespace {

bool is_folder(const fs::path& path)
{
    std::error_code error;
    return fs::is_directory(path, error);
}

} // namespace

std::string assets_dir()
{
    if (const char* from_environment = std::getenv("CGLIB_ASSETS")) {
        if (!is_folder(from_environment))
            throw std::runtime_error(std::string(from_environment) + ": CGLIB_ASSETS is not a folder");
        return from_environment;
    }
    const fs::path executable = platform::executable_path();
    if (!executable.empty())
        for (fs::path folder = executable.parent_path(); !folder.empty(); folder = folder.parent_path()) {
            if (is_folder(folder / "assets"))
                return (folder / "assets").string();
            if (folder == folder.root_path())
                break;
        }
    const fs::path source_assets = fs::path(CGLIB_SOURCE_DIR) / "assets";
    if (is_folder(source_assets))
        return source_assets.string();
    throw std::runtime_error("cannot find the assets folder; set CGLIB_ASSETS to it");
}

std::string asset_path(const std::string& name)
{
    return (fs::path(assets_dir()) / name).string();
}

std::string default_output_dir()
{
    return (fs::path(assets_dir()).parent_path() / "assignment_images").string();
}

} // namespace cglib
