/// \file
/// The nearest hit by testing every triangle, without a hierarchy: the reference that every
/// BVH query is compared with (the sheet's tests, the framework's).
#pragma once

#include <cglib/rt/bvh.h>
#include <cglib/rt/ray.h>
#include <cglib/rt/triangle_intersection.h>
#include <cglib/rt/triangle_soup.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace cglib {

/// The nearest hit over all triangles of `soup` (or those listed in `triangles`) with the
/// same ray-triangle test the BVH's leaves use, in [ray.tmin, min(ray.tmax, t_limit)]; of
/// hits at the same t, the first triangle's. False if none (then `*isect` is unchanged).
inline bool brute_force(const TriangleSoup& soup, const Ray& ray, TriangleIntersector intersector, Intersection* isect,
    float t_limit = std::numeric_limits<float>::infinity(), const std::vector<int>* triangles = nullptr)
{
    const WatertightRay watertight(ray);
    bool found = false;
    float t_max = std::fmin(ray.tmax, t_limit);
    const std::size_t count = triangles ? triangles->size() : soup.num_triangles();
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t t = triangles ? std::size_t((*triangles)[k]) : k;
        const glm::vec3* v = &soup.vertices[3 * t];
        TriangleHit hit;
        const bool hits = intersector == TriangleIntersector::Watertight
            ? intersect_watertight(watertight, v[0], v[1], v[2], ray.tmin, t_max, &hit)
            : intersect_moller_trumbore(ray, v[0], v[1], v[2], ray.tmin, t_max, &hit);
        if (hits && (!found || hit.t < t_max)) {
            found = true;
            t_max = hit.t;
            *isect = { hit.t, static_cast<int>(t), hit.u, hit.v };
        }
    }
    return found;
}

} // namespace cglib
