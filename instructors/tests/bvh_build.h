// Internal to the tests: BVHs built as the job layer builds them (a program that includes
// this links the job layer and an exercise library).
#pragma once

#include <cglib/jobs/bvh_job.h>
#include <cglib/rt/bvh.h>

#include <memory>

namespace cglib_test {

using cglib::TriangleIntersector;
using cglib::jobs::BvhConfig;

/// The BVH of `config` over a copy of `soup`.
inline BVH make_bvh(const TriangleSoup& soup, const BvhConfig& config = {})
{
    return BVH(std::make_shared<const TriangleSoup>(soup), cglib::jobs::bvh_builder(config), config.intersector);
}

/// The nearest hit by `config`'s traversal (the sheet's recursive one by default).
inline bool nearest_hit(const BVH& bvh, const BvhConfig& config, const Ray& ray, Intersection* isect)
{
    return cglib::jobs::bvh_queries(config).nearest(bvh, ray, isect);
}

/// The framework's queries: the iterative nearest-hit and any-hit traversals.
inline cglib::BvhQueries iterative_queries()
{
    BvhConfig config;
    config.traversal = "iterative";
    return cglib::jobs::bvh_queries(config);
}

} // namespace cglib_test
