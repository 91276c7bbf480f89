// Writing a file whole or not at all (instructors only): the grader's reports, cache records
// and feedback files, which another program or another job may read at any time.
#pragma once

#include <filesystem>
#include <string>

namespace grade {

/// Writes `text` to a temporary file beside `file` and renames it into place. The temporary
/// name is this writer's own (host, process, thread), as jobs on several nodes may write the
/// same name at once. Throws std::runtime_error naming the file when it cannot be written.
void write_atomically(const std::filesystem::path& file, const std::string& text);

} // namespace grade
