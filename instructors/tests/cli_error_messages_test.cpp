// cg's errors name the file, folder or option they are about, in one line: a scene whose
// camera cannot be used, an output folder that cannot take the results (refused before
// any work), and every mistake on the command line, in cg's words rather than its parser's;
// the help shows each option with the name of its value and its text, nothing else.
#include "cg_process.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;
using cglib_test::files_in;
using cglib_test::lines_of;
using cglib_test::run_cg_within;
using cglib_test::scratch_dir;

// Each run takes a fraction of a second; the deadline only ends one that hangs, with room
// for a loaded machine.
constexpr double deadline = 60.0; // seconds

std::string quoted(const fs::path& path)
{
    return "'" + path.string() + "'";
}

int line_count(const std::string& text)
{
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

void expect_contains(const std::string& text, const std::string& part)
{
    EXPECT_NE(text.find(part), std::string::npos) << "no '" << part << "' in:\n" << text;
}

/// A glTF scene of one triangle with corners `corners` (nine floats) in `name`.bin, plus
/// `extra` top-level members (which may replace "nodes" and "scenes").
fs::path write_scene(const fs::path& dir, const std::string& name, const std::vector<float>& corners,
    const std::string& nodes_and_extra = R"("nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}])")
{
    const auto bytes = static_cast<std::streamsize>(corners.size() * sizeof(float));
    std::ofstream(dir / (name + ".bin"), std::ios::binary).write(reinterpret_cast<const char*>(corners.data()), bytes);
    const fs::path path = dir / (name + ".gltf");
    std::ofstream(path) << R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": 36, "uri": ")"
                        << name << R"(.bin"}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], )"
                        << nodes_and_extra << "}";
    return path;
}

const std::vector<float> unit_triangle = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };

// Runs `arguments` and expects exit 1 with exactly one line of output, "cg: error: " and
// then `start`; returns that line.
std::string expect_one_error_line(const std::string& arguments, const std::string& start)
{
    const auto result = run_cg_within(arguments, deadline);
    EXPECT_EQ(result.exit_code, 1) << arguments << "\n" << result.output;
    EXPECT_EQ(line_count(result.output), 1) << "one line, before any job reports:\n" << result.output;
    EXPECT_EQ(result.output.rfind("cg: error: " + start, 0), 0u) << "expected 'cg: error: " << start << "...', got\n"
                                                                 << result.output;
    return result.output;
}

const std::string usage_line = "usage: cg [JOB...] [OPTION...]; cg --help lists every option";

// Runs `arguments` after an output folder in `dir` and expects a usage error: exit 2, the
// line "cg: " `message`, the usage line, nothing else and no file written.
void expect_usage_error(const fs::path& dir, const std::string& arguments, const std::string& message)
{
    const auto result = run_cg_within("--output-dir " + quoted(dir / "out") + " " + arguments, deadline);
    EXPECT_EQ(result.exit_code, 2) << arguments << "\n" << result.output;
    EXPECT_EQ(lines_of(result.output), (std::vector<std::string> { "cg: " + message, usage_line })) << arguments;
    EXPECT_TRUE(files_in(dir / "out").empty()) << arguments;
}

// The help's lines of the options, e.g. "  --output-dir DIR    write results into ...".
std::vector<std::string> option_lines_of_help()
{
    const auto help = run_cg_within("--help", deadline);
    EXPECT_EQ(help.exit_code, 0) << help.output;
    std::vector<std::string> options;
    for (const std::string& line : lines_of(help.output))
        if (line.rfind("  --", 0) == 0)
            options.push_back(line);
    return options;
}

// The flags the help lists: the options without the name of a value after them.
std::vector<std::string> flags_in_help()
{
    std::vector<std::string> flags;
    for (const std::string& line : option_lines_of_help()) {
        const std::string name = line.substr(2, line.find(' ', 2) - 2);
        const std::string rest = line.substr(2 + name.size());
        if (rest.empty() || rest.rfind("  ", 0) == 0)
            flags.push_back(name);
    }
    return flags;
}

} // namespace

