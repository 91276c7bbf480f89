// cg: the exercise's program. Without a job it opens the viewer; with --gauss, --bvh or
// --fourier it runs batch jobs that write into assignment_images/. It only reads the command
// line and hands it to the job layer (cglib/jobs/) or the viewer, which share every setting.
// Sections: the command line · running the jobs or the viewer · main. The option table and
// the readers of values are in option_table.h.
//
// Exit status: 0 success, 1 bad input (one line naming the file and the problem), 2 usage, 130 Ctrl-C.
#include <cglib/core/asset_paths.h>
#include <cglib/core/parallel.h>
#include <cglib/core/platform.h>
#include <cglib/core/printable.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/jobs/fourier_job.h>
#include <cglib/jobs/gauss_job.h>
#include <cglib/jobs/methods.h>
#include <cglib/jobs/work_watch.h>
#ifdef CGLIB_HAVE_VIEWER
#include <cglib/gui/viewer.h>
#endif

#include "console_report.h"
#include "option_table.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace jobs = cglib::jobs;

constexpr const char* usage_line = "usage: cg [JOB...] [OPTION...]";

// ==== The command line ===================================================================

using Reader = OptionTable::Reader;

// One of the registry's methods of a kind (methods.h), by name.
template <class Method> Reader method_into(std::string& into, const std::vector<Method>& methods)
{
    std::vector<std::pair<std::string, std::string>> names;
    for (const Method& method : methods)
        names.emplace_back(method.name, method.name);
    return choice_into(into, std::move(names));
}

// The help of a choice among the registry's methods: "median (the sheet's, default) or sah".
template <class Method> std::string method_help(const std::vector<Method>& methods)
{
    std::vector<std::string> names;
    for (const Method& method : methods)
        names.push_back(method.name);
    names.front() += methods.size() > 1 ? " (the sheet's, default)" : " (the sheet's)";
    return one_of(names);
}

// The leaf sizes each builder takes, for the help.
std::string leaf_size_help()
{
    std::string text = "at most N triangles per leaf (default: " + std::to_string(BVH::MAX_TRIANGLES_IN_LEAF);
    for (const jobs::BvhBuilderMethod& builder : jobs::bvh_builders())
        text += builder.min_leaf_size == builder.max_leaf_size
            ? "; " + builder.name + " keeps " + std::to_string(builder.min_leaf_size)
            : "; " + builder.name + " takes " + std::to_string(builder.min_leaf_size) + " to "
                + std::to_string(builder.max_leaf_size);
    return text + ")";
}

struct CommandLine {
    bool help = false;
    bool gauss = false, bvh = false, fourier = false;
    // The flags of the registry's batch jobs and of their modifiers, by name.
    std::map<std::string, bool> job_flags;
    std::string output_dir; // empty: the project's assignment_images/
    int threads = 0; // 0: all hardware threads
    double max_work = 0.0; // 0: the job layer's limit
    jobs::GaussOptions gauss_options;
    jobs::BvhOptions bvh_options;
    jobs::FourierOptions fourier_options;
    std::optional<cglib::RenderMode> mode; // none: every mode
    std::string viewer_scene, viewer_image, screenshot;
    long frames = 0;

    bool given(const std::string& flag) const
    {
        const auto found = job_flags.find(flag);
        return found != job_flags.end() && found->second;
    }
    bool other_jobs() const
    {
        return std::any_of(jobs::batch_jobs().begin(), jobs::batch_jobs().end(),
            [this](const jobs::BatchJob& job) { return given(job.flag); });
    }
    bool batch() const { return gauss || bvh || fourier || other_jobs(); }
};

