// load_scene: every glTF feature the loader supports, each on a small file written by the
// test. Bad files are in scene_file_bad_test.cpp, files made to attack the loader in
// scene_file_hostile_test.cpp, the shipped scenes in scene_file_shipped_test.cpp.
#include "gltf_test_files.h"
#include "test_support.h"

#include <cglib/rt/scene_file.h>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

using namespace cglib_test;

// =========================================================================================
// Features
// =========================================================================================

TEST(SceneLoader, LoadsATriangleWithItsNormalsAndMaterial)
{
    const cglib::SceneFile scene = load_json(with_buffer(one_triangle(), R"({
      "asset": {"version": "2.0"},
      BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "materials": [{"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.1, 0.2, 1.0]}}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "material": 0}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0
    })"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    EXPECT_TRUE(scene.warnings.empty());
    EXPECT_FALSE(scene.camera);
    EXPECT_EQ(scene.soup.vertices, (std::vector<glm::vec3> { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }));
    EXPECT_EQ(scene.soup.normals, (std::vector<glm::vec3>(3, glm::vec3(0, 0, 1))));
    ASSERT_EQ(scene.soup.material_ids, std::vector<int> { 0 });
    ASSERT_EQ(scene.soup.materials.size(), 1u);
    EXPECT_EQ(scene.soup.materials[0].name, "red");
    EXPECT_EQ(scene.soup.materials[0].base_color, glm::vec3(0.9f, 0.1f, 0.2f));
}

TEST(SceneLoader, ComputesFlatNormalsWhereTheFileHasNone)
{
    Bytes b;
    b.floats({ 0, 0, 0, 0, 2, 0, 0, 0, 3 }); // in the yz plane, counter-clockwise seen from +x
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({
      "asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
    })"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    for (int k = 0; k < 3; ++k)
        expect_near(scene.soup.normals[k], { 1, 0, 0 }, 1e-7, "normal of corner " + std::to_string(k));
}

TEST(SceneLoader, PrimitiveWithoutMaterialGetsTheDefaultMaterial)
{
    const cglib::SceneFile scene = load_json(triangle_file(one_node));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    ASSERT_EQ(scene.soup.materials.size(), 1u);
    EXPECT_EQ(scene.soup.material_ids[0], 0);
    EXPECT_EQ(scene.soup.materials[0].base_color, glm::vec3(0.8f));
}

TEST(SceneLoader, ReadsEveryIndexComponentType)
{
    // A quad (two triangles) indexed by unsigned byte, short and int.
    const std::vector<std::tuple<int, int, std::string>> types
        = { { 5121, 1, "UNSIGNED_BYTE" }, { 5123, 2, "UNSIGNED_SHORT" }, { 5125, 4, "UNSIGNED_INT" } };
    for (const auto& [component_type, size, name] : types) {
        SCOPED_TRACE(name);
        Bytes b;
        b.floats({ 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 });
        const std::uint32_t indices[6] = { 0, 1, 2, 0, 2, 3 };
        for (std::uint32_t i : indices) {
            if (size == 1)
                b.put<std::uint8_t>({ static_cast<std::uint8_t>(i) });
            else if (size == 2)
                b.put<std::uint16_t>({ static_cast<std::uint16_t>(i) });
            else
                b.put<std::uint32_t>({ i });
        }
        const cglib::SceneFile scene = load_json(with_buffer(b,
            R"({
          "asset": {"version": "2.0"}, BUFFERS,
          "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": )"
                + std::to_string(6 * size) + R"(}],
          "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                        {"bufferView": 1, "componentType": )"
                + std::to_string(component_type) + R"(, "count": 6, "type": "SCALAR"}],
          "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
          "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
        })"));
        EXPECT_EQ(scene.soup.vertices,
            (std::vector<glm::vec3> { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } }));
    }
}

TEST(SceneLoader, IndicesAboveSixteenBitsAreRead)
{
    // 70,000 positions, of which only the last three form a triangle.
    Bytes b;
    for (int i = 0; i < 70000 - 3; ++i)
        b.floats({ float(i), 0, 0 });
    b.floats({ 5, 5, 5, 6, 5, 5, 5, 6, 5 });
    b.put<std::uint32_t>({ 69997, 69998, 69999 });
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({
      "asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 840000}, {"buffer": 0, "byteOffset": 840000, "byteLength": 12}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 70000, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
    })"));
    EXPECT_EQ(scene.soup.vertices, (std::vector<glm::vec3> { { 5, 5, 5 }, { 6, 5, 5 }, { 5, 6, 5 } }));
}

