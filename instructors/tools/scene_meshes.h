// Internal to make_scenes (make_scenes.cpp, scene_meshes.cpp): the meshes of the shipped
// scenes, made procedurally and deterministically, and the generator that places them.
#pragma once

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace scene_meshes {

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
void add_grid(Mesh& mesh, const glm::vec3& origin, const glm::vec3& u, const glm::vec3& v, int nu, int nv);

/// An axis-aligned box from `lo` to `hi`, each face a grid of n x n quads, facing outwards
/// (or inwards, for a room seen from inside).
void add_box(Mesh& mesh, const glm::vec3& lo, const glm::vec3& hi, int n, bool inwards = false);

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
Mesh icosphere(int levels);

/// Appends `part` to `mesh`, moved by `offset` and scaled by `scale`.
void append(Mesh& mesh, const Mesh& part, const glm::vec3& offset, float scale);

/// A round arch in the xy plane: a half annulus from angle 0 to pi with the given radii,
/// `depth` thick along z (centred on z = 0), its springing points at y = 0.
Mesh arch(float inner, float outer, float depth, int segments);

/// A tube of radius `tube` around the (p, q) torus knot of radii R and r, `length_segments`
/// along the curve and `around` around it: a finely tessellated smooth object. The curve's
/// frame is computed in double precision (its second difference is tiny).
Mesh torus_knot(int p, int q, double big_r, double small_r, float tube, int length_segments, int around);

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

} // namespace scene_meshes
