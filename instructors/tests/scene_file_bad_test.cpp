// load_scene on files that break glTF's rules: refused with a message that names the file and
// the problem, or loaded without their broken triangles, with a warning.
#include "gltf_test_files.h"
#include "test_support.h"

#include <cglib/rt/scene_file.h>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

using namespace cglib_test;

// =========================================================================================
// Bad files
// =========================================================================================

TEST(SceneLoaderBadFile, MissingFileNamesThePath)
{
    expect_load_error((cglib_test::scratch_dir() / "nowhere.glb").string(), "no such file");
}

TEST(SceneLoaderBadFile, FolderIsNotAScene)
{
    expect_load_error(cglib_test::scratch_dir().string(), "not a regular file");
}

TEST(SceneLoaderBadFile, EmptyFile)
{
    expect_json_error("", "empty");
}

TEST(SceneLoaderBadFile, MalformedJsonPassesOnTinygltfsMessage)
{
    // tinygltf reports JSON syntax errors with "JSON"/"parse" in its text.
    const std::string path
        = write_file(cglib_test::scratch_dir() / "scene.gltf", R"({"asset": {"version": "2.0"}, "nodes": [)");
    try {
        cglib::load_scene(path);
        ADD_FAILURE() << "malformed JSON loaded";
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
        EXPECT_GT(message.size(), path.size() + 10) << "no problem given: " << message;
    }
}

TEST(SceneLoaderBadFile, JsonThatIsNotGltf)
{
    expect_json_error(R"([1, 2, 3])", ": ");
}

TEST(SceneLoaderBadFile, TruncatedGlb)
{
    const std::string json = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 72}]})";
    const std::string whole = glb(json, one_triangle());
    for (std::size_t keep : { std::size_t(3), std::size_t(12), std::size_t(20), whole.size() / 2, whole.size() - 4 }) {
        SCOPED_TRACE("first " + std::to_string(keep) + " bytes");
        expect_load_error(write_file(cglib_test::scratch_dir() / "scene.glb", whole.substr(0, keep)), ": ");
    }
}

TEST(SceneLoaderBadFile, GlbWhoseBinChunkIsShorterThanItsBuffer)
{
    const std::string json = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 400}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})";
    expect_load_error(write_file(cglib_test::scratch_dir() / "scene.glb", glb(json, one_triangle())), "byteLength");
}

TEST(SceneLoaderBadFile, MissingExternalBuffer)
{
    expect_json_error(
        R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 72, "uri": "gone.bin"}]})", "gone.bin");
}

TEST(SceneLoaderBadFile, ShortExternalBuffer)
{
    const auto dir = cglib_test::scratch_dir();
    write_file(dir / "short.bin", std::string(50, 'x'));
    expect_load_error(write_file(dir / "scene.gltf", R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": 72, "uri": "short.bin"}]})"),
        "size mismatch");
}

TEST(SceneLoaderBadFile, EmbeddedBufferShorterThanItsByteLength)
{
    Bytes b = one_triangle();
    std::string json = with_buffer(b, R"({"asset": {"version": "2.0"}, BUFFERS})");
    const std::string declared = "\"byteLength\": 72";
    json.replace(json.find(declared), declared.size(), "\"byteLength\": 7200");
    expect_json_error(json, ": ");
}

TEST(SceneLoaderBadFile, BufferViewBeyondItsBuffer)
{
    expect_json_error(with_buffer(one_triangle(), R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteOffset": 40, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"),
        "does not fit in buffer 0");
}

TEST(SceneLoaderBadFile, AccessorBeyondItsBufferView)
{
    for (const char* accessor : { R"("count": 4)", R"("count": 3, "byteOffset": 4)" }) {
        SCOPED_TRACE(accessor);
        expect_json_error(with_buffer(one_triangle(),
                              R"({"asset": {"version": "2.0"}, BUFFERS,
          "bufferViews": [{"buffer": 0, "byteLength": 36}],
          "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", )"
                                  + std::string(accessor) + R"(}],
          "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"),
            "do not fit in buffer view 0");
    }
}

