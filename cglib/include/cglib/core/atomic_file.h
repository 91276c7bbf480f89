/// \file
/// Internal to cglib: writing a file so that it appears complete or not at all.
#pragma once

#include <functional>
#include <string>

namespace cglib {

/// A temporary path in the same folder as `path` (so a rename stays on one file system)
/// that keeps `path`'s extension, for writers that choose the format by extension.
std::string temporary_path_for(const std::string& path);

/// Calls `write(temporary)` and renames the temporary file to `path` when it returns. If
/// `write` throws or the rename fails, the temporary file is removed and an exception whose
/// message names `path` propagates; an existing file at `path` is then left untouched.
void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write);

} // namespace cglib