TEST(SceneLoader, NonIndexedPrimitiveUsesVerticesInOrder)
{
    const cglib::SceneFile scene = load_json(triangle_file(one_node));
    EXPECT_EQ(scene.soup.vertices, (std::vector<glm::vec3> { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }));
}

TEST(SceneLoader, TriangleStripBecomesTrianglesOfOneWinding)
{
    const cglib::SceneFile scene = load_json(zigzag_file(5));
    // Triangles (0,1,2), (2,1,3), (2,3,4) as glTF defines strips; all face the same way.
    ASSERT_EQ(scene.soup.num_triangles(), 3u);
    const std::vector<glm::vec3> expected = { { 0, 0, 0 }, { 0, 1, 0 }, { 1, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 },
        { 1, 1, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 2, 0, 0 } };
    EXPECT_EQ(scene.soup.vertices, expected);
    for (std::size_t t = 0; t < 3; ++t)
        expect_near(glm::vec3(face_normal(scene.soup, t)), { 0, 0, -1 }, 1e-12, "triangle " + std::to_string(t));
}

TEST(SceneLoader, TriangleFanBecomesTriangles)
{
    const cglib::SceneFile scene = load_json(zigzag_file(6));
    // Fans: (1,2,0), (2,3,0), (3,4,0).
    const std::vector<glm::vec3> expected = { { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 },
        { 0, 0, 0 }, { 1, 1, 0 }, { 2, 0, 0 }, { 0, 0, 0 } };
    EXPECT_EQ(scene.soup.vertices, expected);
}

TEST(SceneLoader, PointAndLinePrimitivesAreSkippedWithAWarning)
{
    for (int mode : { 0, 1, 2, 3 }) {
        SCOPED_TRACE("mode " + std::to_string(mode));
        const cglib::SceneFile scene = load_json(zigzag_file(mode));
        EXPECT_EQ(scene.soup.num_triangles(), 0u);
        EXPECT_TRUE(has_warning(scene, "1 point or line primitives skipped"));
    }
}

