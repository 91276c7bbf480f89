// load_scene on files made to attack it: URIs that reach out of the file's folder, bytes in
// its messages that a terminal would obey, nesting and counts beyond its limits, and randomly
// corrupted files.
#include "gltf_test_files.h"
#include "test_support.h"

#include <cglib/rt/scene_file.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using namespace cglib_test;

// =========================================================================================
// URIs out of the file's folder
// =========================================================================================

namespace {

// A scene in dir/inner/ whose buffer URI is `uri`; the file the URI means exists (as
// dir/outside.bin, with the right size), so only the refusal can stop the loader.
std::string file_with_buffer_uri(const std::filesystem::path& dir, const std::string& uri)
{
    const Bytes b = one_triangle();
    write_file(dir / "outside.bin", std::string(b.data().begin(), b.data().end()));
    return write_file(dir / "inner" / "scene.gltf",
        R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": 72, "uri": ")"
            + uri + R"("}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})");
}

} // namespace

TEST(SceneLoaderBadFile, AbsoluteUriIsRefused)
{
    const auto dir = cglib_test::scratch_dir();
    const std::string absolute = std::filesystem::absolute(dir / "outside.bin").string();
    expect_load_error(
        file_with_buffer_uri(dir, absolute), "refused the external URI '" + absolute + "': it is an absolute path");
}

TEST(SceneLoaderBadFile, FileSchemeUriIsRefused)
{
    const auto dir = cglib_test::scratch_dir();
    const std::string uri = "file://" + std::filesystem::absolute(dir / "outside.bin").string();
    expect_load_error(file_with_buffer_uri(dir, uri), "file: URIs are not allowed");
}

TEST(SceneLoaderBadFile, OtherSchemesAreRefused)
{
    expect_load_error(
        file_with_buffer_uri(cglib_test::scratch_dir(), "http://example.com/outside.bin"), "scheme 'http:'");
}

TEST(SceneLoaderBadFile, UriLeavingTheFilesFolderIsRefused)
{
    for (const char* uri : { "../outside.bin", "sub/../../outside.bin", "%2e%2e/outside.bin", "./../outside.bin" }) {
        SCOPED_TRACE(uri);
        expect_load_error(file_with_buffer_uri(cglib_test::scratch_dir(), uri), "it leaves the file's folder");
    }
}

TEST(SceneLoaderBadFile, SymbolicLinkOutOfTheFolderIsRefused)
{
    const auto dir = cglib_test::scratch_dir();
    const std::string path = file_with_buffer_uri(dir, "link.bin");
    std::filesystem::create_symlink(dir / "outside.bin", dir / "inner" / "link.bin");
    expect_load_error(path, "a symbolic link leads out of the file's folder");
}

TEST(SceneLoaderBadFile, UriIsNotSearchedInTheWorkingFolder)
{
    // tinygltf on its own would also look for a buffer in the working folder.
    const auto dir = cglib_test::scratch_dir();
    const auto previous = std::filesystem::current_path();
    file_with_buffer_uri(dir, "outside.bin");
    std::filesystem::current_path(dir);
    const std::string path = (dir / "inner" / "scene.gltf").string();
    try {
        cglib::load_scene(path);
        ADD_FAILURE() << "the buffer was found in the working folder";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("outside.bin"), std::string::npos) << e.what();
    }
    std::filesystem::current_path(previous);
}

// =========================================================================================
// Messages, nesting and counts
// =========================================================================================

