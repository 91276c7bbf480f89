// SHA-256 of bytes and files (FIPS 180-4): the key of the grader's cache, which must not
// mistake one submission for another even when a student tries to make it do so.
#pragma once

#include <filesystem>
#include <string>

namespace grade {

/// The SHA-256 of `bytes`, as 64 lower-case hex digits.
std::string sha256_hex(const std::string& bytes);

/// The SHA-256 of a file's bytes. Throws std::runtime_error naming the file if it cannot be
/// read.
std::string sha256_of_file(const std::filesystem::path& file);

} // namespace grade
