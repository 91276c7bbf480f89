// cg: the exercise's program. Without arguments it opens the viewer; with --gauss, --bvh or
// --fourier it runs batch jobs that write into assignment_images/.
//
// Sections: command line · task 1 batch job (gauss) · task 2 batch job (bvh) · task 3 batch job (fourier) ·
// viewer · main
//
// Exit status: 0 success, 1 bad input (one line naming the file and the problem), 2 usage.
#include <cglib/core/asset_paths.h>
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/fft.h>
#include <cglib/core/image.h>
#include <cglib/core/kernel_arguments.h>
#include <cglib/core/parallel.h>
#include <cglib/core/progress.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/camera.h>
#include <cglib/rt/renderer.h>
#include <cglib/rt/scene.h>

#include <glm/glm.hpp>
#include <unistd.h>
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
#include <limits>
#include <map>
#include <mutex>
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

/// The largest kernel `cg --gauss` accepts (sigma up to about 166 with the automatic size).
constexpr int max_batch_kernel_size = 1001;

/// The BVH options of `cg --bvh`: the images show the students' own traversal (task 2b).
BvhConfig students_traversal()
{
    BvhConfig config;
    config.traversal = BvhTraversal::Recursive;
    return config;
}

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
    bool bvh = false;
    std::string scene; // --bvh: the scene file (empty: the shipped hall); the viewer: the scene to show
    BvhConfig bvh_config = students_traversal(); // the sheet's intersect_recursive by default
    int width = 1024, height = 768;
    bool resolution_given = false; // the viewer renders at its window's size unless given
    std::optional<std::vector<float>> camera; // eye, target, vertical field of view
    std::optional<cglib::RenderMode> mode;    // none: every mode
    float exposure = 1.0f;
    std::string spectrum; // empty: the shipped assets/mystery.pfm
    FourierMethod method = FourierMethod::DFT;
    std::string screenshot; // the viewer: save the framebuffer here and exit
    long frames = 0;        // the viewer: close after this many frames (0: when the user does)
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
    "  --bvh                 task 2: build the BVH of a scene, print its statistics and\n"
    "                        render every mode to bvh_<mode>.png\n"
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
    "  --scene FILE          --bvh: the .glb/.gltf scene (default: assets/scenes/hall.glb)\n"
    "  --builder KIND        --bvh: median (the sheet's) or sah (default: median)\n"
    "  --leaf-size N         --bvh: at most N triangles per leaf, 1 to 255, with --builder sah\n"
    "                        (default and the median builder's: 8)\n"
    "  --intersector KIND    --bvh: moller or watertight (default: watertight)\n"
    "  --traversal KIND      --bvh: recursive (the exercise's BVH::intersect_recursive, the\n"
    "                        default) or iterative (the framework's)\n"
    "  --resolution WxH      --bvh: image size in pixels (default: 1024x768)\n"
    "  --camera EX,EY,EZ,TX,TY,TZ,FOV\n"
    "                        --bvh: eye, target and vertical field of view in degrees, +y up\n"
    "                        (default: the scene's camera, else one that frames the scene)\n"
    "  --mode NAME           --bvh: render one mode: shaded, normals, intersection_time or\n"
    "                        aabb_intersection_count (default: all four)\n"
    "  --exposure X          --bvh: heatmap exposure, > 0 (default: 1)\n"
    "  --spectrum FILE       --fourier: the spectrum, R real and G imaginary part\n"
    "                        (default: assets/mystery.pfm)\n"
    "  --method M            --fourier: dft (the exercise's DiscreteFourier2D::transform,\n"
    "                        the default) or fft (the framework's fast transform)\n"
    "  --help                show this text\n"
    "\n"
    "Viewer (without a job; --sigma, --kernel-size and --wrap set the Gauss panel; --builder,\n"
    "--leaf-size, --intersector, --resolution, --camera and --exposure the BVH panel;\n"
    "--spectrum and --method the Fourier panel):\n"
    "  --scene NAME          show scene NAME: Gauss, BVH or Fourier\n"
    "  --image NAME          show image NAME of the scene; Gauss: original, sigma5_9x9_2d,\n"
    "                        sigma5_9x9_separable, sigma10_49x49_2d, sigma10_49x49_separable,\n"
    "                        custom_2d, custom_separable (custom: --sigma, --kernel-size);\n"
    "                        BVH: shaded, normals, intersection_time, aabb_intersection_count;\n"
    "                        Fourier: reconstruction, amplitude, phase\n"
    "  --input FILE          the scene's input: Gauss the image (default: assets/astronaut.png),\n"
    "                        BVH the .glb/.gltf file (default: assets/scenes/hall.glb),\n"
    "                        Fourier the spectrum (as --spectrum)\n"
    "  --decades D           Fourier amplitude: decades from white to black (default 5)\n"
    "  --screenshot FILE     render until the picture is complete, save the window as PNG\n"
    "                        FILE (top row first) and exit; needs --scene\n"
    "  --frames N            close the viewer after N frames (start-up benchmarks)\n";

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

