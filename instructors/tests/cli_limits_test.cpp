// cg refuses a job above the work limit, or one whose images would not fit in memory, at
// once and in one line that names the input, the estimate, the limit and how to lift it.
// Every run has a deadline: a job that should have been refused fails its test instead of
// running for hours.
#include "cg_process.h"
#include "test_support.h"

#include <cglib/core/pfm.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using cglib_test::files_in;
using cglib_test::lines_of;
using cglib_test::run_cg_within;
using cglib_test::scratch_dir;

// The refusals take a fraction of a second, the renders stopped at the limit a few seconds
// of CPU time; the deadline only ends a job that runs on past the limit.
constexpr double deadline = 60.0; // seconds

std::string quoted(const fs::path& path)
{
    return "'" + path.string() + "'";
}

const std::string small_room = quoted(fs::path(CGLIB_ASSETS_DIR) / "scenes" / "small_room.glb");

// The one line of cg's output that starts with "cg: error: " (fails the test unless there
// is exactly one, and it is the last).
std::string error_line(const cglib_test::CommandResult& result)
{
    const std::vector<std::string> lines = lines_of(result.output);
    const auto errors = std::count_if(
        lines.begin(), lines.end(), [](const std::string& line) { return line.rfind("cg: error: ", 0) == 0; });
    EXPECT_EQ(errors, 1) << result.output;
    EXPECT_FALSE(lines.empty() || lines.back().rfind("cg: error: ", 0) != 0) << "the error comes last:\n"
                                                                             << result.output;
    return lines.empty() ? std::string() : lines.back();
}

void expect_contains(const std::string& text, const std::string& part)
{
    EXPECT_NE(text.find(part), std::string::npos) << "no '" << part << "' in: " << text;
}

// The limit the message suggests: the N of "lift it with --max-work N".
std::string suggested_limit(const std::string& message)
{
    const std::string key = "lift it with --max-work ";
    const auto at = message.find(key);
    if (at == std::string::npos)
        return "";
    const auto start = at + key.size();
    return message.substr(start, message.find_first_of(" ;", start) - start);
}

// A 41 x 23 image, so that what runs is fast.
fs::path write_small_image(const fs::path& dir)
{
    Image image(41, 23);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            image.setPixel(x, y, glm::vec4((x % 7) / 6.0f, (y % 5) / 4.0f, 0.5f, 1.0f));
    const fs::path path = dir / "small.png";
    image.save(path.string());
    return path;
}

// A glTF scene of `instances` copies of one square of two triangles at the same place, in
// front of the camera that frames it: every box overlaps every other, so every ray visits
// every leaf, which no estimate from the tree's depth sees.
fs::path write_stacked_scene(const fs::path& dir, int instances)
{
    const float square[6][3] = { { -1, -1, 0 }, { 1, -1, 0 }, { 1, 1, 0 }, { -1, -1, 0 }, { 1, 1, 0 }, { -1, 1, 0 } };
    std::ofstream(dir / "square.bin", std::ios::binary).write(reinterpret_cast<const char*>(square), sizeof square);
    std::string nodes, roots;
    for (int i = 0; i < instances; ++i) {
        nodes += std::string(i ? ", " : "") + R"({"mesh": 0})";
        roots += (i ? ", " : "") + std::to_string(i);
    }
    const fs::path path = dir / "stacked.gltf";
    std::ofstream(path) << R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": 72, "uri": "square.bin"}],
      "bufferViews": [{"buffer": 0, "byteLength": 72}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 6, "type": "VEC3",
                     "min": [-1, -1, 0], "max": [1, 1, 0]}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [)" << nodes
                        << R"(], "scenes": [{"nodes": [)" << roots << "]}]}";
    return path;
}

} // namespace

TEST(CliLimits, StackedInstancesStopAtTheLimitWhileTheyRender)
{
    // 20000 squares on top of each other: the estimate from the tree's depth is 4e8 work units,
    // but each ray tests all 40000 triangles, some 6e10 work units in all, minutes of work.
    // Stopped once the tests it counts pass the limit of 1e9, after a few seconds.
    const fs::path dir = scratch_dir();
    const fs::path scene = write_stacked_scene(dir, 20000);
    const auto result
        = run_cg_within("--bvh --mode normals --scene-file " + quoted(scene) + " --output-dir " + quoted(dir / "out"),
            deadline, "CGLIB_MAX_WORK=1e9");
    EXPECT_EQ(result.exit_code, 1) << result.output;
    const std::string error = error_line(result);
    expect_contains(error, "cg: error: " + scene.string() + ": rendering 1 mode(s) at 1024x768");
    expect_contains(error, "passed the limit of 1.0e9 work units that CGLIB_MAX_WORK sets while it ran");
    expect_contains(error, "of its pixels, so all of it needs about ");
    expect_contains(error, "--max-work ");
    // What it suggests is what all of it needs: some 6e10 work units, far above the estimate.
    const double suggested = std::strtod(suggested_limit(error).c_str(), nullptr);
    EXPECT_GT(suggested, 1e10) << error;
    EXPECT_TRUE(files_in(dir / "out").empty());
}

