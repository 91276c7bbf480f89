/// \file
/// Internal to cglib: what an input file may make a reader do, checked before it does it.
/// A reader that opens a named pipe waits for a writer that may never come, one that opens
/// /dev/zero never reaches the end, and a header that claims a huge image would make the
/// reader allocate memory the machine does not have. The readers of images, PFM files and
/// scenes call these first and throw the problem as "PATH: problem".
#pragma once

#include <cstdint>
#include <string>

namespace cglib {

/// Why `path` may not be read as an input file, as words that follow the path ("no such
/// file", "is a named pipe, not a regular file", "is a folder, not a regular file",
/// "is a character device, not a regular file", ...), or "" if it names a regular file.
/// Symbolic links are followed. Looks only at the directory entry: never opens the file.
std::string regular_file_problem(const std::string& path);

/// Throws `std::runtime_error` "PATH: problem" unless `path` names a regular file.
void require_regular_file(const std::string& path);

/// The size of the regular file `path` in bytes (see `require_regular_file`).
std::uint64_t regular_file_size(const std::string& path);

/// The machine's physical memory in bytes, or 0 where the system does not tell.
std::uint64_t physical_memory_bytes();

/// The most bytes that decoding one image may allocate: the physical memory, or less if
/// the environment variable CGLIB_MAX_IMAGE_BYTES (a byte count, see `parse_byte_count`)
/// says less; 0 if neither is known. Throws `std::runtime_error` if the variable is
/// malformed.
std::uint64_t image_memory_limit();

/// "" if decoding `what` (e.g. "a 30000x30000 image with 4 channels"), which needs `bytes`
/// of memory, stays within `image_memory_limit()`; otherwise the problem in words.
std::string image_memory_problem(const std::string& what, std::uint64_t bytes);

/// A byte count as a person writes it: digits, optionally followed by K, M, G or T
/// (powers of 1024, "KiB" and "KB" also accepted), e.g. "2147483648" or "2G". Throws
/// `std::runtime_error` "NAME: 'TEXT' is not a byte count ..." otherwise, or if the count
/// does not fit in 64 bits.
std::uint64_t parse_byte_count(const std::string& name, const std::string& text);

/// `bytes` for a message: "300.0 MiB", "2.0 GiB", "512 bytes".
std::string describe_bytes(std::uint64_t bytes);

} // namespace cglib
