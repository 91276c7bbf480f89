// The module libcglib_image_io.so: image files through OpenImageIO (see image_io_module.h).
#include "image_io_module.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <exception>
#include <string>

namespace {

using cglib::image_io_module::Pixels;

bool is_integer_format(OIIO::TypeDesc type)
{
    return type.basetype != OIIO::TypeDesc::FLOAT && type.basetype != OIIO::TypeDesc::HALF
        && type.basetype != OIIO::TypeDesc::DOUBLE;
}

std::string one_line(std::string text)
{
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
        text.pop_back();
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
}

// OpenImageIO keeps an error per thread; fetch it so the loader's own words reach the user.
std::string oiio_error(const std::string& fallback)
{
    const std::string text = one_line(OIIO::geterror());
    return text.empty() ? fallback : text;
}

std::string read(const std::string& path, const char* format, cglib::image_io_module::SizeCheck check, Pixels& out)
try {
    // The reader of `format` alone: ImageInput::open(path) would try every reader OpenImageIO
    // has on a file that its extension's reader refuses, among them readers of formats
    // cglib never checks (the Cineon reader leaks memory on a short file, for one).
    auto input = OIIO::ImageInput::create(format);
    if (!input)
        return std::string("cannot read image: OpenImageIO has no ") + format
            + " reader: " + oiio_error("unknown format");
    // PNG and TGA store colour unassociated with alpha; without this OpenImageIO would
    // multiply colour by alpha while reading, so a save and a load would not meet.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    OIIO::ImageSpec spec;
    if (!input->open(path, spec, config)) {
        const std::string problem = one_line(input->geterror());
        return "cannot read image: " + (problem.empty() ? oiio_error("unknown error") : problem);
    }
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return "image has no pixels (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ")";
    // read_image reads all `depth` slices of a volume image into the buffer, which holds one.
    if (spec.depth != 1)
        return "image is a volume of depth " + std::to_string(spec.depth) + "; only flat images are read";
    if (const std::string problem = check(spec.width, spec.height, spec.nchannels); !problem.empty())
        return problem;

    out.width = spec.width;
    out.height = spec.height;
    out.channels = spec.nchannels;
    out.integer_format = is_integer_format(spec.format);
    out.alpha_channel = spec.alpha_channel;
    out.data.resize(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
    if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out.data.data())) {
        const std::string problem = one_line(input->geterror());
        return "cannot read pixels: " + (problem.empty() ? oiio_error("unknown error") : problem);
    }
    input->close();
    return {};
} catch (const std::exception& e) {
    return std::string("cannot read image: ") + e.what();
}

std::string check_writable(const std::string& path)
try {
    if (!OIIO::ImageOutput::create(path))
        return "cannot write this format: " + oiio_error("unknown extension");
    return {};
} catch (const std::exception& e) {
    return std::string("cannot write this format: ") + e.what();
}

std::string write(const std::string& path, const std::string& file, int width, int height, int channels, bool has_alpha,
    bool eight_bit, const void* pixels)
try {
    auto output = OIIO::ImageOutput::create(path);
    if (!output)
        return "cannot write this format: " + oiio_error("unknown extension");
    const OIIO::TypeDesc type = eight_bit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
    OIIO::ImageSpec spec(width, height, channels, type);
    if (has_alpha)
        spec.alpha_channel = channels - 1;
    // The pixels are not premultiplied: without this OpenImageIO would divide colour by
    // alpha before writing a PNG (a pixel of 124 at alpha 0.5 would be stored as 247).
    if (eight_bit)
        spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!output->open(file, spec))
        return "cannot create file: " + output->geterror();
    if (!output->write_image(type, pixels) || !output->close())
        return "cannot write pixels: " + output->geterror();
    return {};
} catch (const std::exception& e) {
    return std::string("cannot write pixels: ") + e.what();
}

const cglib::image_io_module::Functions functions = { &read, &check_writable, &write };

} // namespace

const cglib::image_io_module::Functions* cglib_image_io_module_2()
{
    return &functions;
}