TEST(CliLimits, StackedInstancesStopAtTheLimitInAnInspection)
{
    const fs::path dir = scratch_dir();
    const fs::path scene = write_stacked_scene(dir, 20000);
    const auto result = run_cg_within(
        "--bvh --inspect 500,400 --mode normals --scene-file " + quoted(scene) + " --output-dir " + quoted(dir / "out"),
        deadline, "CGLIB_MAX_WORK=1e9");
    EXPECT_EQ(result.exit_code, 1) << result.output;
    const std::string error = error_line(result);
    expect_contains(error, "stacked.gltf: rendering Normals at 1024x768 passed the limit of 1.0e9 work units");
    EXPECT_TRUE(files_in(dir / "out").empty());
}

TEST(CliLimits, MillionByOneSpectrumIsRefusedAtOnce)
{
    // The sheet's DFT costs M N (M + N): 10^12 complex multiply-adds here, hours of work.
    const fs::path dir = scratch_dir();
    Image spectrum(1000000, 1);
    for (int x = 0; x < spectrum.width(); ++x)
        spectrum.setPixel(x, 0, glm::vec4(x == 500000 ? 1.0f : 0.0f, 0.0f, 0.0f, 1.0f));
    const fs::path file = dir / "long.pfm";
    cglib::write_pfm(spectrum, file.string());

    const auto result
        = run_cg_within("--fourier --spectrum " + quoted(file) + " --output-dir " + quoted(dir / "out"), deadline);
    EXPECT_EQ(result.exit_code, 1) << result.output;
    const std::string error = error_line(result);
    expect_contains(error, "cg: error: " + file.string() + ": ");
    expect_contains(error, "1000000x1");
    expect_contains(error, "limit of 2.0e10");
    expect_contains(error, "--max-work 3.1e12");
    expect_contains(error, "CGLIB_MAX_WORK=3.1e12");
    EXPECT_EQ(lines_of(result.output).size(), 1u) << "refused before the job reports anything:\n" << result.output;
    EXPECT_TRUE(files_in(dir / "out").empty());
}

TEST(CliLimits, HugeRenderIsRefusedBeforeItStarts)
{
    const fs::path dir = scratch_dir();
    const auto result = run_cg_within(
        "--bvh --scene-file " + small_room + " --resolution 16384x16384 --output-dir " + quoted(dir), deadline);
    EXPECT_EQ(result.exit_code, 1) << result.output;
    const std::string error = error_line(result);
    expect_contains(error, "small_room.glb: rendering 4 mode(s) at 16384x16384");
    expect_contains(error, "work units");
    expect_contains(error, "--max-work ");
    expect_contains(error, "CGLIB_MAX_WORK=");
    EXPECT_EQ(result.output.find("tiles"), std::string::npos) << "no render started:\n" << result.output;
    EXPECT_TRUE(files_in(dir).empty());
}

// An inspection renders one mode under the trace: that render is checked like the others.
TEST(CliLimits, HugeInspectionIsRefusedBeforeItStarts)
{
    const fs::path dir = scratch_dir();
    const auto result = run_cg_within("--bvh --inspect 0,0 --mode normals --scene-file " + small_room
            + " --resolution 16384x16384 --output-dir " + quoted(dir),
        deadline);
    EXPECT_EQ(result.exit_code, 1) << result.output;
    const std::string error = error_line(result);
    expect_contains(error, "small_room.glb: rendering 1 mode(s) at 16384x16384");
    expect_contains(error, "--max-work ");
    EXPECT_EQ(result.output.find("inspected pixel"), std::string::npos) << "no trace was made:\n" << result.output;
    EXPECT_TRUE(files_in(dir).empty());
}