void define_options(OptionTable& o, CommandLine& c)
{
    o.describe("cg: exercise sheet 4 (Gaussian filter, BVH, Fourier). Without a job it opens the viewer.", usage_line);
    o.flag("--help", c.help, "show this text");
    o.option("--output-dir", "DIR", "write results into DIR instead of assignment_images/", text_into(c.output_dir));
    o.option("--threads", "N", "worker threads (default: all hardware threads)", number_into<int>(c.threads, 1));
    o.option("--max-work", "N",
        "refuse a job estimated above N work units, and stop one measured above it (default "
            + jobs::describe_work(jobs::default_max_work) + ", about a minute here; or CGLIB_MAX_WORK=N)",
        [&c](const std::string& option, const std::string& text) {
            if (const std::string problem = jobs::work_limit_problem(text); !problem.empty())
                throw UsageError(option + ": " + problem);
            c.max_work = std::strtod(text.c_str(), nullptr);
        });

    o.group("Jobs (several may be combined; results go to assignment_images/)");
    o.flag("--gauss", c.gauss,
        "task 1: the 2D and separable filters for the sheet's settings (sigma 5 with 9x9, sigma 10 with 49x49)");
    o.flag(
        "--bvh", c.bvh, "task 2: build the BVH of a scene, print its statistics, render every mode to bvh_<mode>.png");
    o.flag("--fourier", c.fourier, "task 3: reconstruction.png, amplitude.png and phase.png from a spectrum");
    for (const jobs::BatchJob& job : jobs::batch_jobs()) {
        o.flag(job.flag, c.job_flags[job.flag], job.description);
        for (const jobs::BatchJob::Modifier& modifier : job.modifiers)
            o.flag(modifier.flag, c.job_flags[modifier.flag], "with " + job.flag + ": " + modifier.description);
    }

    o.group("Task 1, Gauss");
    o.option("--image-file", "FILE", "the image to filter (default: assets/astronaut.png)",
        text_into(c.gauss_options.image_file));
    o.option("--sigma", "S", "one custom setting with standard deviation S (pixels)",
        number_into<float>(c.gauss_options.sigma));
    o.option("--kernel-size", "K", "its kernel size, odd (default: 2*ceil(3S)+1)",
        number_into<int>(c.gauss_options.kernel_size));
    o.option("--wrap", "MODE", "zero, clamp or repeat (default: clamp)",
        choice_into(
            c.gauss_options.wrap, { { "zero", Image::ZERO }, { "clamp", Image::CLAMP }, { "repeat", Image::REPEAT } }));

    o.group("Task 2, BVH");
    jobs::BvhOptions& b = c.bvh_options;
    o.option("--scene-file", "FILE", "the .glb/.gltf scene (default: assets/scenes/hall.glb)", text_into(b.scene_file));
    o.option(
        "--builder", "KIND", method_help(jobs::bvh_builders()), method_into(b.config.builder, jobs::bvh_builders()));
    o.option("--leaf-size", "N", leaf_size_help(), number_into<int>(b.config.max_triangles_in_leaf));
    o.option("--intersector", "KIND", "moller or watertight (default)",
        choice_into(b.config.intersector,
            { { "moller", cglib::TriangleIntersector::MollerTrumbore },
                { "watertight", cglib::TriangleIntersector::Watertight } }));
    o.option("--traversal", "KIND", method_help(jobs::bvh_traversals()),
        method_into(b.config.traversal, jobs::bvh_traversals()));
    // The job layer reads 0 x 0 as the front end's own size; typed, it is a size below 1 like any other.
    o.option("--resolution", "WxH", "image size in pixels (default: 1024x768; the viewer: its window)",
        [&b](const std::string& option, const std::string& text) {
            const glm::ivec2 size = two_numbers(option, text, 'x', "WIDTHxHEIGHT, e.g. 1024x768");
            if (std::min(size.x, size.y) < 1 || std::max(size.x, size.y) > jobs::max_resolution)
                throw UsageError(option + ": width and height must be from 1 to " + std::to_string(jobs::max_resolution)
                    + ", got " + text);
            b.width = size.x;
            b.height = size.y;
        });
    o.option("--camera", "EX,EY,EZ,TX,TY,TZ,FOV",
        "eye, target and vertical field of view in degrees, +y up (default: the scene's camera, else one that "
        "frames the scene)",
        [&b](const std::string& option, const std::string& text) {
            const std::vector<std::string> parts = split(text, ',');
            if (parts.size() != 7)
                throw UsageError(option + ": '" + text + "' is not seven numbers EX,EY,EZ,TX,TY,TZ,FOV");
            float v[7];
            for (int i = 0; i < 7; ++i)
                v[i] = number<float>(option, parts[i]);
            b.camera = cglib::CameraView { { v[0], v[1], v[2] }, { v[3], v[4], v[5] }, { 0.0f, 1.0f, 0.0f }, v[6] };
        });
    std::vector<std::pair<std::string, std::optional<cglib::RenderMode>>> modes;
    for (const cglib::RenderMode mode : cglib::all_render_modes)
        modes.emplace_back(cglib::render_mode_file_name(mode), mode);
    o.option("--mode", "NAME",
        "with --bvh, render one mode: shaded, normals, intersection_time or aabb_intersection_count (default: "
        "all four)",
        choice_into(c.mode, std::move(modes)));
    o.option("--exposure", "X", "heatmap exposure, > 0 (default: 1)", number_into<float>(b.exposure));
    o.option("--inspect", "X,Y",
        "trace the ray of pixel X,Y step by step: with --bvh write inspect_X_Y.png and .txt (over --mode, "
        "default shaded); in the viewer open the inspector on it",
        [&b](const std::string& option, const std::string& text) {
            b.inspect = two_numbers(option, text, ',', "a pixel X,Y, e.g. 30,20");
        });

    o.group("Task 3, Fourier");
    o.option("--spectrum", "FILE", "the spectrum, R real and G imaginary part (default: assets/mystery.pfm)",
        text_into(c.fourier_options.spectrum_file));
    o.option("--method", "M", method_help(jobs::fourier_methods()),
        method_into(c.fourier_options.method, jobs::fourier_methods()));
    o.option("--decades", "D", "amplitude picture: decades from white to black (default 5)",
        number_into<double>(c.fourier_options.amplitude_decades));

    o.group("Viewer (without a job)");
    o.option("--viewer-scene", "NAME", "show scene NAME: Gauss, BVH or Fourier", text_into(c.viewer_scene));
    o.option("--viewer-image", "NAME",
        "show image NAME of the scene, as the batch job names its file: Gauss original, sigma5_9x9_2d, ..., "
        "custom_separable; BVH shaded, normals, intersection_time, aabb_intersection_count; Fourier "
        "reconstruction, amplitude, phase",
        text_into(c.viewer_image));
    o.option("--screenshot", "FILE",
        "render until the picture is complete, save the window as PNG FILE and exit; needs a scene",
        text_into(c.screenshot));
    o.option("--frames", "N", "close the viewer after N frames (start-up benchmarks)", number_into<long>(c.frames, 1));
}

