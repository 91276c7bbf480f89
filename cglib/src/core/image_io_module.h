// Internal to cglib: the interface between image_io.cpp and the module that reads and
// writes image files with OpenImageIO (image_io_oiio.cpp, libcglib_image_io.so). cglib
// loads the module on the first image file it reads or writes, so programs start without
// loading OpenImageIO's some 260 shared libraries. Module and library come from the same
// build; the version in the entry point's name keeps another build's module out.
#pragma once

#include <string>
#include <vector>

namespace cglib::image_io_module {

/// An image file's pixels as OpenImageIO read them: float, `channels` per pixel, row by row.
struct Pixels {
    int width = 0, height = 0, channels = 0;
    bool integer_format = false; ///< stored as integers (8-bit PNG, ...): colour is sRGB
    int alpha_channel = -1; ///< as the file declares it; -1 if none
    std::vector<float> data;
};

/// Asked with an image's size before any of its pixels are read or memory is set aside for
/// them: the problem in words if cglib will not take it, or an empty string.
using SizeCheck = std::string (*)(long long width, long long height, long long channels);

/// The module's functions. Each returns the problem in words (without the path), or an
/// empty string on success; none throws.
struct Functions {
    /// Reads the file with OpenImageIO's reader for `format` ("png", "jpeg", ...) and no
    /// other: cglib has checked what it can of the file for that format. `check` is asked
    /// before the pixels are read.
    std::string (*read)(const std::string& path, const char* format, SizeCheck check, Pixels& out);
    /// Empty if `path`'s extension names a format OpenImageIO writes.
    std::string (*check_writable)(const std::string& path);
    /// Writes `pixels` (8-bit codes or floats, `channels` per pixel, alpha the last one if
    /// `has_alpha`) into `file` in the format of `path`'s extension.
    std::string (*write)(const std::string& path, const std::string& file, int width, int height, int channels,
        bool has_alpha, bool eight_bit, const void* pixels);
};

} // namespace cglib::image_io_module

#if defined(_WIN32)
#define CGLIB_IMAGE_IO_EXPORT __declspec(dllexport)
#elif defined(__GNUC__)
#define CGLIB_IMAGE_IO_EXPORT __attribute__((visibility("default")))
#else
#define CGLIB_IMAGE_IO_EXPORT
#endif

/// The module's entry point: its functions. The version in the name keeps another build's
/// module out. Where the build links OpenImageIO into cglib (CGLIB_IMAGE_IO_MODULE off),
/// image_io.cpp calls it directly.
extern "C" CGLIB_IMAGE_IO_EXPORT const cglib::image_io_module::Functions* cglib_image_io_module_2();
#define CGLIB_IMAGE_IO_ENTRY "cglib_image_io_module_2"