std::vector<float> parse_float_list(const std::string& flag, const std::string& text, size_t count)
{
    std::vector<float> values;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ','))
        values.push_back(parse_float(flag, item));
    if (values.size() != count || (!text.empty() && text.back() == ','))
        throw UsageError(flag + " expects " + std::to_string(count) + " comma-separated numbers, got '" + text + "'");
    return values;
}

std::pair<int, int> parse_resolution(const std::string& text)
{
    const size_t x = text.find('x');
    if (x == std::string::npos)
        throw UsageError("--resolution expects WxH, e.g. 1024x768, got '" + text + "'");
    const int width = parse_int("--resolution", text.substr(0, x));
    const int height = parse_int("--resolution", text.substr(x + 1));
    // 16384 on a side is far beyond any use here and keeps the frame's memory bounded.
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
        throw UsageError("--resolution expects sizes from 1 to 16384, got '" + text + "'");
    return {width, height};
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
        {"--bvh", &options.bvh},
        {"--help", &options.help},
    };
    const std::map<std::string, std::function<void(const std::string&)>> valued = {
        {"--output-dir", [&](const std::string& v) { options.output_dir = v; }},
        {"--image", [&](const std::string& v) { options.image = v; }},
        {"--sigma", [&](const std::string& v) { options.sigma = parse_float("--sigma", v); }},
        {"--kernel-size", [&](const std::string& v) { options.kernel_size = parse_int("--kernel-size", v); }},
        {"--wrap", [&](const std::string& v) { options.wrap = parse_wrap(v); }},
        {"--screenshot", [&](const std::string& v) { options.screenshot = v; }},
        {"--frames", [&](const std::string& v) {
             options.frames = parse_int("--frames", v);
             if (options.frames < 1)
                 throw UsageError("--frames expects a count >= 1, got '" + v + "'");
         }},
        {"--input", [&](const std::string& v) { options.input = v; }},
        {"--decades", [&](const std::string& v) {
             options.decades = parse_float("--decades", v);
             if (!(*options.decades > 0.0) || !std::isfinite(*options.decades))
                 throw UsageError("--decades expects a number > 0, got '" + v + "'");
         }},
        {"--spectrum", [&](const std::string& v) { options.spectrum = v; }},
        {"--method", [&](const std::string& v) { options.method = parse_method(v); }},
        {"--scene", [&](const std::string& v) { options.scene = v; }},
        {"--builder", [&](const std::string& v) {
             if (v != "median" && v != "sah")
                 throw UsageError("--builder expects median or sah, got '" + v + "'");
             options.bvh_config.builder = v == "sah" ? BvhBuilder::SAH : BvhBuilder::Median;
         }},
        {"--leaf-size", [&](const std::string& v) {
             options.bvh_config.max_triangles_in_leaf = parse_int("--leaf-size", v);
             if (options.bvh_config.max_triangles_in_leaf < 1 || options.bvh_config.max_triangles_in_leaf > 255)
                 throw UsageError("--leaf-size expects a count from 1 to 255, got '" + v + "'");
         }},
        {"--intersector", [&](const std::string& v) {
             if (v != "moller" && v != "watertight")
                 throw UsageError("--intersector expects moller or watertight, got '" + v + "'");
             options.bvh_config.intersector =
                 v == "moller" ? TriangleIntersector::MollerTrumbore : TriangleIntersector::Watertight;
         }},
        {"--traversal", [&](const std::string& v) {
             if (v != "recursive" && v != "iterative")
                 throw UsageError("--traversal expects recursive or iterative, got '" + v + "'");
             options.bvh_config.traversal = v == "recursive" ? BvhTraversal::Recursive : BvhTraversal::Iterative;
         }},
        {"--resolution", [&](const std::string& v) {
             const auto [width, height] = parse_resolution(v);
             options.width = width;
             options.height = height;
             options.resolution_given = true;
         }},
        {"--camera", [&](const std::string& v) { options.camera = parse_float_list("--camera", v, 7); }},
        {"--mode", [&](const std::string& v) {
             options.mode = cglib::parse_render_mode(v);
             if (!options.mode)
                 throw UsageError("--mode expects shaded, normals, intersection_time or aabb_intersection_count, got '" +
                                  v + "'");
         }},
        {"--exposure", [&](const std::string& v) {
             options.exposure = parse_float("--exposure", v);
             if (!(std::isfinite(options.exposure) && options.exposure > 0.0f))
                 throw UsageError("--exposure expects a number > 0, got '" + v + "'");
         }},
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

    const bool batch = options.gauss || options.fourier || options.bvh;
    if (batch && (!options.screenshot.empty() || !options.input.empty() || options.decades || options.frames))
        throw UsageError("--screenshot, --input, --decades and --frames are for the viewer, which runs without a job");
    if (options.kernel_size && !options.sigma)
        throw UsageError("--kernel-size needs --sigma");
    if (options.sigma) {
        try {
            options.kernel_size = options.kernel_size.value_or(cglib::gaussian_kernel_size(*options.sigma));
            cglib::check_gaussian_kernel_arguments(*options.kernel_size, *options.sigma);
            // The 2D filter costs kernel_size^2 per pixel: beyond this it runs for hours.
            if (*options.kernel_size > max_batch_kernel_size)
                throw std::invalid_argument("kernel size " + std::to_string(*options.kernel_size) +
                                            " is above the batch limit of " + std::to_string(max_batch_kernel_size) +
                                            " (sigma " + std::to_string(*options.sigma) + ")");
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--sigma/--kernel-size: ") + error.what());
        }
    }
    // The median builder is the sheet's, with its fixed BVH::MAX_TRIANGLES_IN_LEAF.
    if (options.bvh_config.builder == BvhBuilder::Median &&
        options.bvh_config.max_triangles_in_leaf != BVH::MAX_TRIANGLES_IN_LEAF)
        throw UsageError("--leaf-size other than " + std::to_string(BVH::MAX_TRIANGLES_IN_LEAF) +
                         " needs --builder sah (the median builder keeps the sheet's leaf size)");
    if (options.camera) {
        const std::vector<float>& c = *options.camera;
        try {
            cglib::Camera({c[0], c[1], c[2]}, {c[3], c[4], c[5]}, {0.0f, 1.0f, 0.0f}, c[6], 1, 1);
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--camera: ") + error.what());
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
    if (a.width() != b.width() || a.height() != b.height())
        throw std::runtime_error("Image::filter returned a " + std::to_string(a.width()) + "x" +
                                 std::to_string(a.height()) + " image, Image::filter_separable a " +
                                 std::to_string(b.width()) + "x" + std::to_string(b.height()) + " one");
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
// Task 2 batch job: --bvh
// =========================================================================================

const char* builder_name(BvhBuilder builder)
{
    return builder == BvhBuilder::SAH ? "sah" : "median";
}

const char* intersector_name(TriangleIntersector intersector)
{
    return intersector == TriangleIntersector::MollerTrumbore ? "moller" : "watertight";
}

void print_statistics(const BvhStatistics& s)
{
    std::printf("  %d triangles, %d nodes, %d leaves, depth %d, SAH cost %.2f, %.1f bytes per triangle\n",
                s.triangles, s.nodes, s.leaves, s.depth, s.sah_cost, s.bytes_per_triangle);
    std::printf("  leaf sizes:");
    for (size_t n = 0; n < s.leaf_size_histogram.size(); ++n)
        if (s.leaf_size_histogram[n] > 0)
            std::printf(" %zu:%d", n, s.leaf_size_histogram[n]);
    std::printf("\n");
}

cglib::Camera bvh_camera(const Options& options, const Scene& scene)
{
    if (options.camera) {
        const std::vector<float>& c = *options.camera;
        return cglib::Camera({c[0], c[1], c[2]}, {c[3], c[4], c[5]}, {0.0f, 1.0f, 0.0f}, c[6], options.width,
                             options.height);
    }
    if (scene.camera) {
        const SceneCamera& c = *scene.camera;
        return cglib::Camera(c.eye, c.target, c.up, c.vertical_fov_degrees, options.width, options.height);
    }
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
    for (const glm::vec3& v : scene.soup.vertices) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    return cglib::Camera::framing(lo, hi, options.width, options.height);
}

// Shows a render's progress on stderr: a bar redrawn in place on a terminal (at most ten
// times a second), otherwise one summary line when the render is done.
class ProgressDisplay
{
public:
    explicit ProgressDisplay(const char* what) : m_what(what), m_terminal(::isatty(STDERR_FILENO) == 1) {}

    void tile_done(const cglib::ProgressReporter& progress)
    {
        if (!m_terminal)
            return;
        std::unique_lock<std::mutex> lock(m_mutex, std::try_to_lock);
        if (!lock || progress.elapsed_seconds() < m_next_draw)
            return;
        m_next_draw = progress.elapsed_seconds() + 0.1;
        std::fprintf(stderr, "\r%-24s %s", m_what, cglib::progress_bar(progress).c_str());
    }

    void finish(const cglib::ProgressReporter& progress)
    {
        if (m_terminal)
            std::fprintf(stderr, "\r\033[K");
        else
            std::fprintf(stderr, "%s: %lld of %lld tiles in %.2f s\n", m_what, static_cast<long long>(progress.done()),
                         static_cast<long long>(progress.total()), progress.elapsed_seconds());
    }

private:
    const char* m_what;
    bool m_terminal;
    std::mutex m_mutex;
    double m_next_draw = 0.0;
};

Outputs bvh(const Options& options)
{
    const std::string path = options.scene.empty() ? cglib::asset_path("scenes/hall.glb") : options.scene;
    auto start = std::chrono::steady_clock::now();
    const Scene scene = cglib::load_scene(path);
    if (scene.soup.num_triangles() == 0)
        throw std::runtime_error(path + ": the scene has no triangles to render" +
                                 (scene.warnings.empty() ? std::string() : " (" + scene.warnings.front() + ")"));
    std::printf("BVH: %s: %zu triangles, %zu materials, loaded in %.2f s\n", path.c_str(), scene.soup.num_triangles(),
                scene.soup.materials.size(), seconds_since(start));
    for (const std::string& warning : scene.warnings)
        std::printf("  warning: %s\n", warning.c_str());

    start = std::chrono::steady_clock::now();
    std::optional<BVH> bvh;
    try {
        bvh.emplace(scene.soup, options.bvh_config);
    } catch (const std::exception& error) { // also a broken build_bvh's std::logic_error
        throw std::runtime_error(path + ": cannot build a BVH: " + error.what());
    }
    std::printf("  built (%s, leaf size %d, %s, %s traversal) in %.2f s\n", builder_name(options.bvh_config.builder),
                options.bvh_config.max_triangles_in_leaf, intersector_name(options.bvh_config.intersector),
                options.bvh_config.traversal == BvhTraversal::Recursive ? "recursive" : "iterative",
                seconds_since(start));
    print_statistics(bvh->statistics());

    const cglib::Camera camera = bvh_camera(options, scene);
    Outputs outputs;
    for (cglib::RenderMode mode : cglib::all_render_modes) {
        if (options.mode && *options.mode != mode)
            continue;
        cglib::RenderSettings settings;
        settings.mode = mode;
        settings.threads = options.threads;
        settings.exposure = options.exposure;
        const cglib::Renderer renderer(*bvh, settings);
        cglib::Frame frame;
        cglib::RenderControl control;
        std::fflush(stdout); // the report so far before the progress on stderr
        ProgressDisplay display(cglib::render_mode_name(mode));
        control.on_tile_done = [&](const cglib::Tile&) { display.tile_done(control.progress); };
        const cglib::RenderStatistics statistics = renderer.render(camera, frame, &control);
        display.finish(control.progress);
        std::printf("  %-24s %dx%d, %d thread(s), %.3f s, %.2f Mrays/s\n", cglib::render_mode_name(mode),
                    camera.width(), camera.height(), statistics.threads, statistics.seconds,
                    statistics.mrays_per_second());
        outputs.emplace_back(std::string("bvh_") + cglib::render_mode_file_name(mode) + ".png",
                             renderer.display_image(frame));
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
    // Names in any letter case: "--scene bvh --image Shaded" is what a user types.
    viewer.scene = cglib::gui::canonical_scene_name(options.scene);
    viewer.image = cglib::gui::canonical_image_id(viewer.scene, options.image);
    viewer.screenshot = options.screenshot;
    viewer.frame_limit = options.frames;
    if (!options.input.empty() && options.scene.empty())
        throw UsageError("--input needs --scene: it is that scene's input file");
    viewer.gauss.image_path = viewer.scene == "Gauss" ? options.input : "";
    viewer.gauss.wrap = options.wrap;
    viewer.bvh.scene_path = viewer.scene == "BVH" ? options.input : "";
    viewer.bvh.config = options.bvh_config;
    viewer.bvh.exposure = options.exposure;
    viewer.bvh.threads = options.threads;
    if (options.resolution_given) {
        viewer.bvh.width = options.width;
        viewer.bvh.height = options.height;
    }
    if (options.camera) {
        const std::vector<float>& c = *options.camera;
        viewer.bvh.camera = cglib::gui::ViewCamera{{c[0], c[1], c[2]}, {c[3], c[4], c[5]}, {0.0f, 1.0f, 0.0f}, c[6]};
    }
    viewer.fourier.spectrum_path = viewer.scene == "Fourier" && !options.input.empty() ? options.input : options.spectrum;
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
        std::fprintf(stderr, "cg: cannot open the viewer: %s; run a batch job instead: --gauss, --bvh, --fourier (see cg --help)\n",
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

// Writes every output or none: all are first saved into a staging folder beside them, and
// only when each has been written are they renamed into place. If a rename fails, the files
// already renamed by this run are removed again.
void write_all_or_nothing(const std::filesystem::path& folder, const Outputs& outputs)
{
    namespace fs = std::filesystem;
    const fs::path staging = folder / (".cg-staging-" + std::to_string(::getpid()));
    std::error_code ignored;
    std::vector<fs::path> placed;
    try {
        fs::create_directories(staging);
        for (const auto& [name, image] : outputs)
            image.save((staging / name).string());
        for (const auto& [name, image] : outputs)
            if (fs::is_directory(folder / name, ignored))
                throw std::runtime_error((folder / name).string() + ": is a folder, cannot write the image there");
        for (const auto& [name, image] : outputs) {
            std::error_code error;
            fs::rename(staging / name, folder / name, error);
            if (error)
                throw std::runtime_error((folder / name).string() + ": cannot write: " + error.message());
            placed.push_back(folder / name);
        }
    } catch (...) {
        for (const fs::path& file : placed)
            fs::remove(file, ignored);
        fs::remove_all(staging, ignored);
        throw;
    }
    fs::remove_all(staging, ignored);
}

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
    if (options.bvh)
        add(bvh(options));
    if (options.fourier)
        add(fourier(options));

    const std::filesystem::path folder = options.output_dir.empty() ? cglib::default_output_dir() : options.output_dir;
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error)
        throw std::runtime_error(folder.string() + ": cannot create output folder: " + error.message());
    write_all_or_nothing(folder, outputs);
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
        if (!options.gauss && !options.fourier && !options.bvh) {
#ifdef CGLIB_HAVE_VIEWER
            return run_viewer(options);
#else
            std::fprintf(stderr, "cg: this build has no viewer; run a batch job: --gauss, --bvh, --fourier (see cg --help)\n");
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
