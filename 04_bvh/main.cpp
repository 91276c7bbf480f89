// cg: the exercise's program. Without a job it opens the viewer; with --gauss, --bvh or
// --fourier it runs batch jobs that write into assignment_images/. It only reads the command
// line and hands it to the job layer (cglib/jobs/) or the viewer, which share every setting.
// Sections: the option table · reading values · the command line · running the jobs or the
// viewer · main
//
// Exit status: 0 success, 1 bad input (one line naming the file and the problem), 2 usage, 130 Ctrl-C.
#include <cglib/core/asset_paths.h>
#include <cglib/core/parallel.h>
#include <cglib/core/platform.h>
#include <cglib/core/printable.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/jobs/fourier_job.h>
#include <cglib/jobs/gauss_job.h>
#include <cglib/jobs/work_watch.h>
#if CGLIB_INSTRUCTOR_EDITION
#include <cglib/jobs/tradeoffs_job.h>
#endif
#ifdef CGLIB_HAVE_VIEWER
#include <cglib/gui/viewer.h>
#endif

#include "console_report.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

namespace jobs = cglib::jobs;

constexpr const char* usage_line = "usage: cg [JOB...] [OPTION...]";

/// A command line cg cannot run: one line naming the option, without the leading "cg: ".
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// ==== The option table ===================================================================

/// cg's options on CLI11, which only splits the arguments: each option's text comes back as
/// typed and cg reads it, so that every mistake gets one plain line of cg's own, and the
/// help shows an option, the name of its value and its text, nothing else.
class OptionTable
{
public:
    /// Reads the text given to `option` into the command line; throws `UsageError` naming
    /// the option for a text it cannot take.
    using Reader = std::function<void(const std::string& option, const std::string& text)>;

    OptionTable()
    {
        m_app.set_help_flag(); // --help is one of the table's flags
        m_app.allow_extras(); // reported by `parse`, in cg's words
    }

    /// The first lines of the help.
    void describe(const std::string& description) { m_description = description; }
    /// The heading, in the help, of the options added after it.
    void group(const std::string& heading) { m_heading = heading; }
    /// A flag: `given` becomes true when the command line has it.
    void flag(const std::string& name, bool& given, const std::string& help)
    {
        // Not CLI11's add_flag, which reads "--name=1" as "--name": this keeps the value, to refuse it.
        add(name, "", help, m_app.add_option(name)->expected(0, 0), &given, nullptr);
    }
    /// An option that takes one value, `value_name` in the help.
    void option(const std::string& name, const std::string& value_name, const std::string& help, Reader read)
    {
        add(name, value_name, help, m_app.add_option(name), nullptr, std::move(read));
    }

    /// Splits `argv` and checks how each option is written: known, given at most once, a
    /// flag without a value and an option with one. Sets the flags; the values are read by
    /// `read_values`, so that --help shows the help whatever they are.
    void parse(int argc, char** argv)
    {
        // CLI11 takes the argument after an option as its value whatever it is (so that
        // "--sigma -1" works), and refuses in its own words an option with none after it.
        if (argc > 1) {
            const std::string last = argv[argc - 1];
            const std::size_t equals = last.find('=');
            const Entry* entry = named_in(last);
            if (entry && entry->read && (equals == std::string::npos || equals + 1 == last.size()))
                throw UsageError(needs_value(*entry));
        }
        m_app.parse(argc, argv);
        // Before the arguments left over: an option taken as the value of the one before it
        // ("--threads --output-dir out") leaves that one's value over.
        for (const Entry& entry : m_entries)
            for (const std::string& text : entry.option->results())
                if (entry.read && (text.empty() || named_in(text)))
                    throw UsageError(needs_value(entry));
        if (const std::vector<std::string> extras = m_app.remaining(); !extras.empty()) {
            const std::string& extra = extras.front();
            const std::size_t dashes = extra.find_first_not_of('-'); // "-x" and "--x" are options, "-5" is not
            throw UsageError((dashes == 1 || dashes == 2) && std::isalpha(static_cast<unsigned char>(extra[dashes]))
                    ? "unknown option " + extra.substr(0, extra.find('='))
                    : "'" + extra + "' is neither an option nor the value of one");
        }
        for (const Entry& entry : m_entries) {
            const std::vector<std::string>& texts = entry.option->results();
            if (texts.size() > 1)
                throw UsageError(entry.name + " was given "
                    + (texts.size() == 2 ? std::string("twice") : std::to_string(texts.size()) + " times")
                    + "; give it once");
            if (texts.size() == 1 && entry.flag && !texts[0].empty())
                throw UsageError(entry.name + " takes no value, got '" + entry.name + "=" + texts[0] + "'");
            if (texts.size() == 1 && entry.flag)
                *entry.flag = true;
        }
    }

