/// \file
/// Ray-triangle tests: Moller-Trumbore (fast) and the watertight test of Woop, Benthin and
/// Wald (no ray slips through the shared edge of two triangles).
#pragma once

#include <cglib/rt/ray.h>
#include <cglib/rt/test_counts.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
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
/// in magnitude, kx and ky the other two (swapped to keep the winding), and the shear
/// (x, y) -= (sx, sy) * z, in those axes, that maps the direction onto the kz axis. The
/// direction itself is kept for the distance t, which the test computes from the unsheared
/// ray.
struct WatertightRay {
    glm::vec3 origin { 0.0f };
    glm::vec3 direction { 0.0f, 0.0f, -1.0f };
    int kx = 0, ky = 1, kz = 2;
    float sx = 0.0f, sy = 0.0f;

    WatertightRay() = default;
    /// Prepares `ray` (its direction must not be zero).
    explicit WatertightRay(const Ray& ray)
        : origin(ray.origin)
        , direction(ray.direction)
    {
        const glm::vec3 a = glm::abs(ray.direction);
        kz = a.x >= a.y ? (a.x >= a.z ? 0 : 2) : (a.y >= a.z ? 1 : 2);
        kx = kz == 2 ? 0 : kz + 1;
        ky = kx == 2 ? 0 : kx + 1;
        if (ray.direction[kz] < 0.0f)
            std::swap(kx, ky);
        sx = ray.direction[kx] / ray.direction[kz];
        sy = ray.direction[ky] / ray.direction[kz];
    }
};

/// Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection", JCGT 2013. True if the ray
/// hits the triangle (either side) at some t in [tmin, tmax]. Where one of the three edge
/// functions comes out exactly 0 (or NaN, from overflow) in float, they are recomputed in
/// double, as the paper does, so that a ray through a shared edge or vertex hits at least
/// one of the triangles that share it, also where products of coordinates overflow or
/// underflow float (tested at 1e30 and 1e-30). Degenerate triangles and NaN never hit.
///
/// Unlike the paper, t and (u, v) of a hit are computed in double from the triangle's plane:
/// t is within an ulp of the ray's parameter at the plane, even on 1000:1 slivers at
/// angles down to about 1e-6 between ray and plane (beyond, it degrades to 1e-6 relative at
/// 1e-7), and (u, v) are the barycentrics of origin + t direction, to about 1e-7 at angles
/// above 1e-4 on such slivers. A ray that the edge test lets through although it passes just
/// outside the triangle (by the rounding of its coordinates, more on a thin triangle seen
/// edge-on) gets them clamped to the triangle: u, v >= 0 and u + v <= 1 (to rounding).
///
/// A ray whose origin lies exactly on the triangle's plane hits it at t = 0 if tmin is 0; a
/// hit point computed in float lies off the plane by its rounding, so a ray leaving it with
/// tmin = 0 hits its own triangle again at a tiny t about half of the time. Rays that leave a
/// surface need a tmin > 0 or an offset origin.
bool intersect_watertight(const WatertightRay& ray, const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2,
    float tmin, float tmax, TriangleHit* hit);

// -----------------------------------------------------------------------------------------
// Definitions (inline: they run in the innermost loop of every traversal)
// -----------------------------------------------------------------------------------------

inline bool intersect_moller_trumbore(const Ray& ray, const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2,
    float tmin, float tmax, TriangleHit* hit)
{
    ++thread_test_counts.triangle_tests;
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
    *hit = { t, u, v };
    return true;
}

namespace detail {

// True if the ray is inside by the edge functions u, v, w: all of one sign (either
// winding), and not all 0 (a ray in the triangle's plane, or a degenerate triangle). NaN
// fails.
template <class T> bool edge_functions_inside(T u, T v, T w)
{
    return ((u >= 0 && v >= 0 && w >= 0) || (u <= 0 && v <= 0 && w <= 0)) && u + v + w != 0;
}

} // namespace detail

