// cg: the exercise's program. Without a job it opens the viewer; with --gauss, --bvh or
// --fourier it runs batch jobs that write into assignment_images/. It only reads the command
// line and hands it to the job layer (cglib/jobs/) or the viewer, which share every setting.
// Sections: command line · running the jobs or the viewer · main
//
// Exit status: 0 success, 1 bad input (one line naming the file and the problem), 2 usage, 130 Ctrl-C.
#include <cglib/core/asset_paths.h>
#include <cglib/core/parallel.h>
#include <cglib/core/platform.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/jobs/fourier_job.h>
#include <cglib/jobs/gauss_job.h>
#if CGLIB_INSTRUCTOR_EDITION
#include <cglib/jobs/tradeoffs_job.h>
#endif
#ifdef CGLIB_HAVE_VIEWER
#include <cglib/gui/viewer.h>
#endif

#include "console_report.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace jobs = cglib::jobs;

// ==== Command line =======================================================================

struct UsageError : std::runtime_error { using std::runtime_error::runtime_error; };

struct CommandLine {
    bool gauss = false, bvh = false, fourier = false, tradeoffs = false, quick = false;
    std::string output_dir; // empty: the project's assignment_images/
    int threads = 0;        // 0: all hardware threads
    jobs::GaussOptions gauss_options;
    jobs::BvhOptions bvh_options;
    jobs::FourierOptions fourier_options;
    std::vector<int> resolution, inspect; // width, height; x, y
    std::vector<float> camera;   // eye, target, field of view
    std::string mode, viewer_scene, viewer_image, screenshot;
    long frames = 0;
    std::string old_scene, old_image, old_input; // the spellings before --scene-file and --image-file
};

class UsageLine : public CLI::Formatter
{
public:
    std::string make_usage(const CLI::App*, std::string) const override { return "usage: cg [JOB...] [OPTION...]\n"; }
};

// An option that takes one of `names`, stored as what each name stands for.
template <class T>
CLI::Option* add_choice(CLI::App& app, const std::string& flag, T& value, const std::map<std::string, T>& names,
                        const std::string& help)
{
    return app.add_option(flag, value, help)->transform(CLI::CheckedTransformer(names).description(""));
}

