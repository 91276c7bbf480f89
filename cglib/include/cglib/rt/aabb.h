/// \file
/// `AABB`: an axis-aligned bounding box that always has volume, and the ray-slab test.
#pragma once

#include <cglib/rt/ray.h>
#include <cglib/rt/test_counts.h>
#include <cglib/rt/traversal_hook.h>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <limits>

/// A ray prepared for many box tests: the reciprocal direction and, per axis, whether the
/// direction is negative (by its sign bit, so that -0 counts as negative and +0 as positive).
struct RaySlabs {
    glm::vec3 origin { 0.0f };
    glm::vec3 inv_direction { 0.0f };
    int negative[3] = { 0, 0, 0 };

    RaySlabs() = default;
    /// Precomputes the slab data of `ray`. A zero direction component gives an infinite
    /// reciprocal with the zero's sign, which `AABB::intersect` handles.
    explicit RaySlabs(const Ray& ray)
        : origin(ray.origin)
        , inv_direction(1.0f / ray.direction.x, 1.0f / ray.direction.y, 1.0f / ray.direction.z)
    {
        for (int a = 0; a < 3; ++a)
            negative[a] = std::signbit(ray.direction[a]) ? 1 : 0;
    }
};

/// An axis-aligned box [min, max]. The default box is empty (min = +inf, max = -inf) and
/// contains nothing; `extend` grows it.
///
/// Every `extend` by a point pads the point by an epsilon on every axis, as the sheet asks,
/// so that no box is flat, even for a single point or an axis-aligned triangle. The epsilon
/// is relative, `|x| * 2^-20 + FLT_MIN` (about 1e-6 |x|), because a fixed absolute epsilon
/// vanishes in the rounding at coordinates around 1e6 or 1e30 and would be far too large
/// for a scene measured in micrometres. Padding is monotone in x, so the box of many points
/// equals the padded exact bounds of those points.
struct AABB {
    glm::vec3 min { std::numeric_limits<float>::infinity() };
    glm::vec3 max { -std::numeric_limits<float>::infinity() };

    /// The padding of coordinate `x`: a little more than one part in a million of |x|,
    /// and at least the smallest normal float, so that x - pad < x < x + pad for every
    /// finite x (`extend` clamps the padded bounds to +-FLT_MAX, so a box stays finite).
    static float epsilon(float x) { return std::abs(x) * 0x1p-20f + std::numeric_limits<float>::min(); }

    /// True if the box holds no point (it was never extended).
    bool empty() const { return !(min.x <= max.x && min.y <= max.y && min.z <= max.z); }

    /// Grows the box to hold `p` padded by `epsilon` on every axis. `p` must be finite.
    void extend(const glm::vec3& p)
    {
        for (int a = 0; a < 3; ++a) {
            const float pad = epsilon(p[a]);
            // Comparisons rather than std::fmin: the same for non-NaN values, and inlined.
            const float lo
                = p[a] - pad > -std::numeric_limits<float>::max() ? p[a] - pad : -std::numeric_limits<float>::max();
            const float hi
                = p[a] + pad < std::numeric_limits<float>::max() ? p[a] + pad : std::numeric_limits<float>::max();
            min[a] = lo < min[a] ? lo : min[a];
            max[a] = hi > max[a] ? hi : max[a];
        }
    }

    /// Grows the box to hold `box` (no further padding: `box` is padded already).
    void extend(const AABB& box)
    {
        min = glm::min(min, box.min);
        max = glm::max(max, box.max);
    }

    /// The centre (min + max) / 2, computed so that it cannot overflow.
    glm::vec3 center() const { return 0.5f * min + 0.5f * max; }

    /// max - min per axis (negative for the empty box).
    glm::vec3 extent() const { return max - min; }

    /// The surface area, in double so that it is finite for every finite box; 0 for the
    /// empty box.
    double surface_area() const
    {
        if (empty())
            return 0.0;
        const double dx = double(max.x) - min.x, dy = double(max.y) - min.y, dz = double(max.z) - min.z;
        return 2.0 * (dx * dy + dy * dz + dz * dx);
    }