TEST(SceneLoaderBadFile, HugeCountsAndOffsetsDoNotOverflow)
{
    // Counts and offsets near 2^64 would wrap around in unchecked arithmetic.
    for (const char* accessor : { R"("count": 6148914691236517206)",
             R"("count": 3, "byteOffset": 18446744073709551600)", R"("count": 1537228672809129302)" }) {
        SCOPED_TRACE(accessor);
        expect_json_error(with_buffer(one_triangle(),
                              R"({"asset": {"version": "2.0"}, BUFFERS,
          "bufferViews": [{"buffer": 0, "byteLength": 72, "byteStride": 12}],
          "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", )"
                                  + std::string(accessor) + R"(}],
          "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"),
            ": ");
    }
}

TEST(SceneLoaderBadFile, ByteStrideSmallerThanAnElement)
{
    expect_json_error(with_buffer(one_triangle(), R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 72, "byteStride": 4}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"),
        ": ");
}

TEST(SceneLoaderBadFile, BufferViewOfAMissingBuffer)
{
    expect_json_error(with_buffer(one_triangle(), R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 3, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"),
        "buffer 3 does not exist");
}

TEST(SceneLoaderBadFile, AccessorOfAMissingBufferView)
{
    expect_json_error(with_buffer(one_triangle(), R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 5, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"),
        "buffer view 5 does not exist");
}

TEST(SceneLoaderBadFile, PositionAccessorOutOfRange)
{
    expect_json_error(with_buffer(one_triangle(), R"({"asset": {"version": "2.0"}, BUFFERS,
      "meshes": [{"primitives": [{"attributes": {"POSITION": 9}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"),
        "accessor 9 does not exist");
}

TEST(SceneLoaderBadFile, IndexAccessorOutOfRange)
{
    expect_json_error(triangle_file(one_node, R"(, "indices": 9)"), "indices");
}

TEST(SceneLoaderBadFile, IndicesOfASignedOrFloatType)
{
    for (int component_type : { 5120, 5122, 5126 }) {
        SCOPED_TRACE(component_type);
        Bytes b = one_triangle();
        b.put<std::uint32_t>({ 0, 1, 2 });
        expect_json_error(with_buffer(b,
                              R"({"asset": {"version": "2.0"}, BUFFERS,
          "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 72, "byteLength": 12}],
          "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                        {"bufferView": 1, "componentType": )"
                                  + std::to_string(component_type) + R"(, "count": 3, "type": "SCALAR"}],
          "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
          "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"),
            "must be unsigned");
    }
}

TEST(SceneLoaderBadFile, PositionsThatAreNotVec3)
{
    expect_json_error(with_buffer(one_triangle(), R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC2"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"),
        "not of type VEC3");
}

TEST(SceneLoaderBadFile, SparseIndexBeyondTheAccessor)
{
    Bytes b;
    b.floats({ 0, 0, 0, 1, 0, 0, 5, 0, 0 });
    b.put<std::uint16_t>({ 3 }).pad4();
    b.floats({ 0, 1, 0 });
    expect_json_error(with_buffer(b, R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 2},
                      {"buffer": 0, "byteOffset": 40, "byteLength": 12}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                     "sparse": {"count": 1, "indices": {"bufferView": 1, "componentType": 5123},
                                "values": {"bufferView": 2}}}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"),
        "sparse index 3");
}

TEST(SceneLoaderBadFile, SparseValuesBeyondTheirBufferView)
{
    Bytes b;
    b.put<std::uint16_t>({ 0, 1 }).floats({ 0, 1, 0 });
    expect_json_error(with_buffer(b, R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 4}, {"buffer": 0, "byteOffset": 4, "byteLength": 12}],
      "accessors": [{"componentType": 5126, "count": 3, "type": "VEC3",
                     "sparse": {"count": 2, "indices": {"bufferView": 0, "componentType": 5123},
                                "values": {"bufferView": 1}}}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"),
        "sparse values");
}

TEST(SceneLoaderBadFile, UnknownPrimitiveMode)
{
    expect_json_error(zigzag_file(9), "unsupported primitive mode 9");
}

TEST(SceneLoaderBadFile, CyclicNodeGraph)
{
    expect_json_error(triangle_file(R"("nodes": [{"mesh": 0, "children": [1]}, {"children": [2]}, {"children": [0]}],
                                       "scenes": [{"nodes": [0]}])"),
        "cycle");
}

TEST(SceneLoaderBadFile, NodeThatIsItsOwnChild)
{
    expect_json_error(triangle_file(R"("nodes": [{"mesh": 0, "children": [0]}], "scenes": [{"nodes": [0]}])"), "cycle");
}

TEST(SceneLoaderBadFile, CycleWithoutRootsInAFileWithoutScenes)
{
    // Every node is some node's child, so there is no root: nothing to show, no hang.
    const cglib::SceneFile scene
        = load_json(triangle_file(R"("nodes": [{"mesh": 0, "children": [1]}, {"children": [0]}])"));
    EXPECT_EQ(scene.soup.num_triangles(), 0u);
}

TEST(SceneLoaderBadFile, NodeWithTwoParents)
{
    expect_json_error(triangle_file(R"("nodes": [{"children": [2]}, {"children": [2]}, {"mesh": 0}],
                                       "scenes": [{"nodes": [0, 1]}])"),
        "reached twice");
}

TEST(SceneLoaderBadFile, ChildOutOfRange)
{
    expect_json_error(
        triangle_file(R"("nodes": [{"mesh": 0, "children": [4]}], "scenes": [{"nodes": [0]}])"), "child 4");
}

TEST(SceneLoaderBadFile, SceneNodeOutOfRange)
{
    expect_json_error(triangle_file(R"("nodes": [{"mesh": 0}], "scenes": [{"nodes": [0, 3]}])"), "node 3");
}

TEST(SceneLoaderBadFile, MeshOutOfRange)
{
    expect_json_error(triangle_file(R"("nodes": [{"mesh": 2}], "scenes": [{"nodes": [0]}])"), "mesh 2");
}

TEST(SceneLoaderBadFile, DefaultSceneOutOfRange)
{
    expect_json_error(triangle_file(R"("nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 4)"), "scene");
}

TEST(SceneLoaderBadFile, MatrixOfTheWrongSize)
{
    expect_json_error(
        triangle_file(R"("nodes": [{"mesh": 0, "matrix": [1, 0, 0]}], "scenes": [{"nodes": [0]}])"), "matrix");
}

TEST(SceneLoaderBadFile, RequiredExtensionThatChangesGeometry)
{
    for (const char* extension :
        { "KHR_draco_mesh_compression", "EXT_meshopt_compression", "EXT_mesh_gpu_instancing" }) {
        SCOPED_TRACE(extension);
        expect_json_error(triangle_file(one_node + R"(, "extensionsUsed": [")" + extension
                              + R"("], "extensionsRequired": [")" + extension + R"("])"),
            std::string("requires the extension ") + extension);
    }
}

// =========================================================================================
// Skipped triangles
// =========================================================================================

TEST(SceneLoaderSkips, TrianglesWithNanOrInfinitePositions)
{
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    Bytes b;
    b.floats({ 0, 0, 0, 1, 0, 0, 0, 1, 0 }); // good
    b.floats({ nan, 0, 0, 1, 0, 0, 0, 1, 0 }); // NaN
    b.floats({ 0, 0, 0, inf, 0, 0, 0, 1, 0 }); // +inf
    b.floats({ 0, 0, 0, 1, 0, 0, 0, -inf, 0 }); // -inf
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 144}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 12, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"));
    EXPECT_EQ(scene.soup.vertices, (std::vector<glm::vec3> { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }));
    EXPECT_TRUE(has_warning(scene, "3 triangles with NaN or infinite vertex positions skipped"));
}

TEST(SceneLoaderSkips, TrianglesThatATransformMakesInfinite)
{
    // Finite in the file, beyond float range after the node's scale.
    Bytes b;
    b.floats({ 0, 0, 0, 1e30f, 0, 0, 0, 1, 0 });
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [{"mesh": 0, "scale": [1e20, 1, 1]}], "scenes": [{"nodes": [0]}]})"));
    EXPECT_EQ(scene.soup.num_triangles(), 0u);
    EXPECT_TRUE(has_warning(scene, "1 triangles with NaN or infinite"));
}

TEST(SceneLoaderSkips, TrianglesWithVertexIndicesBeyondThePositions)
{
    Bytes b = one_triangle();
    b.put<std::uint16_t>({ 0, 1, 2, 0, 1, 3, 65535, 1, 2 });
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 72, "byteLength": 18}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5123, "count": 9, "type": "SCALAR"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"));
    EXPECT_EQ(scene.soup.num_triangles(), 1u);
    EXPECT_TRUE(has_warning(scene, "2 triangles with vertex indices beyond the positions skipped"));
}

TEST(SceneLoaderSkips, ZeroAreaTriangles)
{
    Bytes b = one_triangle();
    b.put<std::uint8_t>({ 0, 1, 2, 0, 0, 1, 2, 2, 2 }).pad4();
    Bytes collinear;
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 72, "byteLength": 9}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5121, "count": 9, "type": "SCALAR"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"));
    EXPECT_EQ(scene.soup.num_triangles(), 1u);
    EXPECT_TRUE(has_warning(scene, "2 triangles with zero area skipped"));
}