    /// Reads the value of every option given, in the order of the table.
    void read_values() const
    {
        for (const Entry& entry : m_entries)
            if (entry.read && entry.option->count() == 1)
                entry.read(entry.name, entry.option->results()[0]);
    }

    /// The description, the usage line, and every option under its heading.
    std::string help() const
    {
        constexpr std::size_t column = 34; // where the options' texts start
        std::string text = m_description + "\n" + usage_line + "\n";
        for (std::size_t i = 0; i < m_entries.size(); ++i) {
            const Entry& entry = m_entries[i];
            if (i == 0 || entry.heading != m_entries[i - 1].heading)
                text += "\n" + entry.heading + ":\n";
            std::string left = "  " + entry.name + (entry.value_name.empty() ? "" : " " + entry.value_name);
            left += left.size() < column ? std::string(column - left.size(), ' ') : "\n" + std::string(column, ' ');
            text += left + entry.help + "\n";
        }
        return text;
    }

private:
    struct Entry {
        std::string heading, name, value_name, help;
        CLI::Option* option;
        bool* flag; // a flag's
        Reader read; // an option's
    };

    void add(const std::string& name, const std::string& value_name, const std::string& help, CLI::Option* option,
        bool* flag, Reader read)
    {
        // Every text of every occurrence, so that `parse` sees an option given twice.
        option->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
        m_entries.push_back({ m_heading, name, value_name, help, option, flag, std::move(read) });
    }
    // The option `argument` names, as "--name" or "--name=value"; none for another.
    const Entry* named_in(const std::string& argument) const
    {
        const std::string name = argument.substr(0, argument.find('='));
        for (const Entry& entry : m_entries)
            if (entry.name == name)
                return &entry;
        return nullptr;
    }
    static std::string needs_value(const Entry& entry)
    {
        return entry.name + " needs a value: " + entry.name + " " + entry.value_name;
    }

    CLI::App m_app;
    std::string m_description, m_heading = "Options";
    std::vector<Entry> m_entries;
};

// ==== Reading values =====================================================================
// Each throws UsageError naming `option` for a text it cannot take.

using Reader = OptionTable::Reader;

// The whole of `text` as a T, an integer or floating-point type, of at least `low`.
template <class T>
T number(const std::string& option, const std::string& text, T low = std::numeric_limits<T>::lowest())
{
    T value {};
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value);
    if (stop != end || error == std::errc::invalid_argument || (error == std::errc() && value < low))
        throw UsageError(option + ": '" + text + "' is not " + (std::is_integral_v<T> ? "a whole number" : "a number")
            + (low == std::numeric_limits<T>::lowest() ? "" : " >= " + std::to_string(low)));
    if (error != std::errc())
        throw UsageError(option + ": '" + text + "' is out of range");
    return value;
}

// `text` cut at every `delimiter`, empty parts kept: "1,,2" gives "1", "", "2".
std::vector<std::string> split(const std::string& text, char delimiter)
{
    std::vector<std::string> parts(1);
    for (const char c : text)
        if (c == delimiter)
            parts.emplace_back();
        else
            parts.back() += c;
    return parts;
}

// Two whole numbers with `delimiter` between them, as `form` (for the message) says.
glm::ivec2 two_numbers(const std::string& option, const std::string& text, char delimiter, const std::string& form)
{
    const std::vector<std::string> parts = split(text, delimiter);
    if (parts.size() != 2 || parts[0].empty() || parts[1].empty())
        throw UsageError(option + ": '" + text + "' is not " + form);
    return { number<int>(option, parts[0]), number<int>(option, parts[1]) };
}