namespace {

/// The message of the error loading `path` throws, or "" if it loads.
std::string load_error(const std::string& path)
{
    try {
        cglib::load_scene(path);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

/// Writes `json` as scene.gltf into the test's scratch folder; the message of loading it.
std::string load_json_error(const std::string& json)
{
    return load_error(write_file(cglib_test::scratch_dir() / "scene.gltf", json));
}

/// True if `text` holds a byte a terminal would obey instead of showing.
bool has_control_bytes(const std::string& text)
{
    return std::any_of(text.begin(), text.end(),
        [](char c) { return static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f; });
}

} // namespace

TEST(SceneLoaderBadFile, ControlCharactersOfAUriAreEscapedInTheMessage)
{
    // Percent-encoded and JSON-escaped: the loader sees the decoded bytes either way.
    const std::tuple<const char*, const char*, const char*> cases[] = {
        { "part%0Aline.bin", R"('part\nline.bin': )", "no such file" },
        { R"(part\nline.bin)", R"('part\nline.bin': )", "no such file" },
        { "red%1B[31mtext.bin", R"('red\x1b[31mtext.bin': )", "no such file" },
        { "cut%00here.bin", R"('cut\0here.bin': )", "it contains a NUL byte" },
        { "back%5Cslash.bin", R"('back\\slash.bin': )", "it contains a backslash" },
        { "bad%FFbyte.bin", R"('bad\xffbyte.bin': )", "no such file" },
    };
    for (const auto& [uri, shown, reason] : cases) {
        SCOPED_TRACE(uri);
        const std::string message = load_error(file_with_buffer_uri(cglib_test::scratch_dir(), uri));
        EXPECT_FALSE(has_control_bytes(message)) << message;
        EXPECT_NE(message.find(std::string(shown) + reason), std::string::npos) << message;
    }
}

TEST(SceneLoaderBadFile, TinygltfsMessageQuotingTheFileIsEscaped)
{
    const std::string message = load_json_error(triangle_file(R"(
      "cameras": [{"type": "\u001b[31mred", "perspective": {"yfov": 1.0, "znear": 0.1}}],
      "nodes": [{"mesh": 0}, {"camera": 0}], "scenes": [{"nodes": [0, 1]}])"));
    EXPECT_FALSE(has_control_bytes(message)) << message;
    EXPECT_NE(message.find(R"(\x1b[31mred)"), std::string::npos) << message;
}

TEST(SceneLoaderBadFile, JsonParsersMessageQuotingBadBytesIsEscaped)
{
    // Raw bytes in a JSON string: the parser stops at the byte that is not UTF-8 and quotes it.
    const std::string message
        = load_json_error("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{\"name\": \"a\xff\x1b[31m\"}]}");
    EXPECT_FALSE(has_control_bytes(message)) << message;
    EXPECT_EQ(message.find('\xff'), std::string::npos) << message;
    EXPECT_NE(message.find(R"(\xff)"), std::string::npos) << message;
}

TEST(SceneLoaderBadFile, OverlongTextFromTheFileIsCut)
{
    const std::string name = "EXT_" + std::string(5000, 'x');
    const std::string message = load_json_error(triangle_file(
        one_node + R"(, "extensionsUsed": [")" + name + R"("], "extensionsRequired": [")" + name + R"("])"));
    EXPECT_NE(message.find("requires the extension EXT_" + std::string(196, 'x') + "... (cut, 5004 bytes in all), "),
        std::string::npos)
        << message;
    EXPECT_LT(message.size(), 1000u) << message;
}

TEST(SceneLoaderBadFile, DeeplyNestedJsonIsRefusedInsteadOfOverflowingTheStack)
{
    const std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
    const std::string json = R"({"asset": {"version": "2.0"}, "extras": )" + deep + "}";
    expect_json_error(json, "levels deep");
    expect_load_error(write_file(cglib_test::scratch_dir() / "scene.glb", glb(json, Bytes())), "levels deep");
}

TEST(SceneLoaderBadFile, BracketsInsideStringsDoNotCountAsNesting)
{
    const cglib::SceneFile scene
        = load_json(triangle_file(one_node + R"(, "extras": {"text": ")" + std::string(1000, '[') + R"(\"{"})"));
    EXPECT_EQ(scene.soup.num_triangles(), 1u);
}

TEST(SceneLoaderBadFile, TooManyTrianglesIsAnError)
{
    // One mesh of about 1.4 million (zero) triangles from an accessor without data, shown by
    // 40 nodes: more than cglib::max_scene_triangles, refused before any is built.
    std::string nodes = R"("nodes": [)";
    std::string roots;
    for (int i = 0; i < 40; ++i) {
        nodes += std::string(i ? "," : "") + R"({"mesh": 0})";
        roots += std::string(i ? "," : "") + std::to_string(i);
    }
    const std::string json = R"({"asset": {"version": "2.0"},
      "accessors": [{"componentType": 5126, "count": 4194303, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], )"
        + nodes + R"(], "scenes": [{"nodes": [)" + roots + "]}]}";
    expect_json_error(json, "more than " + std::to_string(cglib::max_scene_triangles) + " triangles");
}

TEST(SceneLoaderBadFile, AccessorWithoutDataBeyondItsLimit)
{
    expect_json_error(R"({"asset": {"version": "2.0"},
      "accessors": [{"componentType": 5126, "count": 100000000000, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})",
        "without a buffer view");
}

// =========================================================================================
// Corrupted files
// =========================================================================================

namespace {

/// small_room.glb with one number of its JSON replaced by an extreme value, or a few bytes
/// anywhere overwritten, chosen by `random`.
std::string corrupted(const std::string& original, std::mt19937& random)
{
    std::string bytes = original;
    std::uint32_t json_length;
    std::memcpy(&json_length, bytes.data() + 12, 4);
    const std::size_t json_begin = 20, json_end = 20 + json_length;
    if (random() % 2 == 0) {
        static const char* extremes[] = { "-1", "0", "3", "65535", "65536", "2147483647", "2147483648", "4294967295",
            "4294967296", "18446744073709551615", "1e308", "-1e308", "0.5" };
        // Find the digits of a random number in the JSON and put an extreme in its place,
        // keeping the JSON's length by padding with spaces where the new number is shorter.
        std::vector<std::pair<std::size_t, std::size_t>> numbers;
        for (std::size_t i = json_begin; i < json_end; ++i)
            if (std::isdigit(static_cast<unsigned char>(bytes[i]))
                && !std::isalnum(static_cast<unsigned char>(bytes[i - 1])) && bytes[i - 1] != '.'
                && bytes[i - 1] != '-') {
                std::size_t j = i;
                while (j < json_end
                    && (std::isdigit(static_cast<unsigned char>(bytes[j])) || bytes[j] == '.' || bytes[j] == 'e'
                        || bytes[j] == '-' || bytes[j] == '+'))
                    ++j;
                numbers.push_back({ i, j });
            }
        const auto [from, to] = numbers[random() % numbers.size()];
        std::string value = extremes[random() % (sizeof extremes / sizeof *extremes)];
        std::string json = bytes.substr(json_begin, json_length);
        json.replace(from - json_begin, to - from, value);
        while (json.size() % 4 != 0)
            json += ' ';
        const std::string bin = bytes.substr(json_end);
        std::uint32_t new_length = static_cast<std::uint32_t>(json.size());
        std::uint32_t total = static_cast<std::uint32_t>(20 + json.size() + bin.size());
        std::string header = bytes.substr(0, 20);
        std::memcpy(&header[8], &total, 4);
        std::memcpy(&header[12], &new_length, 4);
        return header + json + bin;
    }
    const int changes = 1 + static_cast<int>(random() % 4);
    for (int c = 0; c < changes; ++c)
        bytes[random() % bytes.size()] = static_cast<char>(random() % 256);
    return bytes;
}

} // namespace

TEST(SceneLoaderBadFile, CorruptedFilesNeverCrash)
{
    // Each corrupted file either loads or throws std::runtime_error; under AddressSanitizer
    // this also proves that no byte outside a buffer is read.
    std::ifstream in(shipped("small_room.glb"), std::ios::binary);
    const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(original.size(), 20u);
    const auto dir = cglib_test::scratch_dir();
    std::mt19937 random(7);
    int loaded = 0, refused = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const std::string path = write_file(dir / "corrupted.glb", corrupted(original, random));
        try {
            const cglib::SceneFile scene = cglib::load_scene(path);
            ++loaded;
            for (std::size_t t = 0; t < scene.soup.num_triangles(); ++t)
                ASSERT_LT(static_cast<std::size_t>(scene.soup.material_ids[t]), scene.soup.materials.size())
                    << "trial " << trial << ", triangle " << t;
            ASSERT_EQ(scene.soup.normals.size(), scene.soup.vertices.size()) << "trial " << trial;
        } catch (const std::runtime_error& e) {
            ++refused;
            ASSERT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << "trial " << trial << ": " << e.what();
        }
    }
    // Both outcomes occur, or the corruption would not be testing anything.
    EXPECT_GT(loaded, 0);
    EXPECT_GT(refused, 0);
}
