// Internal to load_scene's tests (scene_file*_test.cpp): glTF files written byte by byte into
// the test's scratch folder, loaded, and their errors and warnings checked.
#pragma once

#include "test_support.h"

#include <cglib/rt/scene_file.h>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace cglib_test {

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

inline std::string base64(const std::vector<unsigned char>& bytes)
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
inline std::string with_buffer(const Bytes& bytes, std::string json)
{
    const std::string buffers = R"("buffers": [{"byteLength": )" + std::to_string(bytes.size())
        + R"(, "uri": "data:application/octet-stream;base64,)" + base64(bytes.data()) + "\"}]";
    const std::size_t at = json.find("BUFFERS");
    if (at != std::string::npos)
        json.replace(at, 7, buffers);
    return json;
}

inline std::string write_file(const std::filesystem::path& path, const std::string& content)
{
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << content;
    return path.string();
}

/// A binary glTF file: the 12-byte header, the JSON chunk (padded with spaces) and, if
/// `bin` is not empty, the BIN chunk (padded with zeros).
inline std::string glb(std::string json, const Bytes& bin)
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
inline cglib::SceneFile load_json(const std::string& json)
{
    return cglib::load_scene(write_file(cglib_test::scratch_dir() / "scene.gltf", json));
}

/// Loading `path` must throw std::runtime_error "PATH: ..." whose text contains `problem`.
inline void expect_load_error(const std::string& path, const std::string& problem)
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

inline void expect_json_error(const std::string& json, const std::string& problem)
{
    expect_load_error(write_file(cglib_test::scratch_dir() / "scene.gltf", json), problem);
}

/// Some warning of `scene` starts with the file's path and contains `text`.
inline ::testing::AssertionResult has_warning(const cglib::SceneFile& scene, const std::string& text)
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
inline Bytes one_triangle()
{
    Bytes b;
    b.floats({ 0, 0, 0, 1, 0, 0, 0, 1, 0 });
    b.floats({ 0, 0, 1, 0, 0, 1, 0, 0, 1 });
    return b;
}

// A file with the triangle above shown by `nodes` (the mesh is mesh 0).
inline std::string triangle_file(const std::string& nodes_and_scenes, const std::string& primitive_extra = "")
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

inline const std::string one_node = R"("nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0)";

inline void expect_near(const glm::vec3& actual, const glm::dvec3& expected, double tolerance, const std::string& what)
{
    EXPECT_NEAR(actual.x, expected.x, tolerance) << what;
    EXPECT_NEAR(actual.y, expected.y, tolerance) << what;
    EXPECT_NEAR(actual.z, expected.z, tolerance) << what;
}

/// The triangle's geometric normal (unit length) from its stored vertices, in double.
inline glm::dvec3 face_normal(const TriangleSoup& soup, std::size_t t)
{
    const glm::dvec3 a(soup.vertices[3 * t]), b(soup.vertices[3 * t + 1]), c(soup.vertices[3 * t + 2]);
    return glm::normalize(glm::cross(b - a, c - a));
}

// Five vertices of a zigzag in the z = 0 plane: 0 (0,0), 1 (0,1), 2 (1,0), 3 (1,1), 4 (2,0).
inline Bytes zigzag()
{
    Bytes b;
    b.floats({ 0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0 });
    return b;
}

inline std::string zigzag_file(int mode)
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

/// A scene of assets/scenes/.
inline std::string shipped(const std::string& name)
{
    return std::string(CGLIB_ASSETS_DIR) + "/scenes/" + name;
}

} // namespace cglib_test
