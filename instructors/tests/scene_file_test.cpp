// load_scene: every glTF feature the loader supports and every kind of bad file, each on a
// small file written by the test, plus the shipped scenes.
//
// Sections: file writing helpers · features · bad files · skipped triangles · shipped scenes ·
//           corrupted files
#include "test_support.h"

#include <cglib/rt/scene_file.h>

#include <gtest/gtest.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

// =========================================================================================
// File writing helpers
// =========================================================================================

/// Little-endian bytes of a glTF buffer, built value by value.
class Bytes
{
public:
    template <typename T> Bytes& put(std::initializer_list<T> values)
    {
        for (T v : values) {
            unsigned char raw[sizeof(T)];
            std::memcpy(raw, &v, sizeof(T));
            m_data.insert(m_data.end(), raw, raw + sizeof(T));
        }
        return *this;
    }
    Bytes& floats(std::initializer_list<float> values) { return put<float>(values); }
    Bytes& pad4()
    {
        while (m_data.size() % 4 != 0)
            m_data.push_back(0);
        return *this;
    }
    std::size_t size() const { return m_data.size(); }
    const std::vector<unsigned char>& data() const { return m_data; }

private:
    std::vector<unsigned char> m_data;
};

std::string base64(const std::vector<unsigned char>& bytes)
{
    static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const unsigned b0 = bytes[i], b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0,
                       b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const unsigned triple = (b0 << 16) | (b1 << 8) | b2;
        out += alphabet[(triple >> 18) & 63];
        out += alphabet[(triple >> 12) & 63];
        out += i + 1 < bytes.size() ? alphabet[(triple >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? alphabet[triple & 63] : '=';
    }
    return out;
}

/// `json` with the word BUFFERS replaced by a buffer list holding `bytes` as a data URI.
std::string with_buffer(const Bytes& bytes, std::string json)
{
    const std::string buffers = R"("buffers": [{"byteLength": )" + std::to_string(bytes.size())
        + R"(, "uri": "data:application/octet-stream;base64,)" + base64(bytes.data()) + "\"}]";
    const std::size_t at = json.find("BUFFERS");
    if (at != std::string::npos)
        json.replace(at, 7, buffers);
    return json;
}

std::string write_file(const std::filesystem::path& path, const std::string& content)
{
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << content;
    return path.string();
}

/// A binary glTF file: the 12-byte header, the JSON chunk (padded with spaces) and, if
/// `bin` is not empty, the BIN chunk (padded with zeros).
std::string glb(std::string json, const Bytes& bin)
{
    while (json.size() % 4 != 0)
        json += ' ';
    std::vector<unsigned char> payload = bin.data();
    while (payload.size() % 4 != 0)
        payload.push_back(0);
    auto u32 = [](std::uint32_t v) {
        std::string s(4, '\0');
        std::memcpy(&s[0], &v, 4);
        return s;
    };
    const std::uint32_t total
        = static_cast<std::uint32_t>(12 + 8 + json.size() + (payload.empty() ? 0 : 8 + payload.size()));
    std::string out = "glTF" + u32(2) + u32(total) + u32(static_cast<std::uint32_t>(json.size())) + "JSON" + json;
    if (!payload.empty())
        out += u32(static_cast<std::uint32_t>(payload.size())) + "BIN" + std::string(1, '\0')
            + std::string(payload.begin(), payload.end());
    return out;
}

/// Writes `json` as scene.gltf into the test's scratch folder and loads it.
cglib::SceneFile load_json(const std::string& json)
{
    return cglib::load_scene(write_file(cglib_test::scratch_dir() / "scene.gltf", json));
}

/// Loading `path` must throw std::runtime_error "PATH: ..." whose text contains `problem`.
void expect_load_error(const std::string& path, const std::string& problem)
{
    try {
        cglib::load_scene(path);
        ADD_FAILURE() << path << " loaded; expected an error containing '" << problem << "'";
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << "the message does not start with the path: " << message;
        EXPECT_NE(message.find(problem), std::string::npos)
            << "expected '" << problem << "' in the message: " << message;
    }
}

void expect_json_error(const std::string& json, const std::string& problem)
{
    expect_load_error(write_file(cglib_test::scratch_dir() / "scene.gltf", json), problem);
}