    /// True if `p` lies in the closed box.
    bool contains(const glm::vec3& p) const
    {
        return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y && p.z >= min.z && p.z <= max.z;
    }

    /// The slab test: true if the ray meets the closed box for some t in [tmin, tmax]; then
    /// `*t_entry` is the first such t (tmin if the origin is inside), rounded down a little.
    ///
    /// For a direction component of +0 or -0 the reciprocal is +inf or -inf; the products
    /// (slab - origin) * inf are then +-inf, or NaN when the origin lies exactly on the slab
    /// plane. The min/max below are written so that a NaN never wins, which keeps exactly
    /// the right answer: the ray runs inside that slab for all t (an origin on the plane is
    /// on the closed box's boundary).
    ///
    /// The test is conservative, so that float rounding never loses a hit: the far distance
    /// is enlarged by 1 + 2 gamma(3) (Ize, "Robust BVH Ray Traversal", JCGT 2013), and the
    /// entry distance is compared and returned as t - |t| 2^-20 (by a product, which keeps
    /// an infinite t infinite). The second margin is for
    /// the caller's comparison with a triangle's hit distance: a ray through a vertex on
    /// the box's face gets a t from the triangle test that may be a few ulps below the
    /// exactly rounded entry distance, and must not be culled for that.
    ///
    /// Counted as a box test of the calling thread (test_counts.h).
    bool intersect(const RaySlabs& ray, float tmin, float tmax, float* t_entry) const
    {
        ++cglib::thread_test_counts.box_tests;
        return intersect_uncounted(ray, tmin, tmax, t_entry);
    }

    /// The same test, not counted: for a loop over many boxes that adds its count at once,
    /// where an add at every box would be a large part of the loop's time.
    bool intersect_uncounted(const RaySlabs& ray, float tmin, float tmax, float* t_entry) const
    {
        float t_near = -std::numeric_limits<float>::infinity();
        float t_far = std::numeric_limits<float>::infinity();
        for (int a = 0; a < 3; ++a) {
            const float near_plane = ray.negative[a] ? max[a] : min[a];
            const float far_plane = ray.negative[a] ? min[a] : max[a];
            const float t0 = (near_plane - ray.origin[a]) * ray.inv_direction[a];
            const float t1 = (far_plane - ray.origin[a]) * ray.inv_direction[a];
            t_near = t0 > t_near ? t0 : t_near; // NaN compares false: t_near stays
            t_far = t1 < t_far ? t1 : t_far; // NaN compares false: t_far stays
        }
        // Scaling the minimum equals scaling each t1 (the factor is positive).
        t_far *= t_far > 0.0f ? robust_far_factor : 1.0f / robust_far_factor;
        t_far = t_far < tmax ? t_far : tmax;
        t_near *= t_near > 0.0f ? 1.0f - entry_margin : 1.0f + entry_margin; // keeps +-inf
        t_near = t_near > tmin ? t_near : tmin;
        *t_entry = t_near;
        return t_near <= t_far;
    }

    /// The slab test for a single ray (see the overload with `RaySlabs`). This is the call
    /// the sheet's traversal makes; the framework's ray inspector records it (see
    /// traversal_hook.h): without a record, that costs a thread-local load and a branch.
    bool intersect(const Ray& ray, float tmin, float tmax, float* t_entry) const
    {
        const bool hit = intersect(RaySlabs(ray), tmin, tmax, t_entry);
        if (cglib::detail::TraversalRecord* record = cglib::detail::thread_record; CGLIB_UNLIKELY(record))
            cglib::detail::record_box_test(*record, this, tmin, tmax, hit, *t_entry);
        return hit;
    }

    /// The relative margin by which `intersect` rounds the entry distance down.
    static constexpr float entry_margin = 0x1p-20f;
    /// 1 + 2 gamma(3), gamma(n) = n u / (1 - n u), u = 2^-24: the bound on the relative
    /// rounding error of a slab distance, doubled.
    static constexpr float robust_far_factor = 1.0f + 2.0f * (3.0f * 0x1p-24f) / (1.0f - 3.0f * 0x1p-24f);
};
