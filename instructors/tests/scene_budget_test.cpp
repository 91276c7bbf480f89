// load_scene reads a bounded number of bytes: the file and its external buffers are checked
// against SceneLoadOptions::max_bytes (or CGLIB_MAX_SCENE_BYTES) before they are read, a
// buffer whose size is not its byteLength is refused before it is read, and texture
// images are never opened. What the process has read is taken from the kernel's count
// (/proc/self/io), independent of the loader.
#include "test_support.h"

#include <cglib/rt/scene_file.h>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using cglib_test::ScopedEnvironment;

using cglib_test::scratch_dir;

std::string write_file(const std::filesystem::path& path, const std::string& content)
{
    std::ofstream(path, std::ios::binary) << content;
    return path.string();
}

/// A file of `size` bytes that takes no disk space: reading it would still cost `size`.
void make_sparse_file(const std::filesystem::path& path, std::uint64_t size)
{
    std::ofstream(path, std::ios::binary).close();
    ASSERT_EQ(::truncate(path.c_str(), static_cast<off_t>(size)), 0) << path;
}

/// Bytes this process has read through read() and the like so far ("rchar").
std::uint64_t bytes_read_by_process()
{
    std::ifstream io("/proc/self/io");
    std::string key;
    std::uint64_t value = 0;
    while (io >> key >> value)
        if (key == "rchar:")
            return value;
    ADD_FAILURE() << "/proc/self/io has no rchar";
    return 0;
}

// The triangle (0,0,0), (1,0,0), (0,1,0): 36 bytes of float positions.
std::string triangle_bytes()
{
    const float v[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
    return std::string(reinterpret_cast<const char*>(v), sizeof v);
}

/// A scene whose buffer 0 is the triangle in "triangle.bin" and whose further buffers are
/// `extra_buffers` (JSON objects, comma first), plus `extra` top-level members.
std::string scene_json(const std::string& extra_buffers = "", const std::string& extra = "")
{
    return R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": 36, "uri": "triangle.bin"})"
        + extra_buffers + R"(],
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}])"
        + extra + "}";
}

/// load_scene(path, options) must throw "PATH: ..." containing `problem`, having read less
/// than a mebibyte.
void expect_refused_without_reading(
    const std::string& path, const cglib::SceneLoadOptions& options, const std::string& problem)
{
    const std::uint64_t before = bytes_read_by_process();
    try {
        cglib::load_scene(path, options);
        ADD_FAILURE() << path << " loaded; expected an error containing '" << problem << "'";
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
        EXPECT_NE(message.find(problem), std::string::npos) << "expected '" << problem << "' in: " << message;
    }
    const std::uint64_t read = bytes_read_by_process() - before;
    EXPECT_LT(read, 1u << 20) << "the refused load read " << read << " bytes";
}

} // namespace

TEST(SceneBudget, BufferBeyondTheDefaultLimitIsRefusedBeforeReading)
{
    // A 3 GiB buffer, declared as such and really that long: only the limit stops it.
    ::unsetenv("CGLIB_MAX_SCENE_BYTES");
    const auto dir = scratch_dir();
    write_file(dir / "triangle.bin", triangle_bytes());
    make_sparse_file(dir / "huge.bin", std::uint64_t(3) << 30);
    const std::string path
        = write_file(dir / "scene.gltf", scene_json(R"(, {"byteLength": 3221225472, "uri": "huge.bin"})"));
    expect_refused_without_reading(path, {},
        "the file and the 2 external buffers it declares come to 3.0 GiB (the largest, "
        "'huge.bin', 3.0 GiB), more than the limit of 2.0 GiB (2147483648 bytes) of what "
        "a scene may make cglib read; raise it with SceneLoadOptions::max_bytes or the "
        "environment variable CGLIB_MAX_SCENE_BYTES");
}

TEST(SceneBudget, LoweredLimitRefusesA300MegabyteBuffer)
{
    const auto dir = scratch_dir();
    write_file(dir / "triangle.bin", triangle_bytes());
    make_sparse_file(dir / "big.bin", 300u << 20);
    const std::string path
        = write_file(dir / "scene.gltf", scene_json(R"(, {"byteLength": 314572800, "uri": "big.bin"})"));
    cglib::SceneLoadOptions options;
    options.max_bytes = 64u << 20;
    expect_refused_without_reading(path, options, "more than the limit of 64.0 MiB (67108864 bytes)");
    {
        const ScopedEnvironment limit("CGLIB_MAX_SCENE_BYTES", "64M");
        expect_refused_without_reading(path, {}, "more than the limit of 64.0 MiB");
    }
    // Within a raised limit the same file loads, all 300 MiB read.
    options.max_bytes = 301u << 20;
    const std::uint64_t before = bytes_read_by_process();
    EXPECT_EQ(cglib::load_scene(path, options).soup.num_triangles(), 1u);
    EXPECT_GE(bytes_read_by_process() - before, 300u << 20);
}