TEST(SceneLoaderSkips, CollinearTriangles)
{
    Bytes b;
    b.floats({ 0, 0, 0, 1, 1, 1, 2, 2, 2 });
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"));
    EXPECT_EQ(scene.soup.num_triangles(), 0u);
    EXPECT_TRUE(has_warning(scene, "1 triangles with zero area skipped"));
}

TEST(SceneLoaderSkips, IndicesAfterTheLastWholeTriangle)
{
    Bytes b = one_triangle();
    b.put<std::uint8_t>({ 0, 1, 2, 0, 1 }).pad4();
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 72, "byteLength": 5}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5121, "count": 5, "type": "SCALAR"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"));
    EXPECT_EQ(scene.soup.num_triangles(), 1u);
    EXPECT_TRUE(has_warning(scene, "2 indices after the last whole triangle ignored"));
}

TEST(SceneLoaderSkips, PrimitiveWithoutPositions)
{
    const cglib::SceneFile scene = load_json(R"({"asset": {"version": "2.0"},
      "meshes": [{"primitives": [{"attributes": {}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})");
    EXPECT_EQ(scene.soup.num_triangles(), 0u);
    EXPECT_TRUE(has_warning(scene, "1 primitives without POSITION skipped"));
}

TEST(SceneLoaderSkips, NormalsThatDoNotMatchThePositionsGiveFlatNormals)
{
    // The NORMAL accessor has 2 elements for 3 positions.
    Bytes b = one_triangle();
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    expect_near(scene.soup.normals[0], { 0, 0, 1 }, 1e-7, "flat normal");
    EXPECT_TRUE(has_warning(scene, "flat normals used"));
}

TEST(SceneLoaderSkips, ZeroNormalsAreReplacedByFlatNormals)
{
    Bytes b;
    b.floats({ 0, 0, 0, 1, 0, 0, 0, 1, 0 });
    b.floats({ 0, 0, 0, 0, 0, 0, 0, 0, 0 });
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({"asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    for (int k = 0; k < 3; ++k)
        expect_near(scene.soup.normals[k], { 0, 0, 1 }, 1e-7, "normal " + std::to_string(k));
}

TEST(SceneLoaderSkips, MaterialThatDoesNotExistGivesTheDefault)
{
    const cglib::SceneFile scene = load_json(triangle_file(one_node, R"(, "material": 5)"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    ASSERT_EQ(scene.soup.materials.size(), 1u);
    EXPECT_EQ(scene.soup.materials[0].base_color, glm::vec3(0.8f));
    EXPECT_TRUE(has_warning(scene, "name a material that does not exist"));
}
