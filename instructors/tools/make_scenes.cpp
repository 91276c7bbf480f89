// make_scenes: writes the shipped scenes assets/scenes/hall.glb and small_room.glb.
//
//   make_scenes OUTPUT_DIR
//
// Both scenes are procedural and deterministic: the same program writes the same bytes on
// every run (no clock, no std::random distributions, whose results differ between
// standard libraries; a fixed-seed generator of its own instead).
//
// Sections: glTF writer · the hall · the small room · main (the meshes: scene_meshes.cpp)
//
// Exit status: 0 success, 1 a file could not be written, 2 usage error.
#include "scene_meshes.h"

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace scene_meshes;

// =========================================================================================
// glTF writer
// =========================================================================================

/// Collects meshes, materials and nodes into one tinygltf model with a single buffer.
class GltfBuilder
{
public:
    GltfBuilder()
    {
        m_model.asset.version = "2.0";
        m_model.asset.generator = "cglib tools/make_scenes";
        m_model.buffers.emplace_back();
        m_model.scenes.emplace_back();
        m_model.defaultScene = 0;
    }

    int add_material(const std::string& name, const glm::vec3& base_color)
    {
        tinygltf::Material material;
        material.name = name;
        material.pbrMetallicRoughness.baseColorFactor = { base_color.r, base_color.g, base_color.b, 1.0 };
        material.pbrMetallicRoughness.metallicFactor = 0.0;
        material.pbrMetallicRoughness.roughnessFactor = 0.8;
        m_model.materials.push_back(material);
        return static_cast<int>(m_model.materials.size() - 1);
    }

    /// One mesh with one primitive per (geometry, material) part.
    int add_mesh(const std::string& name, const std::vector<std::pair<const Mesh*, int>>& parts)
    {
        tinygltf::Mesh mesh;
        mesh.name = name;
        for (const auto& [geometry, material] : parts) {
            tinygltf::Primitive primitive;
            primitive.mode = TINYGLTF_MODE_TRIANGLES;
            primitive.material = material;
            primitive.attributes["POSITION"] = add_vec3_accessor(geometry->positions, true);
            primitive.attributes["NORMAL"] = add_vec3_accessor(geometry->normals, false);
            primitive.indices = add_index_accessor(geometry->indices, geometry->positions.size());
            mesh.primitives.push_back(primitive);
        }
        m_model.meshes.push_back(mesh);
        return static_cast<int>(m_model.meshes.size() - 1);
    }

    /// A root node showing `mesh` with a TRS transform.
    void add_node(const std::string& name, int mesh, const glm::vec3& translation,
        const glm::quat& rotation = { 1, 0, 0, 0 }, float uniform_scale = 1.0f)
    {
        tinygltf::Node node;
        node.name = name;
        node.mesh = mesh;
        if (translation != glm::vec3(0.0f))
            node.translation = { translation.x, translation.y, translation.z };
        if (rotation != glm::quat(1, 0, 0, 0))
            node.rotation = { rotation.x, rotation.y, rotation.z, rotation.w };
        if (uniform_scale != 1.0f)
            node.scale = { uniform_scale, uniform_scale, uniform_scale };
        add_root(node);
    }

    /// A root node holding a perspective camera at `eye` looking at `target`, given by its
    /// camera-to-world matrix.
    void add_camera(const std::string& name, const glm::vec3& eye, const glm::vec3& target, float vertical_fov_degrees,
        float aspect)
    {
        tinygltf::Camera camera;
        camera.type = "perspective";
        camera.name = name;
        camera.perspective.yfov = glm::radians(double(vertical_fov_degrees));
        camera.perspective.aspectRatio = aspect;
        camera.perspective.znear = 0.05;
        camera.perspective.zfar = 1000.0;
        m_model.cameras.push_back(camera);

        const glm::mat4 camera_to_world = glm::inverse(glm::lookAt(eye, target, glm::vec3(0, 1, 0)));
        tinygltf::Node node;
        node.name = name;
        node.camera = static_cast<int>(m_model.cameras.size() - 1);
        const float* m = glm::value_ptr(camera_to_world);
        node.matrix.assign(m, m + 16);
        add_root(node);
    }