Reader text_into(std::string& into)
{
    return [&into](const std::string&, const std::string& text) { into = text; };
}

// A number of type N of at least `low`, into an N or an std::optional<N>.
template <class N, class T> Reader number_into(T& into, N low = std::numeric_limits<N>::lowest())
{
    return [&into, low](const std::string& option, const std::string& text) { into = number<N>(option, text, low); };
}

// One of `names`, stored as what it stands for.
template <class T> Reader choice_into(T& into, std::vector<std::pair<std::string, T>> names)
{
    return [&into, names = std::move(names)](const std::string& option, const std::string& text) {
        std::string list;
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (names[i].first == text) {
                into = names[i].second;
                return;
            }
            list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i].first;
        }
        throw UsageError(option + ": '" + text + "' is not " + list);
    };
}

// ==== The command line ===================================================================

struct CommandLine {
    bool help = false;
    bool gauss = false, bvh = false, fourier = false, tradeoffs = false, quick = false;
    std::string output_dir; // empty: the project's assignment_images/
    int threads = 0; // 0: all hardware threads
    double max_work = 0.0; // 0: the job layer's limit
    jobs::GaussOptions gauss_options;
    jobs::BvhOptions bvh_options;
    jobs::FourierOptions fourier_options;
    std::optional<cglib::RenderMode> mode; // none: every mode
    std::string viewer_scene, viewer_image, screenshot;
    long frames = 0;

    bool batch() const { return gauss || bvh || fourier || tradeoffs; }
};

void define_options(OptionTable& o, CommandLine& c)
{
    o.describe("cg: exercise sheet 4 (Gaussian filter, BVH, Fourier). Without a job it opens the viewer.");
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
#if CGLIB_INSTRUCTOR_EDITION
    o.flag("--tradeoffs", c.tradeoffs,
        "measure the speed/accuracy trade of every setting: report.md, CSVs and plots in tradeoffs/");
    o.flag("--quick", c.quick, "with --tradeoffs: fewer sizes and repetitions (under a minute)");
#endif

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
    o.option("--builder", "KIND",
        jobs::framework_methods ? "median (the sheet's, default) or sah" : "median (the sheet's)",
        choice_into(
            b.config.builder, { { "median", jobs::BvhBuildMethod::Median }, { "sah", jobs::BvhBuildMethod::SAH } }));
    o.option("--leaf-size", "N",
        "at most N triangles per leaf, 1 to 255, with --builder sah (default and the median builder's: 8)",
        number_into<int>(b.config.max_triangles_in_leaf));
    o.option("--intersector", "KIND", "moller or watertight (default)",
        choice_into(b.config.intersector,
            { { "moller", cglib::TriangleIntersector::MollerTrumbore },
                { "watertight", cglib::TriangleIntersector::Watertight } }));
    o.option("--traversal", "KIND",
        jobs::framework_methods
            ? "recursive (the exercise's BVH::intersect_recursive, default) or iterative (the framework's)"
            : "recursive (the exercise's BVH::intersect_recursive)",
        choice_into(b.config.traversal,
            { { "recursive", jobs::BvhTraversal::Recursive }, { "iterative", jobs::BvhTraversal::Iterative } }));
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
    o.option("--method", "M",
        jobs::framework_methods ? "dft (the exercise's DiscreteFourier2D::transform, default) or fft (the framework's)"
                                : "dft (the exercise's DiscreteFourier2D::transform)",
        choice_into(
            c.fourier_options.method, { { "dft", jobs::FourierMethod::DFT }, { "fft", jobs::FourierMethod::FFT } }));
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
    if (c.quick && !c.tradeoffs)
        throw UsageError("--quick is for --tradeoffs");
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
#if CGLIB_INSTRUCTOR_EDITION
    if (c.tradeoffs)
        jobs::run_tradeoffs_job({ c.quick }, folder, report);
#endif
    jobs::write_outputs(folder, outputs);
    if (!outputs.empty() || !c.tradeoffs)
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