inline bool intersect_watertight(const WatertightRay& ray, const glm::vec3& v0, const glm::vec3& v1,
    const glm::vec3& v2, float tmin, float tmax, TriangleHit* hit)
{
    ++thread_test_counts.triangle_tests;
    // Vertices relative to the origin, sheared so that the ray runs along +z. Their depths
    // along z are not needed beyond the shear: t comes from the unsheared triangle below.
    // Components by index through value_ptr, since glm's operator[] is a switch, which
    // compiles to branches.
    const float* o = glm::value_ptr(ray.origin);
    const float *p0 = glm::value_ptr(v0), *p1 = glm::value_ptr(v1), *p2 = glm::value_ptr(v2);
    const int kx = ray.kx, ky = ray.ky, kz = ray.kz;
    const float az = p0[kz] - o[kz], bz = p1[kz] - o[kz], cz = p2[kz] - o[kz];
    const float ax = (p0[kx] - o[kx]) - ray.sx * az;
    const float ay = (p0[ky] - o[ky]) - ray.sy * az;
    const float bx = (p1[kx] - o[kx]) - ray.sx * bz;
    const float by = (p1[ky] - o[ky]) - ray.sy * bz;
    const float cx = (p2[kx] - o[kx]) - ray.sx * cz;
    const float cy = (p2[ky] - o[ky]) - ray.sy * cz;

    // Scaled barycentrics: the 2D edge functions of the sheared triangle at the origin. One
    // that comes out 0 may have lost its sign to rounding, so then all three are recomputed
    // in double, where the products of floats are exact and the sign of their difference is
    // right (as the paper does). Also where one is NaN: inf - inf where products overflowed,
    // for coordinates beyond about 1e19 from the origin, which would be a miss on every
    // triangle around the ray. The decision stays in double, so that products below float
    // range (coordinates below about 1e-23) do not turn into zeros.
    const float u = cx * by - cy * bx;
    const float v = ax * cy - ay * cx;
    const float w = bx * ay - by * ax;
    const bool inside = std::abs(u) > 0.0f && std::abs(v) > 0.0f && std::abs(w) > 0.0f
        ? detail::edge_functions_inside(u, v, w)
        : detail::edge_functions_inside(double(cx) * double(by) - double(cy) * double(bx),
            double(ax) * double(cy) - double(ay) * double(cx), double(bx) * double(ay) - double(by) * double(ax));
    if (!inside)
        return false;

    // The paper takes t from the sheared depths weighed by the edge functions,
    // t = (u az + v bz + w cz) / (u + v + w) with az, bz, cz scaled by 1 / direction[kz].
    // On a long thin triangle the edge functions are small differences of large products,
    // and the sheared coordinates carry the rounding of the shear, an ulp of the vertices'
    // distance from the origin; at a grazing angle the triangle seen along the ray is
    // thinner still. So t and the barycentrics could be off by far more than float rounding:
    // 1.4e-2 relative in t, and 0.98 in u or v, on 1000:1 slivers up to 20 units away at
    // angles down to 1e-4. The edge test above stays, since it is what makes the test
    // watertight; for a hit, t and (u, v) are computed anew in double from the unsheared
    // triangle and ray. Float differences are exact in double (rounded once if more than
    // 2^29 apart in magnitude) and their products exact or rounded once, so each component
    // of n = (v1 - v0) x (v2 - v0) is right to about 2^-53 |v1 - v0| |v2 - v0|, 1e-13 of |n|
    // on a 1000:1 sliver, and t = n.(v0 - o) / n.d is float-accurate down to angles of about
    // 1e-6 between ray and plane.
    const glm::dvec3 origin(ray.origin), direction(ray.direction);
    const glm::dvec3 d0(v0);
    const glm::dvec3 e1 = glm::dvec3(v1) - d0, e2 = glm::dvec3(v2) - d0;
    const glm::dvec3 n = glm::cross(e1, e2);
    const glm::dvec3 to_v0 = d0 - origin;
    const double t = glm::dot(n, to_v0) / glm::dot(n, direction);
    // Compared in double, before rounding (which keeps it in the interval): also rejects NaN
    // (n.d = 0 with n = 0) and a t beyond float range, whose conversion would be undefined.
    if (!(t >= tmin && t <= tmax && t <= std::numeric_limits<float>::max()))
        return false;
    // Barycentrics of the hit point q = u e1 + v e2 (relative to v0), solved in the plane of
    // the two axes other than n's largest, the projection that keeps most of the area.
    const glm::dvec3 q = t * direction - to_v0;
    const glm::dvec3 m = glm::abs(n);
    const bool x_largest = m.x >= m.y && m.x >= m.z, y_largest = !x_largest && m.y >= m.z;
    // (i, j) = (y, z), (z, x) or (x, y): cyclic, so that n's largest component is
    // e1_i e2_j - e1_j e2_i.
    const auto pick = [&](const glm::dvec3& p, bool second) {
        return x_largest ? (second ? p.z : p.y) : y_largest ? (second ? p.x : p.z) : (second ? p.y : p.x);
    };
    const double qi = pick(q, false), qj = pick(q, true);
    const double e1i = pick(e1, false), e1j = pick(e1, true), e2i = pick(e2, false), e2j = pick(e2, true);
    const double inv_area = 1.0 / (x_largest ? n.x : y_largest ? n.y : n.z);
    // The edge test lets through rays that pass the triangle by less than its rounding: an
    // ulp of the distance to the origin, more on a thin triangle seen edge-on. Their hit
    // point is clamped to the triangle, so that shading never extrapolates.
    double bu = std::max((qi * e2j - qj * e2i) * inv_area, 0.0);
    double bv = std::max((e1i * qj - e1j * qi) * inv_area, 0.0);
    if (bu + bv > 1.0) {
        const double sum = bu + bv;
        bu /= sum;
        bv /= sum;
    }
    *hit = { static_cast<float>(t), static_cast<float>(bu), static_cast<float>(bv) };
    return true;
}

} // namespace cglib
