// make_scenes' mesh generators: grids, boxes, an icosphere, an arch and a torus knot, each
// vertex computed the same way on every run.
#include "scene_meshes.h"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace scene_meshes {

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

void add_box(Mesh& mesh, const glm::vec3& lo, const glm::vec3& hi, int n, bool inwards)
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

void append(Mesh& mesh, const Mesh& part, const glm::vec3& offset, float scale)
{
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (std::size_t i = 0; i < part.positions.size(); ++i)
        mesh.add_vertex(offset + scale * part.positions[i], part.normals[i]);
    for (std::uint32_t index : part.indices)
        mesh.indices.push_back(first + index);
}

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

} // namespace scene_meshes
