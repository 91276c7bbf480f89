// cg: the exercise's program. Without arguments it opens the viewer; with --gauss (and
// later --fourier, --bvh) it runs batch jobs that write into assignment_images/.
//
// Sections: command line · task 1 batch job (gauss) · task 3 batch job (fourier) · viewer · main
//
// Exit status: 0 success, 1 bad input (one line naming the file and the problem), 2 usage.
#include <cglib/core/asset_paths.h>
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/fft.h>
#include <cglib/core/image.h>
#include <cglib/core/kernel_arguments.h>
#include <cglib/core/parallel.h>
#ifdef CGLIB_HAVE_VIEWER
#include <cglib/gui/viewer.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

// =========================================================================================
// Command line
// =========================================================================================

/// A user error in the command line: reported with the usage text, exit status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Which implementation --fourier runs.
enum class FourierMethod { DFT, FFT };

struct Options {
    bool gauss = false;
    bool fourier = false;
    bool help = false;
    std::string output_dir; // empty: the project's assignment_images/
    std::string image;      // empty: the shipped image
    std::optional<float> sigma;
    std::optional<int> kernel_size;
    Image::WrapMode wrap = Image::CLAMP;
    int threads = 0; // 0: all hardware threads
    std::string spectrum; // empty: the shipped assets/mystery.pfm
    FourierMethod method = FourierMethod::DFT;
    std::string screenshot; // the viewer: save the framebuffer here and exit
    std::string scene;      // the viewer: the scene to show
    std::string input;      // the viewer: the scene's input file
    std::optional<double> decades; // the viewer: the Fourier amplitude's scale
};

const char* const usage_text =
    "usage: cg [JOB...] [OPTION...]\n"
    "Without a job, cg opens the interactive viewer.\n"
    "\n"
    "Jobs (several may be combined; results go to assignment_images/):\n"
    "  --gauss               task 1: Gaussian filter, 2D and separable, for the sheet's\n"
    "                        settings (sigma 5 with 9x9, sigma 10 with 49x49)\n"
    "  --fourier             task 3: reconstruct the image of a Fourier spectrum, writes\n"
    "                        reconstruction.png, amplitude.png and phase.png\n"
    "\n"
    "Options:\n"
    "  --output-dir DIR      write results into DIR instead of assignment_images/\n"
    "  --threads N           worker threads (default: all hardware threads)\n"
    "  --image FILE          --gauss: the image to filter (default: assets/astronaut.png)\n"
    "  --sigma S             --gauss: one custom setting with standard deviation S (pixels)\n"
    "  --kernel-size K       --gauss: kernel size, odd (default with --sigma: 2*ceil(3S)+1)\n"
    "  --wrap MODE           --gauss: zero, clamp or repeat (default: clamp)\n"
    "  --spectrum FILE       --fourier: the spectrum, R real and G imaginary part\n"
    "                        (default: assets/mystery.pfm)\n"
    "  --method M            --fourier: dft (the exercise's DiscreteFourier2D::transform,\n"
    "                        the default) or fft (the framework's fast transform)\n"
    "  --help                show this text\n"
    "\n"
    "Viewer (without a job; --sigma, --kernel-size and --wrap set the Gauss panel,\n"
    "--spectrum and --method the Fourier panel):\n"
    "  --scene NAME          show scene NAME: Gauss or Fourier\n"
    "  --image NAME          show image NAME of the scene; Gauss: original, sigma5_9x9_2d,\n"
    "                        sigma5_9x9_separable, sigma10_49x49_2d, sigma10_49x49_separable,\n"
    "                        custom_2d, custom_separable (custom: --sigma, --kernel-size);\n"
    "                        Fourier: reconstruction, amplitude, phase\n"
    "  --input FILE          Gauss: the image to filter (default: assets/astronaut.png)\n"
    "  --decades D           Fourier amplitude: decades from white to black (default 5)\n"
    "  --screenshot FILE     render until the picture is complete, save the window as PNG\n"
    "                        FILE (top row first) and exit; needs --scene\n";

