// make_scenes: writes the shipped scenes assets/scenes/hall.glb and small_room.glb.
//
//   make_scenes OUTPUT_DIR
//
// Both scenes are procedural and deterministic: the same program writes the same bytes on
// every run (no clock, no std::random distributions, whose results differ between
// standard libraries; a fixed-seed generator of its own instead).
//
// Sections: geometry · glTF writer · the hall · the small room · main
//
// Exit status: 0 success, 1 a file could not be written, 2 usage error.
#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>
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

// =========================================================================================
// Geometry
// =========================================================================================

constexpr float pi = glm::pi<float>();

/// An indexed triangle mesh with per-vertex normals.
struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> indices;

    std::size_t num_triangles() const { return indices.size() / 3; }

    std::uint32_t add_vertex(const glm::vec3& p, const glm::vec3& n)
    {
        positions.push_back(p);
        normals.push_back(n);
        return static_cast<std::uint32_t>(positions.size() - 1);
    }
    void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { indices.insert(indices.end(), { a, b, c }); }
};

/// A flat grid of nu x nv quads over the parallelogram origin + s * u + t * v (s, t in
/// [0, 1]), facing along cross(u, v) (counter-clockwise seen from that side). Where all
/// coordinates are multiples of a power of two (as in the small room), neighbouring grids
/// meet at bit-identical vertices.
void add_grid(Mesh& mesh, const glm::vec3& origin, const glm::vec3& u, const glm::vec3& v, int nu, int nv)
{
    const glm::vec3 normal = glm::normalize(glm::cross(u, v));
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i)
            mesh.add_vertex(origin + u * (float(i) / float(nu)) + v * (float(j) / float(nv)), normal);
    const auto row = static_cast<std::uint32_t>(nu + 1);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const std::uint32_t a = first + static_cast<std::uint32_t>(j) * row + static_cast<std::uint32_t>(i);
            mesh.add_triangle(a, a + 1, a + row + 1);
            mesh.add_triangle(a, a + row + 1, a + row);
        }
}

/// An axis-aligned box from `lo` to `hi`, each face a grid of n x n quads, facing outwards
/// (or inwards, for a room seen from inside).
void add_box(Mesh& mesh, const glm::vec3& lo, const glm::vec3& hi, int n, bool inwards = false)
{
    const glm::vec3 d = hi - lo;
    const glm::vec3 x(d.x, 0, 0), y(0, d.y, 0), z(0, 0, d.z);
    struct Face {
        glm::vec3 origin, u, v;
    };
    // Outward-facing: cross(u, v) points away from the box.
    const Face faces[6] = {
        { lo, z, y }, // -x
        { lo + x, y, z }, // +x
        { lo, x, z }, // -y
        { lo + y, z, x }, // +y
        { lo, y, x }, // -z
        { lo + z, x, y }, // +z
    };
    for (const Face& f : faces)
        if (inwards)
            add_grid(mesh, f.origin, f.v, f.u, n, n);
        else
            add_grid(mesh, f.origin, f.u, f.v, n, n);
}

/// A smooth surface of revolution around the y axis through `base`: the profile gives
/// (radius, height) at `rings + 1` points; `segments` around.
template <typename Profile>
void add_revolution(Mesh& mesh, const glm::vec3& base, int segments, int rings, Profile profile)
{
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (int j = 0; j <= rings; ++j) {
        const float t = float(j) / float(rings);
        const glm::vec2 rh = profile(t);
        // The profile's normal from a central difference along t.
        const float dt = 1e-3f;
        const glm::vec2 d = profile(std::min(t + dt, 1.0f)) - profile(std::max(t - dt, 0.0f));
        const glm::vec2 profile_normal = glm::normalize(glm::vec2(d.y, -d.x));
        for (int i = 0; i < segments; ++i) {
            const float phi = 2.0f * pi * float(i) / float(segments);
            const glm::vec3 radial(std::cos(phi), 0.0f, -std::sin(phi));
            mesh.add_vertex(base + rh.x * radial + glm::vec3(0, rh.y, 0),
                glm::normalize(profile_normal.x * radial + glm::vec3(0, profile_normal.y, 0)));
        }
    }
    const auto seg = static_cast<std::uint32_t>(segments);
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(rings); ++j)
        for (std::uint32_t i = 0; i < seg; ++i) {
            const std::uint32_t a = first + j * seg + i, b = first + j * seg + (i + 1) % seg;
            mesh.add_triangle(a, b, b + seg);
            mesh.add_triangle(a, b + seg, a + seg);
        }
}

