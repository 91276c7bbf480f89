// Image::load and Image::save: OpenImageIO for most formats, through the module
// libcglib_image_io.so that is loaded on first use (image_io_module.h); cglib's own PFM
// code for .pfm.
#include <cglib/core/image.h>

#include <cglib/core/atomic_file.h>
#include <cglib/core/pfm.h>
#include <cglib/core/srgb8.h>

#include "image_io_module.h"

#include <dlfcn.h>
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

// The module, loaded once. It is looked for beside the running program as installed
// (bin/ and lib/), where this build made it, and then by the dynamic linker (the library
// path, and the run path the installed package gives the programs that link cglib).
struct LoadedModule {
    const cglib::image_io_module::Functions* functions = nullptr;
    std::string problem; // why it is missing
};

LoadedModule load_module()
{
    std::vector<std::string> candidates;
    std::error_code error;
    const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error)
        candidates.push_back((program.parent_path() / CGLIB_IMAGE_IO_FROM_BINDIR / CGLIB_IMAGE_IO_FILE).string());
    candidates.push_back(CGLIB_IMAGE_IO_BUILD_PATH);
    candidates.push_back(CGLIB_IMAGE_IO_FILE);
    std::string problem;
    for (const std::string& candidate : candidates) {
        const bool bare_name = candidate.find('/') == std::string::npos;
        if (!bare_name && !std::filesystem::exists(candidate, error))
            continue;
        void* module = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        void* entry = module ? ::dlsym(module, CGLIB_IMAGE_IO_ENTRY) : nullptr;
        if (entry)
            return {reinterpret_cast<const cglib::image_io_module::Functions* (*)()>(entry)(), {}};
        if (module || !bare_name) // a file that is there but does not load says why
            problem = ::dlerror();
    }
    return {nullptr, problem};
}

// The module, or an error naming the file `path` and what could not be done with it.
const cglib::image_io_module::Functions& image_io(const std::string& path, const std::string& action)
{
    static const LoadedModule module = load_module();
    if (!module.functions)
        fail(path, action + ": " + (module.problem.empty()
                                        ? "the module " CGLIB_IMAGE_IO_FILE " (OpenImageIO) is not beside the program, "
                                          "in " CGLIB_IMAGE_IO_BUILD_PATH " or on the library path"
                                        : module.problem));
    return *module.functions;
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

    const cglib::image_io_module::Functions& io = image_io(path, "cannot read image");
    cglib::image_io_module::Pixels spec;
    {
        const SilencedStderr silenced;
        if (const std::string problem = io.read(path, max_pixels, spec); !problem.empty())
            fail(path, problem);
    }
    const std::vector<float>& data = spec.data;

    const int channels = spec.channels;
    const bool srgb = spec.integer_format;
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

    const cglib::image_io_module::Functions& io = image_io(path, "cannot write image");
    if (const std::string problem = io.check_writable(path); !problem.empty())
        fail(path, problem);
    // 8-bit formats hold sRGB; JPEG and HDR have no alpha channel.
    const bool eight_bit = ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tga" || ext == ".bmp";
    const bool has_alpha = !(ext == ".jpg" || ext == ".jpeg" || ext == ".hdr" || ext == ".bmp");
    const int channels = has_alpha ? 4 : 3;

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
        const void* pixels = eight_bit ? static_cast<const void*>(bytes.data()) : static_cast<const void*>(floats.data());
        if (const std::string problem = io.write(path, temporary, m_width, m_height, channels, has_alpha, eight_bit, pixels);
            !problem.empty())
            fail(path, problem);
    });
}