TEST(CliLimits, LoweredLimitNamesWhereItComesFromAndItsSuggestionRuns)
{
    const fs::path dir = scratch_dir();
    const std::string image = quoted(write_small_image(dir));
    const std::string job = "--gauss --image-file " + image + " --output-dir " + quoted(dir / "out");

    const auto by_option = run_cg_within(job + " --max-work 1000", deadline);
    EXPECT_EQ(by_option.exit_code, 1) << by_option.output;
    const std::string option_error = error_line(by_option);
    expect_contains(option_error, "small.png: filtering 41x23 pixels");
    expect_contains(option_error, "limit of 1000 that --max-work sets");

    const auto by_environment = run_cg_within(job, deadline, "CGLIB_MAX_WORK=1000");
    EXPECT_EQ(by_environment.exit_code, 1) << by_environment.output;
    expect_contains(error_line(by_environment), "limit of 1000 that CGLIB_MAX_WORK sets");

    const auto option_wins = run_cg_within(job + " --max-work 1000", deadline, "CGLIB_MAX_WORK=1e12");
    EXPECT_EQ(option_wins.exit_code, 1) << "--max-work wins over CGLIB_MAX_WORK:\n" << option_wins.output;
    EXPECT_TRUE(files_in(dir / "out").empty());

    // The limit the message suggests is enough for the job.
    const std::string suggestion = suggested_limit(option_error);
    ASSERT_FALSE(suggestion.empty()) << option_error;
    const auto lifted = run_cg_within(job + " --max-work " + suggestion, deadline);
    EXPECT_EQ(lifted.exit_code, 0) << "--max-work " << suggestion << ":\n" << lifted.output;
    EXPECT_EQ(files_in(dir / "out").size(), 5u) << lifted.output;
}

TEST(CliLimits, MalformedLimitsAreRefusedNamingTheirSetting)
{
    const fs::path dir = scratch_dir();
    const std::string job
        = "--gauss --image-file " + quoted(write_small_image(dir)) + " --output-dir " + quoted(dir / "out");
    // More spellings in WorkLimit.MalformedEnvironmentIsAnErrorNamingIt; here: what cg does.
    for (const char* text : { "0", "lots", "1e400" }) {
        const auto option = run_cg_within(job + " --max-work " + text, deadline);
        EXPECT_EQ(option.exit_code, 2) << text << "\n" << option.output;
        expect_contains(option.output, std::string("cg: --max-work: '") + text + "'");

        const auto environment = run_cg_within(job, deadline, std::string("CGLIB_MAX_WORK=") + text);
        EXPECT_EQ(environment.exit_code, 1) << text << "\n" << environment.output;
        expect_contains(error_line(environment), std::string("CGLIB_MAX_WORK: '") + text + "'");
    }
    EXPECT_TRUE(files_in(dir / "out").empty());
}

TEST(CliLimits, RenderBeyondTheMemoryIsRefusedBeforeItAllocates)
{
    // 4096 x 4096 pictures take 256 MiB each; CGLIB_MAX_IMAGE_BYTES stands for a small machine.
    const fs::path dir = scratch_dir();
    const auto result = run_cg_within(
        "--bvh --scene-file " + small_room + " --resolution 4096x4096 --max-work inf --output-dir " + quoted(dir),
        deadline, "CGLIB_MAX_IMAGE_BYTES=64M");
    EXPECT_EQ(result.exit_code, 1) << result.output;
    const std::string error = error_line(result);
    expect_contains(error, "small_room.glb: rendering 4 mode(s) at 4096x4096 needs about");
    expect_contains(error, "of memory, more than the 64.0 MiB that CGLIB_MAX_IMAGE_BYTES allows");
    EXPECT_EQ(result.output.find("bad_alloc"), std::string::npos) << result.output;
    EXPECT_TRUE(files_in(dir).empty());
}

TEST(CliLimits, FiltersBeyondTheMemoryAreRefusedBeforeTheyAllocate)
{
    // The image (15 KiB as floats) may be decoded; its six copies of the job may not.
    const fs::path dir = scratch_dir();
    const auto result = run_cg_within(
        "--gauss --image-file " + quoted(write_small_image(dir)) + " --output-dir " + quoted(dir / "out"), deadline,
        "CGLIB_MAX_IMAGE_BYTES=40K");
    EXPECT_EQ(result.exit_code, 1) << result.output;
    const std::string error = error_line(result);
    expect_contains(error, "small.png: filtering 41x23 pixels for the sheet's settings needs about");
    expect_contains(error, "that CGLIB_MAX_IMAGE_BYTES allows");
    EXPECT_TRUE(files_in(dir / "out").empty());
}
