// Internal to the tests: procedural triangle soups and ray sets for the BVH suites (the
// sheet's and the framework's).
#pragma once

#include <cglib/rt/ray.h>
#include <cglib/rt/triangle_soup.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace cglib_test {

/// A vector of three draws of `draw()`, made in a fixed order. The order in which a call's
/// arguments are evaluated is unspecified (g++ takes them right to left, clang left to
/// right), so `glm::vec3(draw(), draw(), draw())` would give other meshes and rays with
/// another compiler. z, y, x: the order in which g++ made the sets the tests were written with.
template <class Draw> auto draw_vec3(Draw&& draw)
{
    using Scalar = decltype(draw());
    const Scalar z = draw();
    const Scalar y = draw();
    const Scalar x = draw();
    return glm::vec<3, Scalar>(x, y, z);
}

inline void add_triangle(TriangleSoup& soup, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
    soup.vertices.insert(soup.vertices.end(), { a, b, c });
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    const glm::vec3 normal = length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
    soup.normals.insert(soup.normals.end(), { normal, normal, normal });
    soup.material_ids.push_back(0);
    if (soup.materials.empty())
        soup.materials.push_back(Material {});
}

/// `count` triangles with random vertices around random centres in [0, 1]^3, of sizes
/// spread over two orders of magnitude (so that boxes overlap unevenly).
inline TriangleSoup random_triangles(int count, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    TriangleSoup soup;
    for (int i = 0; i < count; ++i) {
        const glm::vec3 centre = draw_vec3([&] { return unit(rng); });
        const float size = 0.005f * std::pow(100.0f, unit(rng));
        auto vertex = [&] { return centre + size * draw_vec3([&] { return unit(rng) - 0.5f; }); };
        const glm::vec3 a = vertex(), b = vertex(), c = vertex();
        add_triangle(soup, a, b, c);
    }
    return soup;
}

/// A closed latitude-longitude sphere of radius `radius` around `centre`, outward facing:
/// `rings` bands of `segments` quads, fans at the poles. Shared vertices are bit-identical
/// (each grid point is computed once), so the mesh has no cracks.
inline TriangleSoup sphere(int rings, int segments, glm::vec3 centre = glm::vec3(0.0f), float radius = 1.0f)
{
    const double pi = 3.14159265358979323846;
    std::vector<glm::vec3> grid(static_cast<size_t>((rings + 1) * segments));
    auto at = [&](int r, int s) -> glm::vec3& { return grid[static_cast<size_t>(r * segments + (s % segments))]; };
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const double theta = pi * r / rings, phi = 2.0 * pi * s / segments;
            at(r, s) = centre
                + radius
                    * glm::vec3(float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
                        float(std::cos(theta)));
        }
    // The poles as single points, so that the fans close exactly.
    for (int s = 0; s < segments; ++s) {
        at(0, s) = centre + glm::vec3(0.0f, 0.0f, radius);
        at(rings, s) = centre - glm::vec3(0.0f, 0.0f, radius);
    }
    TriangleSoup soup;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const glm::vec3 a = at(r, s), b = at(r + 1, s), c = at(r + 1, s + 1), d = at(r, s + 1);
            if (r != 0)
                add_triangle(soup, a, b, d);
            if (r != rings - 1)
                add_triangle(soup, b, c, d);
        }
    return soup;
}

/// An n x n grid of unit quads (two triangles each) in the plane z = 0, from (0, 0) to
/// (n, n): every box is flat in z but for the epsilon.
inline TriangleSoup grid(int n)
{
    TriangleSoup soup;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const glm::vec3 a(float(x), float(y), 0.0f), b(float(x + 1), float(y), 0.0f),
                c(float(x + 1), float(y + 1), 0.0f), d(float(x), float(y + 1), 0.0f);
            add_triangle(soup, a, b, c);
            add_triangle(soup, a, c, d);
        }
    return soup;
}

/// `count` different triangles that all have the same box centre (the origin): rotated
/// copies of one triangle, symmetric about the centre in every axis.
inline TriangleSoup same_centre(int count, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    TriangleSoup soup;
    for (int i = 0; i < count; ++i) {
        // Vertices p, -p and a point inside the box of those two: centre exactly 0.
        const glm::vec3 p = draw_vec3([&] { return unit(rng); });
        const glm::vec3 q = glm::abs(p) * draw_vec3([&] { return unit(rng); });
        add_triangle(soup, p, -p, q);
    }
    return soup;
}