    /// The model as binary glTF.
    std::string glb() const
    {
        tinygltf::TinyGLTF writer;
        std::ostringstream out;
        if (!writer.WriteGltfSceneToStream(&m_model, out, false, true))
            throw std::runtime_error("tinygltf could not serialise the model");
        return out.str();
    }

private:
    void add_root(const tinygltf::Node& node)
    {
        m_model.nodes.push_back(node);
        m_model.scenes[0].nodes.push_back(static_cast<int>(m_model.nodes.size() - 1));
    }

    int add_view(const void* data, std::size_t bytes, int target)
    {
        std::vector<unsigned char>& buffer = m_model.buffers[0].data;
        while (buffer.size() % 4 != 0)
            buffer.push_back(0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = buffer.size();
        view.byteLength = bytes;
        view.target = target;
        const auto* begin = static_cast<const unsigned char*>(data);
        buffer.insert(buffer.end(), begin, begin + bytes);
        m_model.bufferViews.push_back(view);
        return static_cast<int>(m_model.bufferViews.size() - 1);
    }

    int add_vec3_accessor(const std::vector<glm::vec3>& values, bool with_bounds)
    {
        tinygltf::Accessor accessor;
        accessor.bufferView = add_view(values.data(), values.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
        accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        accessor.type = TINYGLTF_TYPE_VEC3;
        accessor.count = values.size();
        if (with_bounds) { // glTF requires min and max for POSITION
            glm::vec3 lo(values.front()), hi(values.front());
            for (const glm::vec3& v : values) {
                lo = glm::min(lo, v);
                hi = glm::max(hi, v);
            }
            accessor.minValues = { lo.x, lo.y, lo.z };
            accessor.maxValues = { hi.x, hi.y, hi.z };
        }
        m_model.accessors.push_back(accessor);
        return static_cast<int>(m_model.accessors.size() - 1);
    }

    /// Indices as unsigned short where they fit, else unsigned int.
    int add_index_accessor(const std::vector<std::uint32_t>& indices, std::size_t vertex_count)
    {
        tinygltf::Accessor accessor;
        if (vertex_count <= 65535) {
            std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
            accessor.bufferView = add_view(narrow.data(), narrow.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
            accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        } else {
            accessor.bufferView = add_view(indices.data(), indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
            accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        }
        accessor.type = TINYGLTF_TYPE_SCALAR;
        accessor.count = indices.size();
        m_model.accessors.push_back(accessor);
        return static_cast<int>(m_model.accessors.size() - 1);
    }

    tinygltf::Model m_model;
};

// =========================================================================================
// The hall
// =========================================================================================
//
// A hall about the size of the Crytek Sponza atrium (36 m x 16 m, 14 m high walls, open
// to the sky; y is up, the hall's long axis is x), with triangles of very different sizes:
// metre-sized floor tiles and wall panels, beams of a few huge triangles, two rows of
// finely tessellated columns joined by arches, crates and pots as small clutter, and a
// trefoil knot of 87,936 small triangles in the middle.

constexpr float hall_half_length = 18.0f;
constexpr float hall_half_width = 8.0f;
constexpr float hall_height = 14.0f;
constexpr int columns_per_row = 12;
constexpr float column_spacing = 2.8f;
constexpr float column_row_z = 4.0f;
constexpr float column_height = 8.0f;

std::string make_hall()
{
    GltfBuilder gltf;
    const int floor_material = gltf.add_material("floor", { 0.72f, 0.62f, 0.48f });
    const int wall_material = gltf.add_material("walls", { 0.70f, 0.40f, 0.30f });
    const int column_material = gltf.add_material("columns", { 0.85f, 0.85f, 0.80f });
    const int arch_material = gltf.add_material("arches", { 0.80f, 0.60f, 0.25f });
    const int beam_material = gltf.add_material("beams", { 0.45f, 0.35f, 0.30f });
    const int crate_material = gltf.add_material("crates", { 0.45f, 0.30f, 0.15f });
    const int pot_material = gltf.add_material("pots", { 0.20f, 0.45f, 0.70f });
    const int sculpture_material = gltf.add_material("sculpture", { 0.95f, 0.70f, 0.15f });
    const int pedestal_material = gltf.add_material("pedestal", { 0.30f, 0.30f, 0.35f });

    // Floor: 0.5 m tiles. Walls: 1 m panels facing into the hall.
    Mesh floor;
    add_grid(floor, { -hall_half_length, 0, hall_half_width }, { 2 * hall_half_length, 0, 0 },
        { 0, 0, -2 * hall_half_width }, 72, 32);
    Mesh walls;
    const float l = hall_half_length, w = hall_half_width, h = hall_height;
    add_grid(walls, { -l, 0, -w }, { 2 * l, 0, 0 }, { 0, h, 0 }, 36, 14); // back wall (z = -w), facing +z
    add_grid(walls, { l, 0, w }, { -2 * l, 0, 0 }, { 0, h, 0 }, 36, 14); // front wall (z = +w), facing -z
    add_grid(walls, { -l, 0, w }, { 0, 0, -2 * w }, { 0, h, 0 }, 16, 14); // west wall (x = -l), facing +x
    add_grid(walls, { l, 0, -w }, { 0, 0, 2 * w }, { 0, h, 0 }, 16, 14); // east wall (x = +l), facing -x
    gltf.add_node("floor", gltf.add_mesh("floor", { { &floor, floor_material } }), glm::vec3(0.0f));
    gltf.add_node("walls", gltf.add_mesh("walls", { { &walls, wall_material } }), glm::vec3(0.0f));

    // One column (plinth, base moulding, tapering shaft, capital, abacus), instanced 24
    // times. The turned parts share 48 segments, and each ring where two of them meet is
    // computed by the same float operations from both sides, so they meet without cracks.
    Mesh column;
    constexpr int segments = 48;
    constexpr float moulding_y = 0.35f, moulding_height = 0.3f, capital_height = 0.3f;
    constexpr float shaft_bottom_radius = 0.45f, shaft_top_radius = 0.39f;
    const float shaft_y = moulding_y + moulding_height;
    const float shaft_height = column_height - 2.0f * shaft_y;
    const float capital_y = shaft_y + shaft_height;
    add_box(column, { -0.6f, 0.0f, -0.6f }, { 0.6f, moulding_y, 0.6f }, 1);
    add_revolution(column, { 0, moulding_y, 0 }, segments, 12, [=](float t) {
        const float bulge = (t == 0.0f || t == 1.0f) ? 0.0f : 0.12f * std::sin(pi * t);
        return glm::vec2(shaft_bottom_radius + bulge, moulding_height * t);
    });
    add_revolution(column, { 0, shaft_y, 0 }, segments, 32, [=](float t) {
        const float r
            = t == 1.0f ? shaft_top_radius : shaft_bottom_radius + (shaft_top_radius - shaft_bottom_radius) * t;
        return glm::vec2(r, shaft_height * t);
    });
    add_revolution(column, { 0, capital_y, 0 }, segments, 12,
        [=](float t) { return glm::vec2(shaft_top_radius + 0.2f * t * t, capital_height * t); });
    add_box(column, { -0.65f, capital_y + capital_height, -0.65f }, { 0.65f, column_height, 0.65f }, 1);

    // Arches spring from the abacus of one column to the next.
    const Mesh one_arch = arch(column_spacing / 2.0f - 0.45f, column_spacing / 2.0f, 0.9f, 48);
    // A beam over each arcade: a few huge triangles beside many small ones.
    Mesh beams;
    for (float z : { -column_row_z, column_row_z })
        add_box(beams, { -l + 0.5f, column_height + column_spacing / 2.0f, z - 0.45f },
            { l - 0.5f, column_height + column_spacing / 2.0f + 0.8f, z + 0.45f }, 1);

    const int column_mesh = gltf.add_mesh("column", { { &column, column_material } });
    const int arch_mesh = gltf.add_mesh("arch", { { &one_arch, arch_material } });
    gltf.add_node("beams", gltf.add_mesh("beams", { { &beams, beam_material } }), glm::vec3(0.0f));
    const float first_x = -column_spacing * float(columns_per_row - 1) / 2.0f;
    for (float z : { -column_row_z, column_row_z })
        for (int i = 0; i < columns_per_row; ++i) {
            const float x = first_x + column_spacing * float(i);
            const std::string side = z < 0 ? "north" : "south";
            gltf.add_node("column " + side + " " + std::to_string(i), column_mesh, { x, 0, z });
            if (i + 1 < columns_per_row)
                gltf.add_node("arch " + side + " " + std::to_string(i), arch_mesh,
                    { x + column_spacing / 2.0f, column_height, z });
        }

    // Clutter: crates in the side aisles, baked into one mesh, and pots (one icosphere
    // instanced with translation, rotation and scale).
    Random random(20260413);
    Mesh crates;
    for (int i = 0; i < 60; ++i) {
        const float size = random.uniform(0.3f, 0.8f);
        const float x = random.uniform(-l + 1.0f, l - 1.0f);
        const float z = (i % 2 == 0 ? 1.0f : -1.0f) * random.uniform(5.0f, w - 0.6f);
        add_box(crates, { x - size / 2, 0.0f, z - size / 2 }, { x + size / 2, size, z + size / 2 }, 2);
    }
    gltf.add_node("crates", gltf.add_mesh("crates", { { &crates, crate_material } }), glm::vec3(0.0f));
    const Mesh pot = icosphere(2);
    const int pot_mesh = gltf.add_mesh("pot", { { &pot, pot_material } });
    for (int i = 0; i < 80; ++i) {
        const float radius = random.uniform(0.12f, 0.3f);
        // One draw a statement: the order in which a call's arguments are evaluated is
        // unspecified (g++ takes them right to left, clang left to right). The committed
        // files have z drawn before x.
        const float z = random.uniform(-w + 0.5f, w - 0.5f);
        const float x = random.uniform(-l + 0.5f, l - 0.5f);
        const glm::vec3 position(x, radius, z);
        const glm::quat turn = glm::angleAxis(random.uniform(0.0f, 2.0f * pi), glm::vec3(0, 1, 0));
        gltf.add_node("pot " + std::to_string(i), pot_mesh, position, turn, radius);
    }

    // The sculpture: a trefoil (2, 3) torus knot on a pedestal in the middle of the hall.
    Mesh pedestal;
    add_box(pedestal, { -1.2f, 0.0f, -1.2f }, { 1.2f, 1.0f, 1.2f }, 1);
    const Mesh knot = torus_knot(2, 3, 1.2, 0.6, 0.25f, 916, 48);
    gltf.add_node("pedestal", gltf.add_mesh("pedestal", { { &pedestal, pedestal_material } }), glm::vec3(0.0f));
    // Stood upright (its ring turned into the yz plane) to face the camera.
    gltf.add_node("sculpture", gltf.add_mesh("sculpture", { { &knot, sculpture_material } }), { 0.0f, 3.1f, 0.0f },
        glm::angleAxis(pi / 2.0f, glm::vec3(0, 0, 1)));

    // The camera stands at the west end and looks down the hall's long axis.
    gltf.add_camera("down the hall", { -l + 1.5f, 3.0f, 0.0f }, { l, 2.2f, 0.0f }, 55.0f, 4.0f / 3.0f);
    return gltf.glb();
}

// =========================================================================================
// The small room
// =========================================================================================
//
// A closed box room (6 m x 3 m x 5 m) seen from inside, its walls facing inwards and
// meeting at bit-identical vertices, with a table, a ball and a pillar: 364 triangles.

std::string make_small_room()
{
    GltfBuilder gltf;
    const int floor_material = gltf.add_material("floor", { 0.60f, 0.55f, 0.45f });
    const int wall_material = gltf.add_material("walls", { 0.75f, 0.75f, 0.70f });
    const int ceiling_material = gltf.add_material("ceiling", { 0.90f, 0.90f, 0.90f });
    const int table_material = gltf.add_material("table", { 0.50f, 0.30f, 0.15f });
    const int ball_material = gltf.add_material("ball", { 0.80f, 0.15f, 0.10f });
    const int pillar_material = gltf.add_material("pillar", { 0.20f, 0.40f, 0.75f });

    // All coordinates are multiples of 0.25 m, exact in float, so the faces meet exactly.
    const glm::vec3 lo(-3.0f, 0.0f, -2.5f), hi(3.0f, 3.0f, 2.5f);
    const glm::vec3 d = hi - lo;
    Mesh floor, ceiling, walls;
    add_grid(floor, lo, { 0, 0, d.z }, { d.x, 0, 0 }, 4, 4); // facing +y
    add_grid(ceiling, { lo.x, hi.y, lo.z }, { d.x, 0, 0 }, { 0, 0, d.z }, 4, 4); // facing -y
    add_grid(walls, lo, { d.x, 0, 0 }, { 0, d.y, 0 }, 4, 4); // z = lo.z, facing +z
    add_grid(walls, { lo.x, lo.y, hi.z }, { 0, d.y, 0 }, { d.x, 0, 0 }, 4, 4); // z = hi.z, facing -z
    add_grid(walls, lo, { 0, d.y, 0 }, { 0, 0, d.z }, 4, 4); // x = lo.x, facing +x
    add_grid(walls, { hi.x, lo.y, lo.z }, { 0, 0, d.z }, { 0, d.y, 0 }, 4, 4); // x = hi.x, facing -x
    gltf.add_node("room",
        gltf.add_mesh(
            "room", { { &floor, floor_material }, { &walls, wall_material }, { &ceiling, ceiling_material } }),
        glm::vec3(0.0f));

    Mesh table;
    add_box(table, { -1.0f, 0.7f, -0.6f }, { 1.0f, 0.8f, 0.6f }, 1);
    for (float x : { -0.9f, 0.8f })
        for (float z : { -0.5f, 0.4f })
            add_box(table, { x, 0.0f, z }, { x + 0.1f, 0.7f, z + 0.1f }, 1);
    Mesh ball;
    append(ball, icosphere(1), { 0.0f, 1.1f, 0.0f }, 0.3f);
    Mesh pillar;
    add_revolution(pillar, { 0.0f, 0.0f, 0.0f }, 16, 1, [](float t) { return glm::vec2(0.25f, 3.0f * t); });
    gltf.add_node("table", gltf.add_mesh("table", { { &table, table_material } }), { 0.5f, 0.0f, -1.0f });
    gltf.add_node("ball", gltf.add_mesh("ball", { { &ball, ball_material } }), { 0.5f, 0.0f, -1.0f });
    gltf.add_node("pillar", gltf.add_mesh("pillar", { { &pillar, pillar_material } }), { -2.0f, 0.0f, -1.5f });

    gltf.add_camera("inside", { 2.2f, 1.6f, 1.9f }, { -0.5f, 0.9f, -1.0f }, 60.0f, 4.0f / 3.0f);
    return gltf.glb();
}

// =========================================================================================
// main
// =========================================================================================

/// Writes through a temporary file and a rename, so no partial file is ever left.
void write_file(const std::filesystem::path& path, const std::string& bytes)
{
    const std::filesystem::path temporary = path.string() + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())) || !out.flush()) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            throw std::runtime_error(path.string() + ": cannot write the file");
        }
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        std::filesystem::remove(temporary, error);
        throw std::runtime_error(path.string() + ": cannot write the file");
    }
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]).empty()) {
        std::cerr << "usage: make_scenes OUTPUT_DIR\n"
                     "Writes hall.glb and small_room.glb (deterministic) into OUTPUT_DIR.\n";
        return 2;
    }
    const std::filesystem::path dir(argv[1]);
    try {
        std::error_code error;
        if (!std::filesystem::is_directory(dir, error))
            throw std::runtime_error(dir.string() + ": not a folder");
        write_file(dir / "hall.glb", make_hall());
        write_file(dir / "small_room.glb", make_small_room());
    } catch (const std::exception& e) {
        std::cerr << e.what() << '\n';
        return 1;
    }
    return 0;
}