/// Some warning of `scene` starts with the file's path and contains `text`.
::testing::AssertionResult has_warning(const cglib::SceneFile& scene, const std::string& text)
{
    for (const std::string& warning : scene.warnings)
        if (warning.find(text) != std::string::npos && warning.find(".gltf: ") != std::string::npos)
            return ::testing::AssertionSuccess();
    std::string all;
    for (const std::string& warning : scene.warnings)
        all += "\n  " + warning;
    return ::testing::AssertionFailure() << "no warning contains '" << text << "'; warnings:" << all;
}

// The triangle (0,0,0), (1,0,0), (0,1,0) with normals +z: 36 bytes of positions, then 36
// bytes of normals.
Bytes one_triangle()
{
    Bytes b;
    b.floats({ 0, 0, 0, 1, 0, 0, 0, 1, 0 });
    b.floats({ 0, 0, 1, 0, 0, 1, 0, 0, 1 });
    return b;
}

// A file with the triangle above shown by `nodes` (the mesh is mesh 0).
std::string triangle_file(const std::string& nodes_and_scenes, const std::string& primitive_extra = "")
{
    return with_buffer(one_triangle(),
        R"({
      "asset": {"version": "2.0"},
      BUFFERS,
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                      {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1})"
            + primitive_extra + R"(}]}],
      )" + nodes_and_scenes
            + "}");
}

const std::string one_node = R"("nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0)";

void expect_near(const glm::vec3& actual, const glm::dvec3& expected, double tolerance, const std::string& what)
{
    EXPECT_NEAR(actual.x, expected.x, tolerance) << what;
    EXPECT_NEAR(actual.y, expected.y, tolerance) << what;
    EXPECT_NEAR(actual.z, expected.z, tolerance) << what;
}

/// The triangle's geometric normal (unit length) from its stored vertices, in double.
glm::dvec3 face_normal(const TriangleSoup& soup, std::size_t t)
{
    const glm::dvec3 a(soup.vertices[3 * t]), b(soup.vertices[3 * t + 1]), c(soup.vertices[3 * t + 2]);
    return glm::normalize(glm::cross(b - a, c - a));
}

} // namespace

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

namespace {

// Five vertices of a zigzag in the z = 0 plane: 0 (0,0), 1 (0,1), 2 (1,0), 3 (1,1), 4 (2,0).
Bytes zigzag()
{
    Bytes b;
    b.floats({ 0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0 });
    return b;
}

std::string zigzag_file(int mode)
{
    return with_buffer(zigzag(),
        R"({
      "asset": {"version": "2.0"}, BUFFERS,
      "bufferViews": [{"buffer": 0, "byteLength": 60}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 5, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": )"
            + std::to_string(mode) + R"(}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
    })");
}

} // namespace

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

// =========================================================================================
// Shipped scenes
// =========================================================================================

namespace {

std::string shipped(const std::string& name)
{
    return std::string(CGLIB_ASSETS_DIR) + "/scenes/" + name;
}

struct Bounds {
    glm::dvec3 lo { std::numeric_limits<double>::infinity() };
    glm::dvec3 hi { -std::numeric_limits<double>::infinity() };
    bool contains_strictly(const glm::dvec3& p) const
    {
        return p.x > lo.x && p.y > lo.y && p.z > lo.z && p.x < hi.x && p.y < hi.y && p.z < hi.z;
    }
};

Bounds bounds_of(const TriangleSoup& soup)
{
    Bounds b;
    for (const glm::vec3& v : soup.vertices) {
        b.lo = glm::min(b.lo, glm::dvec3(v));
        b.hi = glm::max(b.hi, glm::dvec3(v));
    }
    return b;
}

double area(const TriangleSoup& soup, std::size_t t)
{
    const glm::dvec3 a(soup.vertices[3 * t]), b(soup.vertices[3 * t + 1]), c(soup.vertices[3 * t + 2]);
    return 0.5 * glm::length(glm::cross(b - a, c - a));
}

/// The triangles of the small room's box: the materials floor, walls and ceiling.
std::vector<std::size_t> room_box_triangles(const TriangleSoup& soup)
{
    std::vector<std::size_t> box;
    for (std::size_t t = 0; t < soup.num_triangles(); ++t) {
        const std::string& name = soup.materials[static_cast<std::size_t>(soup.material_ids[t])].name;
        if (name == "floor" || name == "walls" || name == "ceiling")
            box.push_back(t);
    }
    return box;
}

/// The ray's nearest hit distance with triangle t (double precision, edges included), or
/// infinity.
double hit_distance(const TriangleSoup& soup, std::size_t t, const glm::dvec3& origin, const glm::dvec3& direction)
{
    const glm::dvec3 a(soup.vertices[3 * t]), b(soup.vertices[3 * t + 1]), c(soup.vertices[3 * t + 2]);
    const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(direction, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0)
        return std::numeric_limits<double>::infinity();
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, p) / det;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(direction, q) / det;
    const double distance = glm::dot(e2, q) / det;
    if (u < 0 || v < 0 || u + v > 1 || distance <= 0)
        return std::numeric_limits<double>::infinity();
    return distance;
}

} // namespace