/// Zero-area triangles: collinear vertices and points (all three vertices equal).
inline TriangleSoup degenerate(int count, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    TriangleSoup soup;
    for (int i = 0; i < count; ++i) {
        const glm::vec3 a = draw_vec3([&] { return unit(rng); });
        const glm::vec3 d = draw_vec3([&] { return unit(rng) * 0.1f; });
        if (i % 2 == 0)
            add_triangle(soup, a, a + d, a + 2.0f * d);
        else
            add_triangle(soup, a, a, a);
    }
    return soup;
}

/// The soup with every vertex mapped by p -> p * scale + offset.
inline TriangleSoup transformed(TriangleSoup soup, float scale, glm::vec3 offset)
{
    for (glm::vec3& v : soup.vertices)
        v = v * scale + offset;
    return soup;
}

/// The smallest box around the soup's finite vertices (not padded), as (lo, hi).
inline std::pair<glm::vec3, glm::vec3> bounds(const TriangleSoup& soup)
{
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
    for (const glm::vec3& v : soup.vertices)
        if (std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
    return { lo, hi };
}

/// A ray with a label saying how it was made, for failure messages.
struct TestRay {
    Ray ray;
    const char* kind;
};

/// `count` rays for the soup, a quarter of each kind:
///  - "random": origins in the soup's box enlarged by half its size on every side,
///    directions uniform on the sphere;
///  - "inside": origins inside the soup's box (so inside many node boxes);
///  - "axis-parallel": directions +-X, +-Y, +-Z with the other components +0 or -0, some
///    with origins exactly on a vertex coordinate (a slab plane of some box);
///  - "grazing": aimed at a random point of a random triangle's edge or at a vertex.
inline std::vector<TestRay> test_rays(const TriangleSoup& soup, int count, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    const auto [lo, hi] = bounds(soup);
    const glm::vec3 size = glm::max(hi - lo, glm::vec3(1e-3f) * glm::max(glm::abs(lo), glm::abs(hi)));
    auto random_in = [&](glm::vec3 a, glm::vec3 b) { return a + (b - a) * draw_vec3([&] { return unit(rng); }); };
    auto random_direction = [&] {
        glm::vec3 d;
        do
            d = draw_vec3([&] { return normal(rng); });
        while (glm::length(d) < 1e-3f);
        return glm::normalize(d);
    };
    const size_t triangles = soup.num_triangles();
    std::uniform_int_distribution<size_t> pick(0, triangles > 0 ? 3 * triangles - 1 : 0);
    std::vector<TestRay> rays;
    rays.reserve(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) {
        Ray ray;
        const char* kind = "";
        switch (i % 4) {
        case 0:
            ray.origin = random_in(lo - 0.5f * size, hi + 0.5f * size);
            ray.direction = random_direction();
            kind = "random";
            break;
        case 1:
            ray.origin = random_in(lo, hi);
            ray.direction = random_direction();
            kind = "inside";
            break;
        case 2: {
            ray.origin = random_in(lo - 0.25f * size, hi + 0.25f * size);
            const int axis = static_cast<int>(rng() % 3);
            ray.direction = glm::vec3(rng() % 2 ? 0.0f : -0.0f, rng() % 2 ? 0.0f : -0.0f, rng() % 2 ? 0.0f : -0.0f);
            ray.direction[axis] = rng() % 2 ? 1.0f : -1.0f;
            if (triangles > 0 && rng() % 2) // origin on the slab planes of a vertex
                for (int a = 0; a < 3; ++a)
                    if (a != axis)
                        ray.origin[a] = soup.vertices[pick(rng)][a];
            kind = "axis-parallel";
            break;
        }
        default: {
            glm::vec3 target = random_in(lo, hi);
            if (triangles > 0) {
                const size_t corner = pick(rng);
                const size_t next = corner - corner % 3 + (corner + 1) % 3;
                const float s = (rng() % 4 == 0) ? 0.0f : unit(rng); // a quarter hit a vertex
                target = soup.vertices[corner] + s * (soup.vertices[next] - soup.vertices[corner]);
            }
            ray.direction = random_direction();
            ray.origin = target - (0.5f + unit(rng)) * glm::length(size) * ray.direction;
            kind = "grazing";
        }
        }
        rays.push_back({ ray, kind });
    }
    return rays;
}

} // namespace cglib_test