void define_options(CLI::App& app, CommandLine& c)
{
    app.description("cg: exercise sheet 4 (Gaussian filter, BVH, Fourier). Without a job it opens the viewer.");
    app.formatter(std::make_shared<UsageLine>());
    app.set_help_flag("--help", "show this text");
    app.get_formatter()->column_width(34);
    const std::string gj = "Jobs (several may be combined; results go to assignment_images/)", g1 = "Task 1, Gauss",
                      g2 = "Task 2, BVH", g3 = "Task 3, Fourier", gv = "Viewer (without a job)";
    app.add_flag("--gauss", c.gauss, "task 1: the 2D and separable filters for the sheet's settings (sigma 5 with 9x9, sigma 10 with 49x49)")->group(gj);
    app.add_flag("--bvh", c.bvh, "task 2: build the BVH of a scene, print its statistics, render every mode to bvh_<mode>.png")->group(gj);
    app.add_flag("--fourier", c.fourier, "task 3: reconstruction.png, amplitude.png and phase.png from a spectrum")->group(gj);
#if CGLIB_INSTRUCTOR_EDITION
    app.add_flag("--tradeoffs", c.tradeoffs, "measure the speed/accuracy trade of every setting: report.md, CSVs and plots in tradeoffs/")->group(gj);
    app.add_flag("--quick", c.quick, "with --tradeoffs: fewer sizes and repetitions (under a minute)")->needs(app.get_option("--tradeoffs"))->group(gj);
#endif
    app.add_option("--output-dir", c.output_dir, "write results into DIR instead of assignment_images/")->type_name("DIR");
    app.add_option("--threads", c.threads, "worker threads (default: all hardware threads)")->check(CLI::PositiveNumber.description(""))->type_name("N");
    app.add_option_function<double>("--max-work", jobs::set_max_work, "refuse a job estimated above N work units (default " + jobs::describe_work(jobs::default_max_work) + ", about a minute here; or CGLIB_MAX_WORK=N)")->check(CLI::Validator([](std::string& text) { return jobs::work_limit_problem(text); }, ""))->type_name("N");
    app.add_option("--image-file", c.gauss_options.image_file, "the image to filter (default: assets/astronaut.png)")->type_name("FILE")->group(g1);
    app.add_option("--sigma", c.gauss_options.sigma, "one custom setting with standard deviation S (pixels)")->type_name("S")->group(g1);
    app.add_option("--kernel-size", c.gauss_options.kernel_size, "its kernel size, odd (default: 2*ceil(3S)+1)")->type_name("K")->group(g1);
    add_choice(app, "--wrap", c.gauss_options.wrap, {{"zero", Image::ZERO}, {"clamp", Image::CLAMP}, {"repeat", Image::REPEAT}}, "zero, clamp or repeat (default: clamp)")->type_name("MODE")->group(g1);
    app.add_option("--scene-file", c.bvh_options.scene_file, "the .glb/.gltf scene (default: assets/scenes/hall.glb)")->type_name("FILE")->group(g2);
    add_choice(app, "--builder", c.bvh_options.config.builder, {{"median", jobs::BvhBuildMethod::Median}, {"sah", jobs::BvhBuildMethod::SAH}}, jobs::framework_methods ? "median (the sheet's, default) or sah" : "median (the sheet's)")->type_name("KIND")->group(g2);
    app.add_option("--leaf-size", c.bvh_options.config.max_triangles_in_leaf, "at most N triangles per leaf, 1 to 255, with --builder sah (default and the median builder's: 8)")->type_name("N")->group(g2);
    add_choice(app, "--intersector", c.bvh_options.config.intersector, {{"moller", cglib::TriangleIntersector::MollerTrumbore}, {"watertight", cglib::TriangleIntersector::Watertight}}, "moller or watertight (default)")->type_name("KIND")->group(g2);
    add_choice(app, "--traversal", c.bvh_options.config.traversal, {{"recursive", jobs::BvhTraversal::Recursive}, {"iterative", jobs::BvhTraversal::Iterative}}, jobs::framework_methods ? "recursive (the exercise's BVH::intersect_recursive, default) or iterative (the framework's)" : "recursive (the exercise's BVH::intersect_recursive)")->type_name("KIND")->group(g2);
    app.add_option("--resolution", c.resolution, "image size in pixels (default: 1024x768; the viewer: its window)")->delimiter('x')->expected(2)->type_name("WxH")->group(g2);
    app.add_option("--camera", c.camera, "eye, target and vertical field of view in degrees, +y up (default: the scene's camera, else one that frames the scene)")->delimiter(',')->expected(7)->type_name("EX,EY,EZ,TX,TY,TZ,FOV")->group(g2);
    app.add_option("--mode", c.mode, "with --bvh, render one mode: shaded, normals, intersection_time or aabb_intersection_count (default: all four)")->check(CLI::IsMember({"shaded", "normals", "intersection_time", "aabb_intersection_count"}).description(""))->type_name("NAME")->group(g2);
    app.add_option("--exposure", c.bvh_options.exposure, "heatmap exposure, > 0 (default: 1)")->type_name("X")->group(g2);
    app.add_option("--inspect", c.inspect, "trace the ray of pixel X,Y step by step: with --bvh write inspect_X_Y.png and .txt (over --mode, default shaded); in the viewer open the inspector on it")->delimiter(',')->expected(2)->type_name("X,Y")->group(g2);
    app.add_option("--spectrum", c.fourier_options.spectrum_file, "the spectrum, R real and G imaginary part (default: assets/mystery.pfm)")->type_name("FILE")->group(g3);
    add_choice(app, "--method", c.fourier_options.method, {{"dft", jobs::FourierMethod::DFT}, {"fft", jobs::FourierMethod::FFT}}, jobs::framework_methods ? "dft (the exercise's DiscreteFourier2D::transform, default) or fft (the framework's)" : "dft (the exercise's DiscreteFourier2D::transform)")->type_name("M")->group(g3);
    app.add_option("--decades", c.fourier_options.amplitude_decades, "amplitude picture: decades from white to black (default 5)")->type_name("D")->group(g3);
    app.add_option("--viewer-scene", c.viewer_scene, "show scene NAME: Gauss, BVH or Fourier")->type_name("NAME")->group(gv);
    app.add_option("--viewer-image", c.viewer_image, "show image NAME of the scene, as the batch job names its file: Gauss original, sigma5_9x9_2d, ..., custom_separable; BVH shaded, normals, intersection_time, aabb_intersection_count; Fourier reconstruction, amplitude, phase")->type_name("NAME")->group(gv);
    app.add_option("--screenshot", c.screenshot, "render until the picture is complete, save the window as PNG FILE and exit; needs a scene")->type_name("FILE")->group(gv);
    app.add_option("--frames", c.frames, "close the viewer after N frames (start-up benchmarks)")->check(CLI::PositiveNumber.description(""))->type_name("N")->group(gv);
    const std::string old = "Old spellings (accepted for one more release)";
    app.add_option("--scene", c.old_scene, "with a job: --scene-file FILE; without: --viewer-scene NAME")->type_name("FILE|NAME")->group(old);
    app.add_option("--image", c.old_image, "with a job: --image-file FILE; without: --viewer-image NAME")->type_name("FILE|NAME")->group(old);
    app.add_option("--input", c.old_input, "the viewer scene's input: its --image-file, --scene-file or --spectrum")->type_name("FILE")->group(old);
}

