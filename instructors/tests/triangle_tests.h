// What the ray-triangle tests share: a unit triangle, both tests on one ray, a ray aimed
// from one point at another.
#pragma once

#include <cglib/rt/ray.h>
#include <cglib/rt/triangle_intersection.h>

#include <glm/vec3.hpp>

namespace cglib_test {

inline const glm::vec3 v0(0.0f, 0.0f, 0.0f), v1(1.0f, 0.0f, 0.0f), v2(0.0f, 1.0f, 0.0f);

// Both tests on one ray: hit flags and results.
struct BothHits {
    bool mt = false, watertight = false;
    cglib::TriangleHit mt_hit, watertight_hit;
};

inline BothHits both(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    BothHits h;
    h.mt = cglib::intersect_moller_trumbore(ray, a, b, c, ray.tmin, ray.tmax, &h.mt_hit);
    h.watertight
        = cglib::intersect_watertight(cglib::WatertightRay(ray), a, b, c, ray.tmin, ray.tmax, &h.watertight_hit);
    return h;
}

inline Ray ray_to(glm::vec3 origin, glm::vec3 target)
{
    Ray ray;
    ray.origin = origin;
    ray.direction = target - origin;
    return ray;
}

} // namespace cglib_test