TEST(SceneFiles, HallHasItsTrianglesAndACameraLookingDownTheHall)
{
    const cglib::SceneFile hall = cglib::load_scene(shipped("hall.glb"));
    EXPECT_EQ(hall.soup.num_triangles(), 262020u);
    EXPECT_TRUE(hall.warnings.empty()) << hall.warnings.front();
    ASSERT_TRUE(hall.camera);
    const Bounds b = bounds_of(hall.soup);
    EXPECT_TRUE(b.contains_strictly(glm::dvec3(hall.camera->eye))) << "the camera stands outside the hall";
    const glm::dvec3 view = glm::normalize(glm::dvec3(hall.camera->target - hall.camera->eye));
    EXPECT_GT(std::abs(view.x), 0.95) << "the camera does not look along the hall's long (x) axis";
    EXPECT_GT(hall.camera->up.y, 0.95f);
    EXPECT_GT(hall.camera->vertical_fov_degrees, 30.0f);
    EXPECT_LT(hall.camera->vertical_fov_degrees, 90.0f);
}

TEST(SceneFiles, HallIsAboutTheSizeOfSponza)
{
    // Crytek Sponza spans about 36 m x 15 m x 22 m.
    const Bounds b = bounds_of(cglib::load_scene(shipped("hall.glb")).soup);
    const glm::dvec3 size = b.hi - b.lo;
    EXPECT_NEAR(size.x, 36.0, 6.0);
    EXPECT_NEAR(size.y, 15.0, 5.0);
    EXPECT_NEAR(size.z, 18.0, 6.0);
}

TEST(SceneFiles, HallHasVeryUnevenTriangleSizes)
{
    const TriangleSoup soup = cglib::load_scene(shipped("hall.glb")).soup;
    double smallest = std::numeric_limits<double>::infinity(), largest = 0;
    for (std::size_t t = 0; t < soup.num_triangles(); ++t) {
        smallest = std::min(smallest, area(soup, t));
        largest = std::max(largest, area(soup, t));
    }
    EXPECT_GT(smallest, 0.0);
    EXPECT_GT(largest / smallest, 1e4) << "areas from " << smallest << " to " << largest << " m^2";
}

TEST(SceneFiles, HallMaterialsAreAllUsedAndDistinct)
{
    const TriangleSoup soup = cglib::load_scene(shipped("hall.glb")).soup;
    EXPECT_GE(soup.materials.size(), 6u);
    std::set<int> used(soup.material_ids.begin(), soup.material_ids.end());
    EXPECT_EQ(used.size(), soup.materials.size());
    for (std::size_t i = 0; i < soup.materials.size(); ++i)
        for (std::size_t j = i + 1; j < soup.materials.size(); ++j)
            EXPECT_GT(glm::length(soup.materials[i].base_color - soup.materials[j].base_color), 0.05f)
                << soup.materials[i].name << " and " << soup.materials[j].name << " look alike";
}

TEST(SceneFiles, ShadingNormalsAgreeWithTheWinding)
{
    for (const char* name : { "hall.glb", "small_room.glb" }) {
        const TriangleSoup soup = cglib::load_scene(shipped(name)).soup;
        std::size_t disagreeing = 0, first = 0;
        for (std::size_t t = 0; t < soup.num_triangles(); ++t) {
            const glm::dvec3 face = face_normal(soup, t);
            for (int k = 0; k < 3; ++k)
                if (!(glm::dot(face, glm::dvec3(soup.normals[3 * t + k])) > 0.0) && disagreeing++ == 0)
                    first = t;
        }
        EXPECT_EQ(disagreeing, 0u) << name << ": " << disagreeing << " corners, first in triangle " << first;
    }
}

