/// \file
/// Where the framework finds its shipped files, wherever `cg` is started from.
#pragma once

#include <string>

namespace cglib {

/// The project's `assets/` folder: `$CGLIB_ASSETS` if set, else the first `assets/` found
/// beside or above the running executable, else the source tree cglib was built from.
/// Throws `std::runtime_error` if none exists.
std::string assets_dir();

/// The path of a shipped file, e.g. `asset_path("astronaut.png")`.
std::string asset_path(const std::string& name);

/// `assignment_images/` beside the assets folder: where batch mode writes by default.
std::string default_output_dir();

} // namespace cglib