/// A unit icosphere subdivided `levels` times (20 * 4^levels triangles), centred at the origin.
Mesh icosphere(int levels)
{
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    std::vector<glm::vec3> p = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t },
        { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
    std::vector<std::array<std::uint32_t, 3>> faces = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
        { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 },
        { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
    for (glm::vec3& v : p)
        v = glm::normalize(v);
    for (int level = 0; level < levels; ++level) {
        std::vector<std::array<std::uint32_t, 3>> finer;
        // Each edge's midpoint once, found by the edge's sorted vertex pair.
        std::vector<std::array<std::uint32_t, 3>> midpoints; // (a, b, index), a < b
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            if (a > b)
                std::swap(a, b);
            for (const auto& m : midpoints)
                if (m[0] == a && m[1] == b)
                    return m[2];
            p.push_back(glm::normalize(p[a] + p[b]));
            const auto index = static_cast<std::uint32_t>(p.size() - 1);
            midpoints.push_back({ a, b, index });
            return index;
        };
        for (const auto& f : faces) {
            const std::uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
            finer.push_back({ f[0], ab, ca });
            finer.push_back({ f[1], bc, ab });
            finer.push_back({ f[2], ca, bc });
            finer.push_back({ ab, bc, ca });
        }
        faces = finer;
    }
    Mesh mesh;
    for (const glm::vec3& v : p)
        mesh.add_vertex(v, v);
    for (const auto& f : faces)
        mesh.add_triangle(f[0], f[1], f[2]);
    return mesh;
}

/// Appends `part` to `mesh`, moved by `offset` and scaled by `scale`.
void append(Mesh& mesh, const Mesh& part, const glm::vec3& offset, float scale)
{
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (std::size_t i = 0; i < part.positions.size(); ++i)
        mesh.add_vertex(offset + scale * part.positions[i], part.normals[i]);
    for (std::uint32_t index : part.indices)
        mesh.indices.push_back(first + index);
}

/// A round arch in the xy plane: a half annulus from angle 0 to pi with the given radii,
/// `depth` thick along z (centred on z = 0), its springing points at y = 0.
Mesh arch(float inner, float outer, float depth, int segments)
{
    Mesh mesh;
    const float half = depth / 2.0f;
    auto ring_point = [](float r, int i, int n, float z) {
        const float a = pi * float(i) / float(n);
        return glm::vec3(r * std::cos(a), r * std::sin(a), z);
    };
    for (int i = 0; i < segments; ++i) {
        const glm::vec3 dir0 = glm::normalize(ring_point(1, i, segments, 0));
        const glm::vec3 dir1 = glm::normalize(ring_point(1, i + 1, segments, 0));
        // outer surface (extrados), facing away from the centre
        {
            const std::uint32_t a = mesh.add_vertex(ring_point(outer, i, segments, -half), dir0);
            const std::uint32_t b = mesh.add_vertex(ring_point(outer, i + 1, segments, -half), dir1);
            const std::uint32_t c = mesh.add_vertex(ring_point(outer, i + 1, segments, half), dir1);
            const std::uint32_t d = mesh.add_vertex(ring_point(outer, i, segments, half), dir0);
            mesh.add_triangle(a, b, c);
            mesh.add_triangle(a, c, d);
        }
        // inner surface (intrados), facing the centre
        {
            const std::uint32_t a = mesh.add_vertex(ring_point(inner, i, segments, -half), -dir0);
            const std::uint32_t b = mesh.add_vertex(ring_point(inner, i + 1, segments, -half), -dir1);
            const std::uint32_t c = mesh.add_vertex(ring_point(inner, i + 1, segments, half), -dir1);
            const std::uint32_t d = mesh.add_vertex(ring_point(inner, i, segments, half), -dir0);
            mesh.add_triangle(a, c, b);
            mesh.add_triangle(a, d, c);
        }
        // front (+z) and back (-z) faces
        for (int side = 0; side < 2; ++side) {
            const float z = side == 0 ? half : -half;
            const glm::vec3 n(0, 0, side == 0 ? 1.0f : -1.0f);
            const std::uint32_t a = mesh.add_vertex(ring_point(inner, i, segments, z), n);
            const std::uint32_t b = mesh.add_vertex(ring_point(outer, i, segments, z), n);
            const std::uint32_t c = mesh.add_vertex(ring_point(outer, i + 1, segments, z), n);
            const std::uint32_t d = mesh.add_vertex(ring_point(inner, i + 1, segments, z), n);
            if (side == 0) {
                mesh.add_triangle(a, b, c);
                mesh.add_triangle(a, c, d);
            } else {
                mesh.add_triangle(a, c, b);
                mesh.add_triangle(a, d, c);
            }
        }
    }
    return mesh;
}

