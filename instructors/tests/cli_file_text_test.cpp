// Text from an input file in cg's errors: a scene's URI or a PFM header holding a newline,
// an escape sequence or a NUL is shown escaped, so the error stays one line that ends with
// its reason and leaves the terminal as it was.
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

/// cg run with `arguments`: its exit status and what it wrote to standard error alone.
cglib_test::CommandResult run_cg_stderr(const std::string& arguments)
{
    return cglib_test::run_command(std::string("( '") + CGLIB_CG_PATH + "' " + arguments + " 2>&1 >/dev/null )");
}

/// A scene in `dir` of one triangle whose buffer has the URI `uri`, as written in the JSON.
fs::path scene_with_buffer_uri(const fs::path& dir, const std::string& uri)
{
    const fs::path path = dir / "scene.gltf";
    std::ofstream(path, std::ios::binary) << R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": 36, "uri": ")"
                                          << uri << R"("}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})";
    return path;
}

/// True if `text` holds a byte below 0x20 other than newline, or DEL.
bool has_control_bytes(const std::string& text)
{
    return std::any_of(text.begin(), text.end(), [](char c) {
        const auto byte = static_cast<unsigned char>(c);
        return (byte < 0x20 && byte != '\n') || byte == 0x7f;
    });
}

/// cg must exit 1 with exactly one line on stderr, "cg: error: FILE: ...", that holds
/// `shown` and, after it, `reason`.
void expect_one_escaped_line(
    const cglib_test::CommandResult& result, const fs::path& file, const std::string& shown, const std::string& reason)
{
    const std::string& err = result.output;
    EXPECT_EQ(result.exit_code, 1) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line:\n" << err;
    EXPECT_EQ(err.rfind("cg: error: " + file.string() + ": ", 0), 0u) << "names the file:\n" << err;
    EXPECT_FALSE(has_control_bytes(err)) << err;
    const std::size_t at = err.find(shown);
    ASSERT_NE(at, std::string::npos) << "no '" << shown << "' in:\n" << err;
    EXPECT_NE(err.find(reason, at + shown.size()), std::string::npos)
        << "no '" << reason << "' after '" << shown << "' in:\n"
        << err;
}

std::string bvh_job(const fs::path& scene, const fs::path& dir)
{
    return "--bvh --scene-file '" + scene.string() + "' --output-dir '" + (dir / "out").string() + "'";
}

} // namespace

TEST(CliFileText, NewlineInASceneUriIsShownAsBackslashN)
{
    const fs::path dir = cglib_test::scratch_dir();
    const fs::path scene = scene_with_buffer_uri(dir, "part%0Aline.bin");
    expect_one_escaped_line(run_cg_stderr(bvh_job(scene, dir)), scene, R"('part\nline.bin')", "no such file");
}

TEST(CliFileText, EscapeSequenceInASceneUriIsShownAsHex)
{
    const fs::path dir = cglib_test::scratch_dir();
    const fs::path scene = scene_with_buffer_uri(dir, "red%1B[31mtext.bin");
    expect_one_escaped_line(run_cg_stderr(bvh_job(scene, dir)), scene, R"('red\x1b[31mtext.bin')", "no such file");
}

TEST(CliFileText, NulInASceneUriDoesNotCutTheMessage)
{
    const fs::path dir = cglib_test::scratch_dir();
    const fs::path scene = scene_with_buffer_uri(dir, "cut%00here.bin");
    expect_one_escaped_line(run_cg_stderr(bvh_job(scene, dir)), scene, R"('cut\0here.bin')", "it contains a NUL byte");
}

TEST(CliFileText, JsonEscapesInASceneUriAreShownEscaped)
{
    const fs::path dir = cglib_test::scratch_dir();
    const fs::path scene = scene_with_buffer_uri(dir, R"(a\nb\u001b[31mc\td.bin)");
    expect_one_escaped_line(run_cg_stderr(bvh_job(scene, dir)), scene, R"('a\nb\x1b[31mc\td.bin')", "no such file");
}

TEST(CliFileText, OverlongSceneUriIsCut)
{
    const fs::path dir = cglib_test::scratch_dir();
    // Short folder names, so that the path stays within what the system looks up.
    std::string uri;
    for (int i = 0; i < 100; ++i)
        uri += "folder" + std::to_string(i) + "/";
    uri += "scene.bin";
    const fs::path scene = scene_with_buffer_uri(dir, uri);
    const auto result = run_cg_stderr(bvh_job(scene, dir));
    expect_one_escaped_line(result, scene,
        "'" + uri.substr(0, 200) + "... (cut, " + std::to_string(uri.size()) + " bytes in all)'", "no such file");
    EXPECT_EQ(result.output.find(uri.substr(0, 201)), std::string::npos) << result.output;
}

TEST(CliFileText, PfmHeaderIsShownEscaped)
{
    const fs::path dir = cglib_test::scratch_dir();
    const fs::path spectrum = dir / "spectrum.pfm";
    std::ofstream(spectrum, std::ios::binary) << "P\x1b[2J 4 3\n-1\n" << std::string(48, '\0');
    const auto result = run_cg_stderr(
        "--fourier --spectrum '" + spectrum.string() + "' --output-dir '" + (dir / "out").string() + "'");
    expect_one_escaped_line(result, spectrum, R"(magic is 'P\x1b[2J')", "expected 'PF' or 'Pf'");
}