int parse_int(const std::string& flag, const std::string& text)
{
    size_t used = 0;
    int value = 0;
    try {
        value = std::stoi(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size())
        throw UsageError(flag + " expects an integer, got '" + text + "'");
    return value;
}

float parse_float(const std::string& flag, const std::string& text)
{
    size_t used = 0;
    float value = 0.0f;
    try {
        value = std::stof(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size())
        throw UsageError(flag + " expects a number, got '" + text + "'");
    return value;
}

Image::WrapMode parse_wrap(const std::string& text)
{
    if (text == "zero")
        return Image::ZERO;
    if (text == "clamp")
        return Image::CLAMP;
    if (text == "repeat")
        return Image::REPEAT;
    throw UsageError("--wrap expects zero, clamp or repeat, got '" + text + "'");
}

FourierMethod parse_method(const std::string& text)
{
    if (text == "dft")
        return FourierMethod::DFT;
    if (text == "fft")
        return FourierMethod::FFT;
    throw UsageError("--method expects dft or fft, got '" + text + "'");
}

Options parse_command_line(int argc, char** argv)
{
    Options options;
    const std::map<std::string, bool*> switches = {
        {"--gauss", &options.gauss},
        {"--fourier", &options.fourier},
        {"--help", &options.help},
    };
    const std::map<std::string, std::function<void(const std::string&)>> valued = {
        {"--output-dir", [&](const std::string& v) { options.output_dir = v; }},
        {"--image", [&](const std::string& v) { options.image = v; }},
        {"--sigma", [&](const std::string& v) { options.sigma = parse_float("--sigma", v); }},
        {"--kernel-size", [&](const std::string& v) { options.kernel_size = parse_int("--kernel-size", v); }},
        {"--wrap", [&](const std::string& v) { options.wrap = parse_wrap(v); }},
        {"--screenshot", [&](const std::string& v) { options.screenshot = v; }},
        {"--scene", [&](const std::string& v) { options.scene = v; }},
        {"--input", [&](const std::string& v) { options.input = v; }},
        {"--decades", [&](const std::string& v) {
             options.decades = parse_float("--decades", v);
             if (!(*options.decades > 0.0) || !std::isfinite(*options.decades))
                 throw UsageError("--decades expects a number > 0, got '" + v + "'");
         }},
        {"--spectrum", [&](const std::string& v) { options.spectrum = v; }},
        {"--method", [&](const std::string& v) { options.method = parse_method(v); }},
        {"--threads", [&](const std::string& v) {
             options.threads = parse_int("--threads", v);
             if (options.threads < 1)
                 throw UsageError("--threads expects a count >= 1, got '" + v + "'");
         }},
    };

    for (int i = 1; i < argc; ++i) {
        std::string flag = argv[i];
        std::optional<std::string> value;
        if (const size_t equals = flag.find('='); flag.rfind("--", 0) == 0 && equals != std::string::npos) {
            value = flag.substr(equals + 1);
            flag = flag.substr(0, equals);
        }
        if (const auto s = switches.find(flag); s != switches.end()) {
            if (value)
                throw UsageError(flag + " takes no value");
            *s->second = true;
        } else if (const auto v = valued.find(flag); v != valued.end()) {
            if (!value) {
                if (i + 1 >= argc)
                    throw UsageError(flag + " needs a value");
                value = argv[++i];
            }
            v->second(*value);
        } else {
            throw UsageError("unknown option '" + flag + "'");
        }
    }

    const bool batch = options.gauss || options.fourier;
    if (batch && (!options.screenshot.empty() || !options.input.empty() || options.decades))
        throw UsageError("--screenshot, --input and --decades are for the viewer, which runs without a job");
    if (options.kernel_size && !options.sigma)
        throw UsageError("--kernel-size needs --sigma");
    if (options.sigma) {
        try {
            options.kernel_size = options.kernel_size.value_or(cglib::gaussian_kernel_size(*options.sigma));
            cglib::check_gaussian_kernel_arguments(*options.kernel_size, *options.sigma);
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--sigma/--kernel-size: ") + error.what());
        }
    }
    return options;
}

/// Images a job made, written only after every job has succeeded.
using Outputs = std::vector<std::pair<std::string, Image>>;

double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// =========================================================================================
// Task 1 batch job: --gauss
// =========================================================================================

struct GaussSetting {
    float sigma;
    int kernel_size;
};

std::string setting_name(const GaussSetting& setting)
{
    std::ostringstream name;
    name << "sigma" << setting.sigma << "_" << setting.kernel_size << "x" << setting.kernel_size;
    return name.str();
}

float max_difference(const Image& a, const Image& b)
{
    float difference = 0.0f;
    for (size_t i = 0; i < a.pixels().size(); ++i)
        for (int c = 0; c < 4; ++c)
            difference = std::max(difference, std::abs(a.pixels()[i][c] - b.pixels()[i][c]));
    return difference;
}

Outputs gauss(const Options& options)
{
    const std::string path = options.image.empty() ? cglib::asset_path("astronaut.png") : options.image;
    const Image original = Image::load(path);

    // The sheet's figure 1: sigma 5 with a 9x9 kernel, sigma 10 with 49x49.
    std::vector<GaussSetting> settings = {{5.0f, 9}, {10.0f, 49}};
    if (options.sigma)
        settings = {{*options.sigma, *options.kernel_size}};

    Outputs outputs;
    outputs.emplace_back("gauss_original.png", original);
    std::printf("Gauss: %s (%dx%d), %d thread(s)\n", path.c_str(), original.width(), original.height(),
                cglib::thread_count());
    std::printf("%-18s %-10s %10s %16s\n", "setting", "method", "time [ms]", "max |2D - sep|");
    for (const GaussSetting& setting : settings) {
        auto start = std::chrono::steady_clock::now();
        const Image filtered_2d = original.filter(Image::create_gaussian_kernel_2d(setting.kernel_size, setting.sigma),
                                                  setting.kernel_size, options.wrap);
        const double time_2d = seconds_since(start);
        start = std::chrono::steady_clock::now();
        const Image separable =
            original.filter_separable(Image::create_gaussian_kernel_1d(setting.kernel_size, setting.sigma), options.wrap);
        const double time_separable = seconds_since(start);
        const float difference = max_difference(filtered_2d, separable);

        const std::string name = setting_name(setting);
        std::printf("%-18s %-10s %10.2f %16s\n", name.c_str(), "2D", time_2d * 1e3, "");
        std::printf("%-18s %-10s %10.2f %16.3g\n", name.c_str(), "separable", time_separable * 1e3, difference);
        outputs.emplace_back("gauss_" + name + "_2d.png", filtered_2d);
        outputs.emplace_back("gauss_" + name + "_separable.png", separable);
    }
    return outputs;
}

// =========================================================================================
// Task 3 batch job: --fourier
// =========================================================================================

// Loads the Fourier spectrum and calls the inverse transform (the sheet's `fourier`).
Outputs fourier(const Options& options)
{
    const std::string path = options.spectrum.empty() ? cglib::asset_path("mystery.pfm") : options.spectrum;
    const ComplexImage spectrum = Image::image_to_complex(Image::load(path), Image::SPECTRUM);

    const bool fast = options.method == FourierMethod::FFT;
    const auto start = std::chrono::steady_clock::now();
    const ComplexImage reconstruction =
        fast ? cglib::fft_2d(spectrum, DiscreteFourier2D::INVERSE) : DiscreteFourier2D::transform(spectrum);
    const double time = seconds_since(start);

    // The spectrum of a real image inverts to a real image: the imaginary parts left over
    // are rounding, and a large one points at a wrong transform or a wrong spectrum.
    float largest_real = 0.0f, largest_imaginary = 0.0f;
    for (const auto& z : reconstruction.values) {
        largest_real = std::max(largest_real, std::abs(z.real()));
        largest_imaginary = std::max(largest_imaginary, std::abs(z.imag()));
    }
    std::printf("Fourier: %s (%dx%d), %d thread(s)\n", path.c_str(), spectrum.width, spectrum.height,
                cglib::thread_count());
    std::printf("inverse transform (%s): %.2f ms, largest |imaginary part| / largest |real part| = %.3g\n",
                fast ? "fft, cglib::fft_2d" : "dft, DiscreteFourier2D::transform", time * 1e3,
                largest_real > 0.0f ? largest_imaginary / largest_real : 0.0f);

    Outputs outputs;
    outputs.emplace_back("reconstruction.png", Image::complex_to_image(reconstruction, Image::GREY));
    outputs.emplace_back("amplitude.png", cglib::amplitude_image(spectrum));
    outputs.emplace_back("phase.png", cglib::phase_image(spectrum));
    return outputs;
}

// =========================================================================================
// Viewer: cg without a job
// =========================================================================================

#ifdef CGLIB_HAVE_VIEWER
int run_viewer(const Options& options)
{
    cglib::set_thread_count(options.threads);
    cglib::gui::ViewerOptions viewer;
    viewer.scene = options.scene;
    viewer.image = options.image;
    viewer.screenshot = options.screenshot;
    viewer.gauss.image_path = options.input;
    viewer.gauss.wrap = options.wrap;
    viewer.fourier.spectrum_path = options.spectrum;
    viewer.fourier.fast = options.method == FourierMethod::FFT;
    if (options.decades)
        viewer.fourier.amplitude_decades = *options.decades;
    if (options.sigma) {
        viewer.gauss.custom_sigma = *options.sigma;
        viewer.gauss.custom_kernel_size = *options.kernel_size;
    }
    try {
        cglib::gui::check_viewer_options(viewer);
    } catch (const std::invalid_argument& error) {
        throw UsageError(error.what());
    }
    try {
        cglib::gui::run_viewer(viewer);
    } catch (const cglib::gui::NoDisplayError& error) {
        std::fprintf(stderr, "cg: cannot open the viewer: %s; run a batch job instead: --gauss, --fourier (see cg --help)\n",
                     error.what());
        return 1;
    }
    if (!options.screenshot.empty())
        std::printf("wrote %s\n", options.screenshot.c_str());
    return 0;
}
#endif

// =========================================================================================
// main
// =========================================================================================

int run(const Options& options)
{
    cglib::set_thread_count(options.threads);
    Outputs outputs;
    auto add = [&](Outputs more) {
        for (auto& output : more)
            outputs.push_back(std::move(output));
    };
    if (options.gauss)
        add(gauss(options));
    if (options.fourier)
        add(fourier(options));

    const std::filesystem::path folder = options.output_dir.empty() ? cglib::default_output_dir() : options.output_dir;
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error)
        throw std::runtime_error(folder.string() + ": cannot create output folder: " + error.message());
    for (const auto& [name, image] : outputs)
        image.save((folder / name).string());
    std::printf("wrote %zu file(s) to %s\n", outputs.size(), folder.string().c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    Options options;
    try {
        options = parse_command_line(argc, argv);
    } catch (const UsageError& error) {
        std::fprintf(stderr, "cg: %s\n\n%s", error.what(), usage_text);
        return 2;
    }
    if (options.help) {
        std::fputs(usage_text, stdout);
        return 0;
    }
    try {
        if (!options.gauss && !options.fourier) {
#ifdef CGLIB_HAVE_VIEWER
            return run_viewer(options);
#else
            std::fprintf(stderr, "cg: this build has no viewer; run a batch job: --gauss, --fourier (see cg --help)\n");
            return 1;
#endif
        }
        return run(options);
    } catch (const UsageError& error) {
        std::fprintf(stderr, "cg: %s\n\n%s", error.what(), usage_text);
        return 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "cg: error: %s\n", error.what());
        return 1;
    }
}