TEST(SceneFiles, SmallRoomHasAFewHundredTrianglesAndACameraInside)
{
    const cglib::SceneFile room = cglib::load_scene(shipped("small_room.glb"));
    EXPECT_EQ(room.soup.num_triangles(), 364u);
    EXPECT_TRUE(room.warnings.empty());
    ASSERT_TRUE(room.camera);
    const Bounds b = bounds_of(room.soup);
    EXPECT_TRUE(b.contains_strictly(glm::dvec3(room.camera->eye)));
    EXPECT_TRUE(b.contains_strictly(glm::dvec3(room.camera->target)));
}

TEST(SceneFiles, SmallRoomIsClosed)
{
    // Every edge of the box, by exact vertex positions, is used once in each direction:
    // the box is closed, with no crack or T-junction, and consistently oriented.
    const TriangleSoup soup = cglib::load_scene(shipped("small_room.glb")).soup;
    using Point = std::tuple<float, float, float>;
    std::map<std::pair<Point, Point>, int> directed;
    const std::vector<std::size_t> box = room_box_triangles(soup);
    ASSERT_EQ(box.size(), 6u * 32u);
    for (std::size_t t : box)
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 a = soup.vertices[3 * t + k], b = soup.vertices[3 * t + (k + 1) % 3];
            ++directed[{ { a.x, a.y, a.z }, { b.x, b.y, b.z } }];
        }
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({ edge.second, edge.first });
        const auto [ax, ay, az] = edge.first;
        const auto [bx, by, bz] = edge.second;
        EXPECT_EQ(count, 1) << "edge (" << ax << "," << ay << "," << az << ")-(" << bx << "," << by << "," << bz << ")";
        EXPECT_TRUE(reverse != directed.end() && reverse->second == 1)
            << "edge (" << ax << "," << ay << "," << az << ")-(" << bx << "," << by << "," << bz << ") has no opposite";
    }
}

TEST(SceneFiles, SmallRoomShowsTheCameraItsFronts)
{
    const cglib::SceneFile room = cglib::load_scene(shipped("small_room.glb"));
    ASSERT_TRUE(room.camera);
    const glm::dvec3 eye(room.camera->eye);
    for (std::size_t t : room_box_triangles(room.soup))
        EXPECT_GT(glm::dot(face_normal(room.soup, t), eye - glm::dvec3(room.soup.vertices[3 * t])), 0.0)
            << "triangle " << t << " of the room's box turns its back to the camera";
}

TEST(SceneFiles, EveryRayFromTheSmallRoomsCameraHitsTheRoom)
{
    const cglib::SceneFile room = cglib::load_scene(shipped("small_room.glb"));
    ASSERT_TRUE(room.camera);
    const glm::dvec3 eye(room.camera->eye);
    const std::vector<std::size_t> box = room_box_triangles(room.soup);
    std::mt19937 random(4);
    std::normal_distribution<double> gauss;
    for (int r = 0; r < 10000; ++r) {
        const glm::dvec3 direction = glm::normalize(glm::dvec3(gauss(random), gauss(random), gauss(random)));
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t t : box)
            nearest = std::min(nearest, hit_distance(room.soup, t, eye, direction));
        ASSERT_TRUE(std::isfinite(nearest)) << "ray " << r << " in direction (" << direction.x << ", " << direction.y
                                            << ", " << direction.z << ") leaves the room";
    }
}

TEST(SceneFiles, ShippedFilesAreUnderTenMegabytes)
{
    for (const char* name : { "hall.glb", "small_room.glb" })
        EXPECT_LT(std::filesystem::file_size(shipped(name)), 10u * 1000u * 1000u) << name;
}

TEST(SceneFiles, RegeneratingGivesTheCommittedBytes)
{
    const auto dir = cglib_test::scratch_dir();
    const std::string command = std::string("'") + CGLIB_MAKE_SCENES_PATH + "' '" + dir.string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    auto bytes = [](const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    };
    for (const char* name : { "hall.glb", "small_room.glb" }) {
        const std::string made = bytes((dir / name).string());
        EXPECT_FALSE(made.empty()) << name;
        EXPECT_TRUE(made == bytes(shipped(name)))
            << name
            << " differs from the committed file: run build/<preset>/instructors/tools/make_scenes assets/scenes";
    }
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