template <class Check>
void check(const std::string& what, Check check)
{
    try {
        check();
    } catch (const std::invalid_argument& error) {
        throw UsageError(what + ": " + error.what());
    }
}

// The rest of the command line's meaning: old spellings, values with a syntax of their own,
// and the job layer's checks, so that every setting is a usage error before any work.
void finish(CommandLine& c)
{
    const bool batch = c.gauss || c.bvh || c.fourier || c.tradeoffs;
    auto note = [](const char* old, const char* now) { std::fprintf(stderr, "cg: note: %s is now %s; the old spelling goes in the next release\n", old, now); };
    if (!c.old_scene.empty())
        batch ? (note("--scene FILE", "--scene-file FILE"), c.bvh_options.scene_file = c.old_scene)
              : (note("--scene NAME", "--viewer-scene NAME"), c.viewer_scene = c.old_scene);
    if (!c.old_image.empty())
        batch ? (note("--image FILE", "--image-file FILE"), c.gauss_options.image_file = c.old_image)
              : (note("--image NAME", "--viewer-image NAME"), c.viewer_image = c.old_image);
    if (batch && (!c.screenshot.empty() || !c.old_input.empty() || c.frames || !c.viewer_scene.empty() || !c.viewer_image.empty()))
        throw UsageError("--viewer-scene, --viewer-image, --screenshot, --input and --frames are for the viewer, which runs without a job");
    if ((!c.mode.empty() && !c.bvh) || (batch && !c.bvh && !c.inspect.empty()))
        throw UsageError(!c.mode.empty() && !c.bvh ? "--mode is for --bvh" : "--inspect is for --bvh or the viewer");
    if (!c.resolution.empty()) {
        c.bvh_options.width = c.resolution[0];
        c.bvh_options.height = c.resolution[1];
    }
    c.bvh_options.inspect = c.inspect.empty() ? std::nullopt : std::optional<glm::ivec2>(glm::ivec2(c.inspect[0], c.inspect[1]));
    const std::vector<float>& v = c.camera;
    if (!v.empty())
        c.bvh_options.camera = cglib::CameraView{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {0.0f, 1.0f, 0.0f}, v[6]};
    c.bvh_options.threads = c.threads;
    check("--sigma/--kernel-size", [&] { jobs::check_gauss_options(c.gauss_options); });
    const jobs::BvhOptions& b = c.bvh_options;
    check("--builder/--leaf-size/--traversal", [&] { jobs::check_bvh_config(b.config); });
    check("--resolution", [&] { jobs::check_resolution(b.width, b.height); });
    check("--camera", [&] { b.camera ? jobs::check_camera(*b.camera) : void(); });
    check("--exposure", [&] { jobs::check_exposure(b.exposure); });
    check("--decades", [&] { jobs::check_fourier_options(c.fourier_options); });
}

