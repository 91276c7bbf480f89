// Image::load and Image::save: OpenImageIO for most formats, cglib's own PFM code for .pfm.
#include <cglib/core/image.h>

#include <cglib/core/atomic_file.h>
#include <cglib/core/pfm.h>
#include <cglib/core/srgb8.h>

#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// Images larger than this are refused before any pixel memory is allocated.
constexpr long long max_pixels = 1LL << 28;

[[noreturn]] void fail(const std::string& path, const std::string& problem)
{
    throw std::runtime_error(path + ": " + problem);
}

std::string lower_extension(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

bool is_integer_format(OIIO::TypeDesc type)
{
    return type.basetype != OIIO::TypeDesc::FLOAT && type.basetype != OIIO::TypeDesc::HALF &&
           type.basetype != OIIO::TypeDesc::DOUBLE;
}

// OpenImageIO keeps an error per thread; fetch it so the loader's own words reach the user.
std::string oiio_error(const std::string& fallback)
{
    std::string text = OIIO::geterror();
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
        text.pop_back();
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text.empty() ? fallback : text;
}

// libpng, inside OpenImageIO's PNG reader, prints its error text straight to stderr and
// also hands it to OpenImageIO, whose message reaches the caller in the exception. While
// this guard lives, stderr goes to /dev/null, so a broken file yields one message, not two.
class SilencedStderr
{
public:
    SilencedStderr() : m_lock(mutex())
    {
        std::fflush(stderr);
        m_saved = ::dup(STDERR_FILENO);
        const int null_device = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
        if (m_saved >= 0 && null_device >= 0)
            ::dup2(null_device, STDERR_FILENO);
        if (null_device >= 0)
            ::close(null_device);
    }
    ~SilencedStderr()
    {
        std::fflush(stderr);
        if (m_saved >= 0) {
            ::dup2(m_saved, STDERR_FILENO);
            ::close(m_saved);
        }
    }
    SilencedStderr(const SilencedStderr&) = delete;
    SilencedStderr& operator=(const SilencedStderr&) = delete;

private:
    static std::mutex& mutex()
    {
        static std::mutex m;
        return m;
    }
    std::lock_guard<std::mutex> m_lock;
    int m_saved = -1;
};

} // namespace

Image Image::load(const std::string& path)
{
    std::error_code error;
    if (!std::filesystem::exists(path, error))
        fail(path, "no such file");
    if (std::filesystem::is_directory(path, error))
        fail(path, "is a folder, not an image file");
    if (lower_extension(path) == ".pfm")
        return cglib::read_pfm(path);

    const SilencedStderr silenced;
    // PNG and TGA store colour unassociated with alpha; without this OpenImageIO would
    // multiply colour by alpha while reading, so a save and a load would not meet.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto input = OIIO::ImageInput::open(path, &config);
    if (!input)
        fail(path, "cannot read image: " + oiio_error("unknown format"));
    const OIIO::ImageSpec spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        fail(path, "image has no pixels (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ")");
    if (static_cast<long long>(spec.width) * spec.height > max_pixels)
        fail(path, "image of " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                       " pixels exceeds the limit of 2^28 pixels");

    const int channels = spec.nchannels;
    std::vector<float> data(static_cast<size_t>(spec.width) * spec.height * channels);
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data())) {
        std::string problem = input->geterror();
        std::replace(problem.begin(), problem.end(), '\n', ' ');
        fail(path, "cannot read pixels: " + (problem.empty() ? oiio_error("unknown error") : problem));
    }
    input->close();

    const bool srgb = is_integer_format(spec.format);
    const int alpha = spec.alpha_channel >= 0 ? spec.alpha_channel : (channels == 2 || channels >= 4 ? channels - 1 : -1);
    Image image(spec.width, spec.height);
    for (size_t i = 0; i < image.m_pixels.size(); ++i) {
        const float* p = data.data() + i * channels;
        auto colour = [&](int c) { return srgb ? cglib::srgb_to_linear(p[c]) : p[c]; };
        glm::vec4 value;
        if (channels < 3) {
            const float grey = colour(0);
            value = glm::vec4(grey, grey, grey, 1.0f);
        } else {
            value = glm::vec4(colour(0), colour(1), colour(2), 1.0f);
        }
        if (alpha >= 0)
            value.a = p[alpha];
        image.m_pixels[i] = value;
    }
    return image;
}

void Image::save(const std::string& path) const
{
    if (empty())
        fail(path, "cannot write an empty image");
    const std::string ext = lower_extension(path);
    if (ext == ".pfm") {
        cglib::write_pfm(*this, path);
        return;
    }

    auto output = OIIO::ImageOutput::create(path);
    if (!output)
        fail(path, "cannot write this format: " + oiio_error("unknown extension"));
    // 8-bit formats hold sRGB; JPEG and HDR have no alpha channel.
    const bool eight_bit = ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tga" || ext == ".bmp";
    const bool has_alpha = !(ext == ".jpg" || ext == ".jpeg" || ext == ".hdr" || ext == ".bmp");
    const int channels = has_alpha ? 4 : 3;

    OIIO::ImageSpec spec(m_width, m_height, channels, eight_bit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
    if (has_alpha)
        spec.alpha_channel = 3;
    // The pixels are not premultiplied: without this OpenImageIO would divide colour by
    // alpha before writing a PNG (a pixel of 124 at alpha 0.5 would be stored as 247).
    if (eight_bit)
        spec.attribute("oiio:UnassociatedAlpha", 1);
    std::vector<unsigned char> bytes;
    std::vector<float> floats;
    if (eight_bit) {
        bytes.resize(m_pixels.size() * channels);
        for (size_t i = 0; i < m_pixels.size(); ++i)
            for (int c = 0; c < channels; ++c)
                bytes[i * channels + c] = c < 3 ? cglib::linear_to_srgb8(m_pixels[i][c]) : cglib::unit_to_8bit(m_pixels[i][c]);
    } else {
        floats.resize(m_pixels.size() * channels);
        for (size_t i = 0; i < m_pixels.size(); ++i)
            for (int c = 0; c < channels; ++c)
                floats[i * channels + c] = m_pixels[i][c];
    }

    cglib::write_atomically(path, [&](const std::string& temporary) {
        if (!output->open(temporary, spec))
            fail(path, "cannot create file: " + output->geterror());
        const bool ok = eight_bit ? output->write_image(OIIO::TypeDesc::UINT8, bytes.data())
                                  : output->write_image(OIIO::TypeDesc::FLOAT, floats.data());
        if (!ok || !output->close())
            fail(path, "cannot write pixels: " + output->geterror());
    });
}