TEST(SceneLoader, AppliesMatrixAndTrsTransformsDownTheHierarchy)
{
    // Parent: a column-major matrix translating by (10, 0, 0) and scaling x by 2.
    // Child: TRS with translation (0, 5, 0), a 90 degree rotation about z and scale 3.
    const cglib::SceneFile scene = load_json(triangle_file(R"(
      "nodes": [{"matrix": [2,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1], "children": [1]},
                {"translation": [0, 5, 0], "rotation": [0, 0, 0.7071067811865476, 0.7071067811865476],
                 "scale": [3, 3, 3], "mesh": 0}],
      "scenes": [{"nodes": [0]}])"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    // world(p) = parent(T + R(3p)); R maps (x, y, z) to (-y, x, z).
    auto world = [](glm::dvec3 p) {
        const glm::dvec3 child(-3 * p.y, 3 * p.x + 5, 3 * p.z);
        return glm::dvec3(2 * child.x + 10, child.y, child.z);
    };
    const glm::dvec3 corners[3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
    for (int k = 0; k < 3; ++k)
        expect_near(scene.soup.vertices[k], world(corners[k]), 1e-5, "vertex " + std::to_string(k));
    // The normal (0, 0, 1) stays (0, 0, 1): the transforms act in the xy plane.
    for (int k = 0; k < 3; ++k)
        expect_near(scene.soup.normals[k], { 0, 0, 1 }, 1e-6, "normal " + std::to_string(k));
}

TEST(SceneLoader, NormalsUseTheInverseTransposeOfTheTransform)
{
    // A triangle tilted 45 degrees about the y axis, its normal (1, 0, 1) / sqrt 2, scaled
    // by 4 along x: the surface normal becomes proportional to (1/4, 0, 1).
    Bytes b;
    b.floats({ 0, 0, 0, 0, 1, 0, -1, 0, 1 });
    const float s = static_cast<float>(1 / std::sqrt(2.0));
    b.floats({ s, 0, s, s, 0, s, s, 0, s });
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({
      "asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
      "nodes": [{"mesh": 0, "scale": [4, 1, 1]}], "scenes": [{"nodes": [0]}]
    })"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    const glm::dvec3 expected = glm::normalize(glm::dvec3(0.25, 0, 1));
    for (int k = 0; k < 3; ++k)
        expect_near(scene.soup.normals[k], expected, 1e-6, "normal " + std::to_string(k));
    expect_near(glm::vec3(face_normal(scene.soup, 0)), expected, 1e-6, "face normal");
}

TEST(SceneLoader, ReadsInterleavedBufferViewsWithByteStride)
{
    // Per vertex: position, normal and 4 bytes of padding: a stride of 28 bytes.
    Bytes b;
    const float positions[3][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
    for (const auto& p : positions) {
        b.floats({ p[0], p[1], p[2] });
        b.floats({ 0, 0, 1 });
        b.put<std::uint32_t>({ 0xDEADBEEF });
    }
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({
      "asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 84, "byteStride": 28}],
      "accessors": [{"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 0, "byteOffset": 12, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
    })"));
    EXPECT_EQ(scene.soup.vertices, (std::vector<glm::vec3> { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }));
    EXPECT_EQ(scene.soup.normals, (std::vector<glm::vec3>(3, glm::vec3(0, 0, 1))));
}

TEST(SceneLoader, ReadsNormalizedIntegerPositions)
{
    // KHR_mesh_quantization style: unsigned short positions, normalised to [0, 1], then
    // scaled back by the node. Each element is padded to 8 bytes as glTF requires.
    Bytes b;
    b.put<std::uint16_t>({ 0, 0, 0, 0, 65535, 0, 0, 0, 0, 65535, 0, 0 });
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({
      "asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 24, "byteStride": 8}],
      "accessors": [{"bufferView": 0, "componentType": 5123, "normalized": true, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [{"mesh": 0, "scale": [2, 2, 2]}], "scenes": [{"nodes": [0]}]
    })"));
    EXPECT_EQ(scene.soup.vertices, (std::vector<glm::vec3> { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 } }));
}

TEST(SceneLoader, RequiredExtensionsThatOnlyChangeAppearanceAreAccepted)
{
    const cglib::SceneFile scene = load_json(triangle_file(
        one_node + R"(, "extensionsUsed": ["KHR_mesh_quantization", "KHR_materials_unlit", "KHR_texture_transform"],
                      "extensionsRequired": ["KHR_mesh_quantization", "KHR_materials_unlit", "KHR_texture_transform"])"));
    EXPECT_EQ(scene.soup.num_triangles(), 1u);
}

TEST(SceneLoader, SparseAccessorReplacesValues)
{
    // Base positions: a degenerate triangle; the sparse part moves vertex 2 to (0, 1, 0).
    Bytes b;
    b.floats({ 0, 0, 0, 1, 0, 0, 5, 0, 0 }); // 0..35
    b.put<std::uint16_t>({ 2 }).pad4(); // 36..39: sparse index
    b.floats({ 0, 1, 0 }); // 40..51: sparse value
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({
      "asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 2},
                      {"buffer": 0, "byteOffset": 40, "byteLength": 12}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                     "sparse": {"count": 1, "indices": {"bufferView": 1, "componentType": 5123},
                                "values": {"bufferView": 2}}}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
    })"));
    EXPECT_EQ(scene.soup.vertices, (std::vector<glm::vec3> { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }));
}

TEST(SceneLoader, SparseAccessorWithoutBufferViewStartsFromZeros)
{
    // All positions are zero except vertices 1 and 2, given sparsely.
    Bytes b;
    b.put<std::uint8_t>({ 1, 2 }).pad4();
    b.floats({ 1, 0, 0, 0, 1, 0 });
    const cglib::SceneFile scene = load_json(with_buffer(b, R"({
      "asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 2}, {"buffer": 0, "byteOffset": 4, "byteLength": 24}],
      "accessors": [{"componentType": 5126, "count": 3, "type": "VEC3",
                     "sparse": {"count": 2, "indices": {"bufferView": 0, "componentType": 5121},
                                "values": {"bufferView": 1}}}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
    })"));
    EXPECT_EQ(scene.soup.vertices, (std::vector<glm::vec3> { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }));
}

TEST(SceneLoader, MeshUsedByTwoNodesIsInstancedOncePerNode)
{
    const cglib::SceneFile scene = load_json(triangle_file(R"(
      "nodes": [{"mesh": 0}, {"mesh": 0, "translation": [0, 0, 7]}], "scenes": [{"nodes": [0, 1]}])"));
    ASSERT_EQ(scene.soup.num_triangles(), 2u);
    EXPECT_EQ(scene.soup.vertices,
        (std::vector<glm::vec3> { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 7 }, { 1, 0, 7 }, { 0, 1, 7 } }));
}

TEST(SceneLoader, NegativeDeterminantFlipsWindingAndNormals)
{
    // Mirrored in x: the triangle's front (+z in the file) must still be the side its
    // counter-clockwise winding shows, and the normal stays +z (a mirror in x keeps z).
    const cglib::SceneFile scene = load_json(triangle_file(R"(
      "nodes": [{"mesh": 0, "scale": [-1, 1, 1]}], "scenes": [{"nodes": [0]}])"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    EXPECT_EQ(scene.soup.vertices, (std::vector<glm::vec3> { { 0, 0, 0 }, { 0, 1, 0 }, { -1, 0, 0 } }));
    expect_near(glm::vec3(face_normal(scene.soup, 0)), { 0, 0, 1 }, 1e-12, "face normal");
    for (int k = 0; k < 3; ++k)
        expect_near(scene.soup.normals[k], { 0, 0, 1 }, 1e-7, "normal " + std::to_string(k));
}

TEST(SceneLoader, MirrorAcrossTheSurfaceFlipsTheNormal)
{
    // Mirrored in z: the triangle's front now faces -z, and so must winding and normal.
    const cglib::SceneFile scene = load_json(triangle_file(R"(
      "nodes": [{"mesh": 0, "matrix": [1,0,0,0, 0,1,0,0, 0,0,-1,0, 0,0,0,1]}], "scenes": [{"nodes": [0]}])"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    expect_near(glm::vec3(face_normal(scene.soup, 0)), { 0, 0, -1 }, 1e-12, "face normal");
    for (int k = 0; k < 3; ++k)
        expect_near(scene.soup.normals[k], { 0, 0, -1 }, 1e-7, "normal " + std::to_string(k));
}

TEST(SceneLoader, FileWithoutDefaultSceneShowsSceneZero)
{
    const cglib::SceneFile scene = load_json(triangle_file(R"(
      "nodes": [{"mesh": 0}, {"mesh": 0, "translation": [0, 0, 7]}], "scenes": [{"nodes": [1]}, {"nodes": [0]}])"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    EXPECT_EQ(scene.soup.vertices[0], glm::vec3(0, 0, 7));
}

TEST(SceneLoader, DefaultSceneIsShown)
{
    const cglib::SceneFile scene = load_json(triangle_file(R"(
      "nodes": [{"mesh": 0}, {"mesh": 0, "translation": [0, 0, 7]}], "scenes": [{"nodes": [1]}, {"nodes": [0]}],
      "scene": 1)"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    EXPECT_EQ(scene.soup.vertices[0], glm::vec3(0, 0, 0));
}

TEST(SceneLoader, FileWithoutScenesShowsEveryRootNode)
{
    // Node 1 is node 0's child; node 2 is a root of its own.
    const cglib::SceneFile scene = load_json(triangle_file(R"(
      "nodes": [{"children": [1]}, {"mesh": 0, "translation": [0, 0, 1]}, {"mesh": 0, "translation": [0, 0, 2]}])"));
    ASSERT_EQ(scene.soup.num_triangles(), 2u);
    EXPECT_EQ(scene.soup.vertices[0].z, 1.0f);
    EXPECT_EQ(scene.soup.vertices[3].z, 2.0f);
}

TEST(SceneLoader, LongNodeChainIsTraversedWithoutRecursion)
{
    // 100,000 nodes, each the only child of the one before, each moving by (0, 0, 1).
    constexpr int depth = 100000;
    std::string nodes = R"("nodes": [)";
    for (int i = 0; i < depth; ++i)
        nodes
            += std::string(i ? "," : "") + R"({"translation": [0, 0, 1], "children": [)" + std::to_string(i + 1) + "]}";
    nodes += R"(, {"mesh": 0}], "scenes": [{"nodes": [0]}])";
    const cglib::SceneFile scene = load_json(triangle_file(nodes));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    EXPECT_EQ(scene.soup.vertices[0], glm::vec3(0, 0, float(depth)));
}

TEST(SceneLoader, ReadsThePerspectiveCameraOfANode)
{
    // A camera at (1, 2, 3) turned 90 degrees about y: it looks down -x with +y up.
    const cglib::SceneFile scene = load_json(triangle_file(R"(
      "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7853981633974483, "znear": 0.1}}],
      "nodes": [{"mesh": 0}, {"camera": 0, "translation": [1, 2, 3],
                              "rotation": [0, 0.7071067811865476, 0, 0.7071067811865476]}],
      "scenes": [{"nodes": [0, 1]}])"));
    ASSERT_TRUE(scene.camera);
    expect_near(scene.camera->eye, { 1, 2, 3 }, 1e-6, "eye");
    expect_near(glm::normalize(scene.camera->target - scene.camera->eye), { -1, 0, 0 }, 1e-6, "view direction");
    expect_near(scene.camera->up, { 0, 1, 0 }, 1e-6, "up");
    EXPECT_NEAR(scene.camera->vertical_fov_degrees, 45.0f, 1e-4f);
}

TEST(SceneLoader, CameraOfAChildNodeFollowsItsParents)
{
    const cglib::SceneFile scene = load_json(triangle_file(R"(
      "cameras": [{"type": "perspective", "perspective": {"yfov": 1.0, "znear": 0.1}}],
      "nodes": [{"mesh": 0}, {"translation": [0, 0, 10], "children": [2]}, {"camera": 0, "translation": [0, 1, 0]}],
      "scenes": [{"nodes": [0, 1]}])"));
    ASSERT_TRUE(scene.camera);
    expect_near(scene.camera->eye, { 0, 1, 10 }, 1e-6, "eye");
    expect_near(scene.camera->target, { 0, 1, 9 }, 1e-6, "target");
}

TEST(SceneLoader, OrthographicCameraIsIgnoredWithAWarning)
{
    const cglib::SceneFile scene = load_json(triangle_file(R"(
      "cameras": [{"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 10}}],
      "nodes": [{"mesh": 0}, {"camera": 0}], "scenes": [{"nodes": [0, 1]}])"));
    EXPECT_FALSE(scene.camera);
    EXPECT_TRUE(has_warning(scene, "only perspective cameras"));
    EXPECT_EQ(scene.soup.num_triangles(), 1u);
}

TEST(SceneLoader, LoadsBinaryGlb)
{
    const std::string json = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 72}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})";
    const cglib::SceneFile scene
        = cglib::load_scene(write_file(cglib_test::scratch_dir() / "scene.glb", glb(json, one_triangle())));
    EXPECT_EQ(scene.soup.vertices, (std::vector<glm::vec3> { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }));
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(SceneLoader, LoadsExternalBuffersInsideTheFilesFolder)
{
    const auto dir = cglib_test::scratch_dir();
    const Bytes b = one_triangle();
    write_file(dir / "data" / "triangle data.bin", std::string(b.data().begin(), b.data().end()));
    const std::string path = write_file(dir / "scene.gltf", R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": 72, "uri": "data/./triangle%20data.bin"}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})");
    const cglib::SceneFile scene = cglib::load_scene(path);
    EXPECT_EQ(scene.soup.vertices, (std::vector<glm::vec3> { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }));
}

TEST(SceneLoader, TexturesAreNeverRequired)
{
    // The material names a texture whose image file does not exist.
    const cglib::SceneFile scene = load_json(triangle_file(R"(
      "images": [{"uri": "missing.png"}], "textures": [{"source": 0}],
      "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.6, 0.7, 1],
                                               "baseColorTexture": {"index": 0}}}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}])",
        R"(, "material": 0)"));
    ASSERT_EQ(scene.soup.num_triangles(), 1u);
    EXPECT_EQ(scene.soup.materials[0].base_color, glm::vec3(0.5f, 0.6f, 0.7f));
}