// ==== Running the jobs or the viewer =====================================================

int run_batch(const CommandLine& c)
{
    const std::string folder = c.output_dir.empty() ? cglib::default_output_dir() : c.output_dir;
    jobs::check_output_folder(folder); // before hours of work, not after
    jobs::stop_on_interrupt();
    ConsoleReport report(cglib::platform::stderr_is_terminal());
    std::vector<jobs::Output> outputs;
    auto add = [&](std::vector<jobs::Output> more) { for (jobs::Output& output : more) outputs.push_back(std::move(output)); };
    if (c.gauss)
        add(jobs::run_gauss(c.gauss_options, report));
    if (c.bvh)
        add(jobs::run_bvh(c.bvh_options, cglib::parse_render_mode(c.mode), report));
    if (c.fourier)
        add(jobs::run_fourier(c.fourier_options, report));
#if CGLIB_INSTRUCTOR_EDITION
    if (c.tradeoffs) jobs::run_tradeoffs_job({c.quick}, folder, report);
#endif
    jobs::write_outputs(folder, outputs);
    if (!outputs.empty() || !c.tradeoffs) std::printf("wrote %zu file(s) to %s\n", outputs.size(), folder.c_str());
    return 0;
}

int run_viewer(const CommandLine& c)
{
#ifdef CGLIB_HAVE_VIEWER
    namespace gui = cglib::gui;
    gui::ViewerOptions viewer;
    // Names in any letter case: "--viewer-scene bvh --viewer-image Shaded" is what a user types.
    viewer.scene = gui::canonical_scene_name(c.viewer_scene);
    viewer.image = gui::canonical_image_id(viewer.scene, c.viewer_image);
    viewer.screenshot = c.screenshot;
    viewer.frame_limit = c.frames;
    viewer.gauss = c.gauss_options;
    viewer.bvh = c.bvh_options;
    viewer.fourier = c.fourier_options;
    if (!c.old_input.empty()) {
        if (viewer.scene.empty())
            throw UsageError("--input needs a scene: it is that scene's input file");
        (viewer.scene == "Gauss" ? viewer.gauss.image_file
                                 : viewer.scene == "BVH" ? viewer.bvh.scene_file : viewer.fourier.spectrum_file) = c.old_input;
    }
    check("the viewer", [&] { gui::check_viewer_options(viewer); });
    try {
        gui::run_viewer(viewer);
    } catch (const gui::NoDisplayError& error) {
        std::fprintf(stderr, "cg: cannot open the viewer: %s; run a batch job instead: --gauss, --bvh, --fourier (see cg --help)\n", error.what());
        return 1;
    }
    if (!c.screenshot.empty())
        std::printf("wrote %s\n", c.screenshot.c_str());
    return 0;
#else
    (void)c;
    std::fprintf(stderr, "cg: this build has no viewer; run a batch job: --gauss, --bvh, --fourier (see cg --help)\n");
    return 1;
#endif
}

int usage_error(const std::string& message)
{
    std::fprintf(stderr, "cg: %s\nusage: cg [JOB...] [OPTION...]; cg --help lists every option\n", message.c_str());
    return 2;
}

} // namespace

int main(int argc, char** argv)
{
    CommandLine command_line;
    CLI::App app;
    define_options(app, command_line);
    try {
        app.parse(argc, argv);
        finish(command_line);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return 0;
    } catch (const CLI::ParseError& error) {
        return usage_error(error.what());
    } catch (const UsageError& error) {
        return usage_error(error.what());
    }
    try {
        cglib::set_thread_count(command_line.threads);
        const bool batch = command_line.gauss || command_line.bvh || command_line.fourier || command_line.tradeoffs;
        return batch ? run_batch(command_line) : run_viewer(command_line);
    } catch (const UsageError& error) {
        return usage_error(error.what());
    } catch (const std::exception& error) {
        return report_failure(error);
    }
}
