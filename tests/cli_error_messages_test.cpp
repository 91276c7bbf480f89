// cg's errors name the file, folder or option they are about, in one line: a scene whose
// camera cannot be used, an output folder that cannot take the results (refused before
// any work).
#include "cg_process.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using cglib_test::files_in;
using cglib_test::run_cg_within;
using cglib_test::scratch_dir;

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
      "buffers": [{"byteLength": 36, "uri": ")" << name << R"(.bin"}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], )"
                        << nodes_and_extra << "}";
    return path;
}

const std::vector<float> unit_triangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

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

} // namespace

TEST(CliErrorMessages, SceneCameraThatCannotBeUsedNamesTheScene)
{
    // A yfov just below pi passes the loader's check in double, and is 180 degrees in float.
    const fs::path dir = scratch_dir();
    const fs::path scene = write_scene(dir, "wide", unit_triangle, R"("cameras": [{"type": "perspective",
        "perspective": {"yfov": 3.1415926, "znear": 0.1}}],
      "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0.2, 0.2, 5]}], "scenes": [{"nodes": [0, 1]}])");
    const std::string job = "--bvh --mode normals --resolution 16x16 --scene-file " + quoted(scene) +
                            " --output-dir " + quoted(dir / "out");
    const auto result = run_cg_within(job, deadline);
    EXPECT_EQ(result.exit_code, 1) << result.output;
    expect_contains(result.output, "cg: error: " + scene.string() + ": the scene's camera cannot be used: vertical "
                                   "field of view must be in (0, 180) degrees");
    expect_contains(result.output, "choose one with --camera");
    EXPECT_TRUE(files_in(dir / "out").empty());

    // What the message proposes works.
    const auto with_camera = run_cg_within(job + " --camera 0.2,0.2,5,0.2,0.2,0,60", deadline);
    EXPECT_EQ(with_camera.exit_code, 0) << with_camera.output;
    EXPECT_EQ(files_in(dir / "out"), std::vector<std::string>{"bvh_normals.png"});
}

TEST(CliErrorMessages, SceneThatNoCameraCanFrameNamesTheScene)
{
    // Finite corners near the float range: the framing camera stands beyond it.
    const fs::path dir = scratch_dir();
    const float big = 3e38f;
    const fs::path scene = write_scene(dir, "vast", {-big, -big, -big, big, -big, -big, -big, big, big});
    const auto result = run_cg_within("--bvh --mode normals --resolution 16x16 --scene-file " + quoted(scene) +
                                          " --output-dir " + quoted(dir / "out"),
                                      deadline);
    EXPECT_EQ(result.exit_code, 1) << result.output;
    expect_contains(result.output, "cg: error: " + scene.string() +
                                       ": no camera can frame the scene: eye, target and up must be finite; choose "
                                       "one with --camera");
    EXPECT_TRUE(files_in(dir / "out").empty());
}

TEST(CliErrorMessages, OutputFolderThatIsAFileIsRefusedBeforeAnyWork)
{
    const fs::path dir = scratch_dir();
    const fs::path file = dir / "results";
    std::ofstream(file) << "not a folder";
    for (const char* job : {"--fourier", "--gauss", "--bvh"}) {
        const std::string output = expect_one_error_line(std::string(job) + " --output-dir " + quoted(file),
                                                         file.string() + ": ");
        expect_contains(output, "it is a file, not a folder");
    }
    const std::string output = expect_one_error_line("--fourier --output-dir " + quoted(file / "inside"),
                                                     (file / "inside").string() + ": ");
    expect_contains(output, "cannot create the output folder: " + file.string() + " is a file, not a folder");
    EXPECT_EQ(files_in(dir), std::vector<std::string>{"results"});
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
    for (const fs::path& folder : {locked, locked / "new"}) {
        const std::string output =
            expect_one_error_line("--fourier --output-dir " + quoted(folder), folder.string() + ": ");
        expect_contains(output, folder == locked ? "cannot write into the output folder: "
                                                 : "cannot create the output folder in " + locked.string() + ": ");
    }
    fs::permissions(dir / "locked", fs::perms::owner_all);
    EXPECT_TRUE(files_in(dir / "locked").empty());
}