TEST(SceneBudget, TheLimitCountsTheFileAndEveryBufferToTheByte)
{
    const auto dir = scratch_dir();
    write_file(dir / "triangle.bin", triangle_bytes());
    write_file(dir / "second.bin", std::string(1000, '\0'));
    const std::string path
        = write_file(dir / "scene.gltf", scene_json(R"(, {"byteLength": 1000, "uri": "second.bin"})"));
    const std::uint64_t total = std::filesystem::file_size(path) + 36 + 1000;
    cglib::SceneLoadOptions options;
    options.max_bytes = total;
    EXPECT_EQ(cglib::load_scene(path, options).soup.num_triangles(), 1u);
    options.max_bytes = total - 1;
    expect_refused_without_reading(path, options, "more than the limit of");
    // The file alone over the limit.
    options.max_bytes = std::filesystem::file_size(path) - 1;
    expect_refused_without_reading(path, options, "the file is ");
}

TEST(SceneBudget, BufferWhoseSizeIsNotItsByteLengthIsRefusedBeforeReading)
{
    // The JSON says 36 bytes, the file holds 300 MiB: tinygltf alone would read them all.
    const auto dir = scratch_dir();
    make_sparse_file(dir / "triangle.bin", 300u << 20);
    const std::string path = write_file(dir / "scene.gltf", scene_json());
    expect_refused_without_reading(path, {},
        "refused the external URI 'triangle.bin': size mismatch: the file is 314572800 "
        "bytes, but the buffer's byteLength is 36");
}

TEST(SceneBudget, BuffersFoundThroughEscapesInTheJsonAreCounted)
{
    // "h\u0075ge%2Ebin" names huge.bin through a JSON escape and percent-encoding.
    const auto dir = scratch_dir();
    write_file(dir / "triangle.bin", triangle_bytes());
    make_sparse_file(dir / "huge.bin", 300u << 20);
    const std::string path
        = write_file(dir / "scene.gltf", scene_json(R"(, {"uri": "h\u0075ge%2Ebin", "byteLength": 314572800})"));
    cglib::SceneLoadOptions options;
    options.max_bytes = 64u << 20;
    expect_refused_without_reading(path, options, "(the largest, 'huge.bin', 300.0 MiB)");
}

TEST(SceneBudget, TextureImagesAreNeverOpened)
{
    // One texture is a named pipe (opening it would block), one a 3 GiB file (reading it
    // would pass the limit): the scene loads without a word about either.
    const auto dir = scratch_dir();
    write_file(dir / "triangle.bin", triangle_bytes());
    ASSERT_EQ(::mkfifo((dir / "pipe.png").c_str(), 0600), 0);
    make_sparse_file(dir / "huge.png", std::uint64_t(3) << 30);
    const std::string path = write_file(dir / "scene.gltf", scene_json("", R"(,
      "images": [{"uri": "pipe.png"}, {"uri": "huge.png"}, {"uri": "missing.png"}],
      "textures": [{"source": 0}, {"source": 1}, {"source": 2}],
      "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 1}}}])"));
    const std::uint64_t before = bytes_read_by_process();
    const cglib::SceneFile scene = cglib::load_scene(path);
    EXPECT_LT(bytes_read_by_process() - before, 1u << 20);
    EXPECT_EQ(scene.soup.num_triangles(), 1u);
    for (const std::string& warning : scene.warnings)
        ADD_FAILURE() << "warning: " << warning;
}

TEST(SceneBudget, MalformedLimitInTheEnvironmentIsAnError)
{
    const auto dir = scratch_dir();
    write_file(dir / "triangle.bin", triangle_bytes());
    const std::string path = write_file(dir / "scene.gltf", scene_json());
    const ScopedEnvironment limit("CGLIB_MAX_SCENE_BYTES", "plenty");
    try {
        cglib::load_scene(path);
        FAIL() << "loaded";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("CGLIB_MAX_SCENE_BYTES: 'plenty' is not a byte count"), std::string::npos)
            << e.what();
    }
    // The option wins over the variable.
    cglib::SceneLoadOptions options;
    options.max_bytes = 1u << 20;
    EXPECT_EQ(cglib::load_scene(path, options).soup.num_triangles(), 1u);
}

TEST(SceneBudget, ShippedScenesLoadWithinTheDefaultLimit)
{
    ::unsetenv("CGLIB_MAX_SCENE_BYTES");
    for (const char* name : { "small_room.glb", "hall.glb" }) {
        SCOPED_TRACE(name);
        const cglib::SceneFile scene = cglib::load_scene(std::string(CGLIB_ASSETS_DIR "/scenes/") + name);
        EXPECT_GT(scene.soup.num_triangles(), 0u);
    }
}
