// Internal to the trade-off studies and the extremes: small meshes made in code, and the
// error of a hit's t against double precision.
#pragma once

#include <cglib/rt/ray.h>
#include <cglib/rt/triangle_soup.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cglib::jobs::tradeoffs {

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

/// A closed unit sphere around the origin: `rings` bands of `segments` quads, fans at the
/// poles. Each grid point is computed once, so shared vertices are bit-identical and the
/// mesh has no cracks: every ray from inside must hit it.
inline TriangleSoup sphere_mesh(int rings, int segments)
{
    const double pi = 3.14159265358979323846;
    std::vector<glm::vec3> grid(static_cast<size_t>((rings + 1) * segments));
    auto at = [&](int r, int s) -> glm::vec3& { return grid[static_cast<size_t>(r * segments + (s % segments))]; };
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const double theta = pi * r / rings, phi = 2.0 * pi * s / segments;
            at(r, s) = glm::vec3(
                float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)), float(std::cos(theta)));
        }
    for (int s = 0; s < segments; ++s) {
        at(0, s) = glm::vec3(0.0f, 0.0f, 1.0f);
        at(rings, s) = glm::vec3(0.0f, 0.0f, -1.0f);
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

/// |t - t_exact| / t_exact, where t_exact is where the ray meets the triangle's plane,
/// computed in double from the same float inputs.
inline double relative_t_error(const Ray& ray, const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2, float t)
{
    const glm::dvec3 a(v0), b(v1), c(v2), o(ray.origin), d(ray.direction);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double exact = glm::dot(n, a - o) / glm::dot(n, d);
    return exact != 0.0 ? std::abs(double(t) - exact) / std::abs(exact) : std::abs(double(t));
}

/// The median, 99th percentile and largest of some errors (all 0 for none).
struct ErrorQuantiles {
    double median = 0.0, p99 = 0.0, max = 0.0;
};

inline ErrorQuantiles quantiles(std::vector<double> errors)
{
    if (errors.empty())
        return {};
    std::sort(errors.begin(), errors.end());
    auto at = [&](double q) { return errors[static_cast<size_t>(q * double(errors.size() - 1))]; };
    return { at(0.5), at(0.99), errors.back() };
}

} // namespace cglib::jobs::tradeoffs
