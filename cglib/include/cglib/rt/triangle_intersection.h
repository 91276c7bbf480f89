/// \file
/// Ray-triangle tests: Moller-Trumbore (fast) and the watertight test of Woop, Benthin and
/// Wald (no ray slips through the shared edge of two triangles).
#pragma once

#include <cglib/rt/ray.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <utility>

namespace cglib {

/// A hit on one triangle: distance t along the ray and barycentric coordinates (u, v) with
/// the hit point (1-u-v) v0 + u v1 + v v2.
struct TriangleHit {
    float t = 0.0f;
    float u = 0.0f;
    float v = 0.0f;
};

/// Moller and Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", JGT 1997.
/// True if the ray hits the triangle (either side) at some t in [tmin, tmax]. Rays through
/// an edge or vertex shared by two triangles can miss both (rounding); a degenerate triangle
/// or a ray in the triangle's plane never hits; NaN anywhere never hits.
bool intersect_moller_trumbore(const Ray& ray, const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2,
                               float tmin, float tmax, TriangleHit* hit);

/// A ray prepared for the watertight test: the axis kz along which the direction is largest
/// in magnitude, kx and ky the other two (swapped to keep the winding), and the shear that
/// maps the direction to (0, 0, 1).
struct WatertightRay {
    glm::vec3 origin{0.0f};
    int kx = 0, ky = 1, kz = 2;
    float sx = 0.0f, sy = 0.0f, sz = 0.0f;

    WatertightRay() = default;
    /// Prepares `ray` (its direction must not be zero).
    explicit WatertightRay(const Ray& ray) : origin(ray.origin)
    {
        const glm::vec3 a = glm::abs(ray.direction);
        kz = a.x >= a.y ? (a.x >= a.z ? 0 : 2) : (a.y >= a.z ? 1 : 2);
        kx = kz == 2 ? 0 : kz + 1;
        ky = kx == 2 ? 0 : kx + 1;
        if (ray.direction[kz] < 0.0f)
            std::swap(kx, ky);
        sx = ray.direction[kx] / ray.direction[kz];
        sy = ray.direction[ky] / ray.direction[kz];
        sz = 1.0f / ray.direction[kz];
    }
};

/// Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection", JCGT 2013. True if the ray
/// hits the triangle (either side) at some t in [tmin, tmax]. Where the three edge functions
/// come out exactly 0 in float they are recomputed in double, as the paper does, so that a
/// ray through a shared edge or vertex hits at least one of the triangles that share it.
/// Degenerate triangles and NaN never hit.
bool intersect_watertight(const WatertightRay& ray, const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2,
                          float tmin, float tmax, TriangleHit* hit);

// -----------------------------------------------------------------------------------------
// Definitions (inline: they run in the innermost loop of every traversal)
// -----------------------------------------------------------------------------------------

inline bool intersect_moller_trumbore(const Ray& ray, const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2,
                                      float tmin, float tmax, TriangleHit* hit)
{
    const glm::vec3 e1 = v1 - v0;
    const glm::vec3 e2 = v2 - v0;
    const glm::vec3 p = glm::cross(ray.direction, e2);
    const float det = glm::dot(e1, p);
    if (!(det != 0.0f)) // also rejects NaN
        return false;
    const float inv_det = 1.0f / det;
    const glm::vec3 s = ray.origin - v0;
    const float u = glm::dot(s, p) * inv_det;
    if (!(u >= 0.0f && u <= 1.0f))
        return false;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(ray.direction, q) * inv_det;
    if (!(v >= 0.0f && u + v <= 1.0f))
        return false;
    const float t = glm::dot(e2, q) * inv_det;
    if (!(t >= tmin && t <= tmax))
        return false;
    *hit = {t, u, v};
    return true;
}

inline bool intersect_watertight(const WatertightRay& ray, const glm::vec3& v0, const glm::vec3& v1,
                                 const glm::vec3& v2, float tmin, float tmax, TriangleHit* hit)
{
    // Vertices relative to the origin, sheared so that the ray runs along +z.
    const glm::vec3 a = v0 - ray.origin;
    const glm::vec3 b = v1 - ray.origin;
    const glm::vec3 c = v2 - ray.origin;
    const float ax = a[ray.kx] - ray.sx * a[ray.kz];
    const float ay = a[ray.ky] - ray.sy * a[ray.kz];
    const float bx = b[ray.kx] - ray.sx * b[ray.kz];
    const float by = b[ray.ky] - ray.sy * b[ray.kz];
    const float cx = c[ray.kx] - ray.sx * c[ray.kz];
    const float cy = c[ray.ky] - ray.sy * c[ray.kz];

    // Scaled barycentrics: the 2D edge functions of the sheared triangle at the origin.
    float u = cx * by - cy * bx;
    float v = ax * cy - ay * cx;
    float w = bx * ay - by * ax;
    if (u == 0.0f || v == 0.0f || w == 0.0f) {
        // The ray passes (nearly) through an edge: decide the sign exactly enough in double.
        u = static_cast<float>(double(cx) * double(by) - double(cy) * double(bx));
        v = static_cast<float>(double(ax) * double(cy) - double(ay) * double(cx));
        w = static_cast<float>(double(bx) * double(ay) - double(by) * double(ax));
    }
    // Inside if all three agree in sign (either winding); NaN fails both.
    if (!((u >= 0.0f && v >= 0.0f && w >= 0.0f) || (u <= 0.0f && v <= 0.0f && w <= 0.0f)))
        return false;
    const float det = u + v + w;
    if (!(det != 0.0f))
        return false;
    const float az = ray.sz * a[ray.kz];
    const float bz = ray.sz * b[ray.kz];
    const float cz = ray.sz * c[ray.kz];
    const float inv_det = 1.0f / det;
    const float t = (u * az + v * bz + w * cz) * inv_det;
    if (!(t >= tmin && t <= tmax))
        return false;
    // u, v, w weigh v0, v1, v2.
    *hit = {t, v * inv_det, w * inv_det};
    return true;
}

} // namespace cglib