TEST(CliErrorMessages, SceneCameraThatCannotBeUsedNamesTheScene)
{
    // A yfov just below pi passes the loader's check in double, and is 180 degrees in float.
    const fs::path dir = scratch_dir();
    const fs::path scene = write_scene(dir, "wide", unit_triangle, R"("cameras": [{"type": "perspective",
        "perspective": {"yfov": 3.1415926, "znear": 0.1}}],
      "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0.2, 0.2, 5]}], "scenes": [{"nodes": [0, 1]}])");
    const std::string job = "--bvh --mode normals --resolution 16x16 --scene-file " + quoted(scene) + " --output-dir "
        + quoted(dir / "out");
    const auto result = run_cg_within(job, deadline);
    EXPECT_EQ(result.exit_code, 1) << result.output;
    expect_contains(result.output,
        "cg: error: " + scene.string()
            + ": the scene's camera cannot be used: vertical "
              "field of view must be in (0, 180) degrees");
    expect_contains(result.output, "choose one with --camera");
    EXPECT_TRUE(files_in(dir / "out").empty());

    // What the message proposes works.
    const auto with_camera = run_cg_within(job + " --camera 0.2,0.2,5,0.2,0.2,0,60", deadline);
    EXPECT_EQ(with_camera.exit_code, 0) << with_camera.output;
    EXPECT_EQ(files_in(dir / "out"), std::vector<std::string> { "bvh_normals.png" });
}

TEST(CliErrorMessages, SceneThatNoCameraCanFrameNamesTheScene)
{
    // Finite corners near the float range: the framing camera stands beyond it.
    const fs::path dir = scratch_dir();
    const float big = 3e38f;
    const fs::path scene = write_scene(dir, "vast", { -big, -big, -big, big, -big, -big, -big, big, big });
    const auto result = run_cg_within("--bvh --mode normals --resolution 16x16 --scene-file " + quoted(scene)
            + " --output-dir " + quoted(dir / "out"),
        deadline);
    EXPECT_EQ(result.exit_code, 1) << result.output;
    expect_contains(result.output,
        "cg: error: " + scene.string()
            + ": no camera can frame the scene: eye, target and up must be finite; choose "
              "one with --camera");
    EXPECT_TRUE(files_in(dir / "out").empty());
}

TEST(CliErrorMessages, OutputFolderThatIsAFileIsRefusedBeforeAnyWork)
{
    const fs::path dir = scratch_dir();
    const fs::path file = dir / "results";
    std::ofstream(file) << "not a folder";
    for (const char* job : { "--fourier", "--gauss", "--bvh" }) {
        const std::string output
            = expect_one_error_line(std::string(job) + " --output-dir " + quoted(file), file.string() + ": ");
        expect_contains(output, "it is a file, not a folder");
    }
    const std::string output
        = expect_one_error_line("--fourier --output-dir " + quoted(file / "inside"), (file / "inside").string() + ": ");
    expect_contains(output, "cannot create the output folder: " + file.string() + " is a file, not a folder");
    EXPECT_EQ(files_in(dir), std::vector<std::string> { "results" });
}