template <class Check> void check(const std::string& what, Check check)
{
    try {
        check();
    } catch (const std::invalid_argument& error) {
        throw UsageError(what + ": " + error.what());
    }
}

// The rest of the command line's meaning: options that belong to a job or to the viewer, and
// the job layer's checks, so that every setting is a usage error before any work.
void finish(CommandLine& c)
{
    const bool batch = c.batch();
    if (batch && (!c.screenshot.empty() || c.frames || !c.viewer_scene.empty() || !c.viewer_image.empty()))
        throw UsageError("--viewer-scene, --viewer-image, --screenshot and --frames are for the viewer, which runs "
                         "without a job");
    if (c.mode && !c.bvh)
        throw UsageError("--mode is for --bvh");
    if (batch && !c.bvh && c.bvh_options.inspect)
        throw UsageError("--inspect is for --bvh or the viewer");
    for (const jobs::BatchJob& job : jobs::batch_jobs())
        for (const jobs::BatchJob::Modifier& modifier : job.modifiers)
            if (c.given(modifier.flag) && !c.given(job.flag))
                throw UsageError(modifier.flag + " is for " + job.flag);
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
    // A student's filter or DFT cannot be stopped from inside: one that passes the work limit
    // while it runs ends cg, before anything of the batch is written (jobs/work_watch.h).
    jobs::on_work_over_limit([](const jobs::WorkLimitError& error) {
        std::fflush(stdout);
        std::_Exit(report_failure(error));
    });
    ConsoleReport report(cglib::platform::stderr_is_terminal());
    std::vector<jobs::Output> outputs;
    auto add = [&](std::vector<jobs::Output> more) {
        for (jobs::Output& output : more)
            outputs.push_back(std::move(output));
    };
    if (c.gauss)
        add(jobs::run_gauss(c.gauss_options, report));
    if (c.bvh)
        add(jobs::run_bvh(c.bvh_options, c.mode, report));
    if (c.fourier)
        add(jobs::run_fourier(c.fourier_options, report));
    for (const jobs::BatchJob& job : jobs::batch_jobs())
        if (c.given(job.flag)) {
            std::set<std::string> modifiers;
            for (const jobs::BatchJob::Modifier& modifier : job.modifiers)
                if (c.given(modifier.flag))
                    modifiers.insert(modifier.flag);
            job.run(modifiers, folder, report);
        }
    jobs::write_outputs(folder, outputs);
    if (!outputs.empty() || !c.other_jobs()) // the other jobs write and report their own files
        std::printf("wrote %zu file(s) to %s\n", outputs.size(), folder.c_str());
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
    check("the viewer", [&] { gui::check_viewer_options(viewer); });
    try {
        gui::run_viewer(viewer);
    } catch (const gui::NoDisplayError& error) {
        std::fprintf(stderr,
            "cg: cannot open the viewer: %s; run a batch job instead: --gauss, --bvh, --fourier (see cg --help)\n",
            error.what());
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
    // A control character can only come from an argument: shown escaped, the message stays one line.
    const std::string line = cglib::printable(message, std::string::npos);
    std::fprintf(stderr, "cg: %s\n%s; cg --help lists every option\n", line.c_str(), usage_line);
    return 2;
}

} // namespace

int main(int argc, char** argv)
{
    CommandLine command_line;
    OptionTable options;
    define_options(options, command_line);
    try {
        options.parse(argc, argv);
        if (command_line.help) {
            std::cout << options.help();
            return 0;
        }
        options.read_values();
        finish(command_line);
    } catch (const UsageError& error) {
        return usage_error(error.what());
    } catch (const CLI::ParseError& error) { // not expected: `parse` leaves CLI11 nothing to refuse
        return usage_error(error.what());
    }
    try {
        if (command_line.max_work > 0.0)
            jobs::set_max_work(command_line.max_work);
        cglib::set_thread_count(command_line.threads);
        return command_line.batch() ? run_batch(command_line) : run_viewer(command_line);
    } catch (const UsageError& error) {
        return usage_error(error.what());
    } catch (const std::exception& error) {
        return report_failure(error);
    }
}