/// A tube of radius `tube` around the (p, q) torus knot of radii R and r, `length_segments`
/// along the curve and `around` around it: a finely tessellated smooth object. The curve's
/// frame is computed in double precision (its second difference is tiny).
Mesh torus_knot(int p, int q, double big_r, double small_r, float tube, int length_segments, int around)
{
    auto curve = [&](double t) {
        const double r = big_r + small_r * std::cos(q * t);
        return glm::dvec3(r * std::cos(p * t), small_r * std::sin(q * t), r * std::sin(p * t));
    };
    Mesh mesh;
    for (int i = 0; i < length_segments; ++i) {
        const double t = 2.0 * glm::pi<double>() * i / length_segments;
        const double h = 1e-4;
        const glm::dvec3 c = curve(t);
        const glm::dvec3 tangent = glm::normalize(curve(t + h) - curve(t - h));
        // A frame from the second difference (the knot's curvature never vanishes).
        const glm::dvec3 bend = curve(t + h) - 2.0 * c + curve(t - h);
        const glm::dvec3 normal = glm::normalize(bend - glm::dot(bend, tangent) * tangent);
        const glm::dvec3 binormal = glm::cross(tangent, normal);
        for (int j = 0; j < around; ++j) {
            const double a = 2.0 * glm::pi<double>() * j / around;
            const glm::vec3 n(std::cos(a) * normal + std::sin(a) * binormal);
            mesh.add_vertex(glm::vec3(c) + tube * n, n);
        }
    }
    const auto len = static_cast<std::uint32_t>(length_segments), ar = static_cast<std::uint32_t>(around);
    for (std::uint32_t i = 0; i < len; ++i)
        for (std::uint32_t j = 0; j < ar; ++j) {
            const std::uint32_t a = i * ar + j, b = i * ar + (j + 1) % ar;
            const std::uint32_t c = ((i + 1) % len) * ar + (j + 1) % ar, d = ((i + 1) % len) * ar + j;
            mesh.add_triangle(a, b, c);
            mesh.add_triangle(a, c, d);
        }
    return mesh;
}

/// A small deterministic generator (xorshift64*), the same on every platform.
class Random
{
public:
    explicit Random(std::uint64_t seed)
        : m_state(seed)
    {
    }
    /// Uniform in [lo, hi).
    float uniform(float lo, float hi)
    {
        m_state ^= m_state >> 12;
        m_state ^= m_state << 25;
        m_state ^= m_state >> 27;
        const std::uint64_t bits = (m_state * 2685821657736338717ULL) >> 40; // 24 bits
        return lo + (hi - lo) * (float(bits) / float(1 << 24));
    }

private:
    std::uint64_t m_state;
};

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