TEST(CliErrorMessages, UnwritableOutputFolderIsRefusedBeforeAnyWork)
{
    const fs::path dir = scratch_dir();
    fs::path locked = dir / "locked";
    fs::create_directory(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    // Permissions do not hold the superuser back; /proc/self takes no new entries from anyone.
    const fs::path probe = locked / "probe";
    std::error_code error;
    if (fs::create_directory(probe, error)) {
        fs::remove(probe);
        locked = "/proc/self";
    }
    for (const fs::path& folder : { locked, locked / "new" }) {
        const std::string output
            = expect_one_error_line("--fourier --output-dir " + quoted(folder), folder.string() + ": ");
        expect_contains(output,
            folder == locked ? "cannot write into the output folder: "
                             : "cannot create the output folder in " + locked.string() + ": ");
    }
    fs::permissions(dir / "locked", fs::perms::owner_all);
    EXPECT_TRUE(files_in(dir / "locked").empty());
}

TEST(CliErrorMessages, ResolutionBelowOnePixelIsAUsageError)
{
    // 0x0 stands for the default size inside cg; typed, it is a size like any other.
    const fs::path dir = scratch_dir();
    for (const char* size : { "0x0", "0x5", "5x0", "-3x5", "4x-1", "-1x-1" })
        expect_usage_error(dir, std::string("--bvh --mode normals --resolution ") + size,
            std::string("--resolution: width and height must be from 1 to 16384, got ") + size);
    expect_usage_error(dir, "--resolution 0x0", "--resolution: width and height must be from 1 to 16384, got 0x0");
}

TEST(CliErrorMessages, ResolutionAboveTheLimitIsAUsageError)
{
    const fs::path dir = scratch_dir();
    for (const char* size : { "16385x16", "16x16385", "20000x10" })
        expect_usage_error(dir, std::string("--bvh --resolution ") + size,
            std::string("--resolution: width and height must be from 1 to 16384, got ") + size);
    expect_usage_error(dir, "--bvh --resolution 99999999999x2", "--resolution: '99999999999' is out of range");
}

TEST(CliErrorMessages, ResolutionThatIsNotWidthByHeightIsAUsageError)
{
    const fs::path dir = scratch_dir();
    for (const char* text : { "640", "4x5x6", "4x", "x4", "640,480" })
        expect_usage_error(dir, std::string("--bvh --resolution ") + text,
            std::string("--resolution: '") + text + "' is not WIDTHxHEIGHT, e.g. 1024x768");
    expect_usage_error(dir, "--bvh --resolution axb", "--resolution: 'a' is not a whole number");
    expect_usage_error(dir, "--bvh --resolution 64x4.5", "--resolution: '4.5' is not a whole number");
}

TEST(CliErrorMessages, FlagGivenAValueIsAUsageError)
{
    const fs::path dir = scratch_dir();
    const std::vector<std::string> flags = flags_in_help();
    for (const char* flag : { "--help", "--gauss", "--bvh", "--fourier" })
        EXPECT_NE(std::find(flags.begin(), flags.end(), flag), flags.end()) << flag << " is a flag of the help";
    for (const std::string& flag : flags)
        for (const char* value : { "1", "0", "true", "false", "yes" })
            expect_usage_error(dir, flag + "=" + value, flag + " takes no value, got '" + flag + "=" + value + "'");
    expect_usage_error(dir, "--gauss --bvh=1", "--bvh takes no value, got '--bvh=1'");
}

TEST(CliErrorMessages, OptionGivenTwiceIsAUsageError)
{
    // The second would silently win over the first; same values are refused alike.
    const fs::path dir = scratch_dir();
    expect_usage_error(dir, "--bvh --output-dir " + quoted(dir / "a"), "--output-dir was given twice; give it once");
    expect_usage_error(dir, "--gauss --threads 2 --threads=2", "--threads was given twice; give it once");
    expect_usage_error(dir, "--gauss --sigma 1 --sigma 2 --sigma 3", "--sigma was given 3 times; give it once");
    expect_usage_error(
        dir, "--bvh --resolution 16x16 --resolution 32x32", "--resolution was given twice; give it once");
    EXPECT_FALSE(fs::exists(dir / "a"));
}

TEST(CliErrorMessages, FlagGivenTwiceIsAUsageError)
{
    // Like an option: every option and flag is given at most once.
    const fs::path dir = scratch_dir();
    const std::vector<std::string> flags = flags_in_help();
    ASSERT_FALSE(flags.empty());
    for (const std::string& flag : flags)
        expect_usage_error(dir, flag + " " + flag, flag + " was given twice; give it once");
    expect_usage_error(dir, "--bvh --gauss --bvh", "--bvh was given twice; give it once");
}

TEST(CliErrorMessages, EveryMistakeOnTheCommandLineIsOnePlainLineNamingTheOption)
{
    const fs::path dir = scratch_dir();
    const std::pair<const char*, const char*> cases[] = {
        { "--gauss --frobnicate", "unknown option --frobnicate" },
        { "--gauss --frobnicate=3", "unknown option --frobnicate" },
        { "--gauss -x", "unknown option -x" },
        { "--gauss extra", "'extra' is neither an option nor the value of one" },
        { "--gauss --sigma 1 2", "'2' is neither an option nor the value of one" },
        { "--gauss --threads", "--threads needs a value: --threads N" },
        { "--gauss --threads --bvh", "--threads needs a value: --threads N" },
        { "--threads --gauss --sigma=", "--sigma needs a value: --sigma S" },
        { "--gauss --image-file= --sigma 2", "--image-file needs a value: --image-file FILE" },
        { "--gauss --image-file ''", "--image-file needs a value: --image-file FILE" },
        { "--gauss --image-file=", "--image-file needs a value: --image-file FILE" },
        { "--gauss --threads abc", "--threads: 'abc' is not a whole number >= 1" },
        { "--gauss --threads 0", "--threads: '0' is not a whole number >= 1" },
        { "--gauss --threads 1.5", "--threads: '1.5' is not a whole number >= 1" },
        { "--gauss --threads 99999999999", "--threads: '99999999999' is out of range" },
        { "--gauss --sigma x", "--sigma: 'x' is not a number" },
        { "--gauss --sigma 1e400", "--sigma: '1e400' is out of range" },
        { "--gauss --sigma 2 --kernel-size x", "--kernel-size: 'x' is not a whole number" },
        { "--gauss --wrap mirror", "--wrap: 'mirror' is not zero, clamp or repeat" },
        { "--bvh --mode fancy",
            "--mode: 'fancy' is not shaded, normals, intersection_time or aabb_intersection_count" },
        { "--bvh --builder quick", "--builder: 'quick' is not median or sah" },
        { "--bvh --intersector fast", "--intersector: 'fast' is not moller or watertight" },
        { "--bvh --traversal fast", "--traversal: 'fast' is not recursive or iterative" },
        { "--bvh --leaf-size x", "--leaf-size: 'x' is not a whole number" },
        { "--bvh --exposure x", "--exposure: 'x' is not a number" },
        { "--bvh --camera 1,2,3", "--camera: '1,2,3' is not seven numbers EX,EY,EZ,TX,TY,TZ,FOV" },
        { "--bvh --camera 1,2,3,4,5,6,7,8", "--camera: '1,2,3,4,5,6,7,8' is not seven numbers EX,EY,EZ,TX,TY,TZ,FOV" },
        { "--bvh --camera 1,2,3,4,5,6,x", "--camera: 'x' is not a number" },
        { "--bvh --inspect 5", "--inspect: '5' is not a pixel X,Y, e.g. 30,20" },
        { "--bvh --inspect a,b", "--inspect: 'a' is not a whole number" },
        { "--fourier --method fast", "--method: 'fast' is not dft or fft" },
        { "--fourier --decades x", "--decades: 'x' is not a number" },
        { "--frames 0", "--frames: '0' is not a whole number >= 1" },
    };
    for (const auto& [arguments, message] : cases)
        expect_usage_error(dir, arguments, message);
}

TEST(CliErrorMessages, HelpShowsEachOptionItsValueAndItsTextOnly)
{
    const auto help = run_cg_within("--help", deadline);
    ASSERT_EQ(help.exit_code, 0) << help.output;
    // What CLI11's own help adds: counts of values, requirements, defaults, type names, choices.
    for (const char* decoration : { " x 2", " x 7", "Needs:", "Excludes:", "REQUIRED", "At Most", "At least",
             "[default", "TEXT", " INT", "FLOAT", "ENUM", "{", "}", "->", " in [" })
        EXPECT_EQ(help.output.find(decoration), std::string::npos) << "'" << decoration << "' in:\n" << help.output;
    const std::vector<std::string> options = option_lines_of_help();
    for (const char* start : { "  --resolution WxH  ", "  --camera EX,EY,EZ,TX,TY,TZ,FOV  ", "  --inspect X,Y  ",
             "  --bvh  ", "  --output-dir DIR  ", "  --wrap MODE  " })
        EXPECT_NE(std::find_if(options.begin(), options.end(),
                      [&](const std::string& line) { return line.rfind(start, 0) == 0; }),
            options.end())
            << "no line starting '" << start << "' in:\n"
            << help.output;
    // Each option's line: its name and the name of its value if it takes one, then (on the
    // next line if they are long) its text.
    for (const std::string& line : options) {
        const auto gap = line.find("  ", 2);
        const std::string left = line.substr(2, gap == std::string::npos ? std::string::npos : gap - 2);
        EXPECT_LE(std::count(left.begin(), left.end(), ' '), 1) << "more than an option and its value: " << line;
    }
}

TEST(CliErrorMessages, ControlCharactersInAnArgumentAreShownEscaped)
{
    // The shell passes the newline, tab and escape inside the quotes to cg as they are.
    const fs::path dir = scratch_dir();
    expect_usage_error(dir, "--gauss --threads '1\n2'", R"(--threads: '1\n2' is not a whole number >= 1)");
    expect_usage_error(dir, "--gauss '--frobnicate\t'", R"(unknown option --frobnicate\t)");
    expect_usage_error(dir, "--bvh --mode 'sh\x1b[31maded'",
        "--mode: 'sh\\x1b[31maded' is not shaded, normals, intersection_time or aabb_intersection_count");
    expect_usage_error(dir, "--gauss --max-work '5\n'",
        "--max-work: '5\\n' is not a number of work units > 0 (e.g. 5e10, or inf for no limit)");
}
