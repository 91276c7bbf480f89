/// \file
/// Portable Float Map (PFM) reading and writing. OpenImageIO 2.4 has no PFM writer and
/// fails badly on some malformed headers, so cglib parses the format itself.
///
/// The format: a text header "PF" (three channels) or "Pf" (one channel), white space,
/// width and height, white space, a scale whose sign gives the byte order (negative:
/// little endian, positive: big endian) and one white-space byte; then width x height
/// pixels of 32-bit floats, rows stored from the bottom row to the top row.
#pragma once

#include <cglib/core/image.h>

#include <string>

namespace cglib {

/// Byte order of the floats in a written PFM file.
enum class PfmByteOrder { LittleEndian, BigEndian };

/// Channels of a written PFM file.
enum class PfmChannels {
    Colour, ///< "PF": red, green and blue
    Grey, ///< "Pf": one channel, the red channel of the image (all three for a grey image)
};

/// Reads a PFM file. Grey files fill red, green and blue; alpha is 1. Extra bytes after the
/// pixel data are ignored. Throws `std::runtime_error` naming the file and the problem,
/// before anything is allocated for the pixels: not a regular file (a named pipe, a device
/// or a folder is refused without opening it), wrong magic, malformed or non-positive
/// sizes, a scale of 0 or not finite, a size above 2^28 pixels (also sizes whose product
/// would overflow), truncated pixel data, more memory than `image_memory_limit()` allows.
Image read_pfm(const std::string& path);

/// Writes `image` as a colour ("PF") or grey ("Pf") PFM in the given byte order, through
/// a temporary file that is renamed, so no partial file is ever left. Alpha is dropped.
/// Throws `std::runtime_error` naming the file on failure.
void write_pfm(const Image& image, const std::string& path, PfmByteOrder byte_order = PfmByteOrder::LittleEndian,
    PfmChannels channels = PfmChannels::Colour);

} // namespace cglib
