/// \file
/// The framework's queries of a built `BVH`: nearest hit by an iterative traversal with an
/// explicit stack (the fast counterpart of the sheet's `BVH::intersect_recursive`), with
/// counts of its work for the study of traversal orders, and any hit for shadow rays.
#pragma once

#include <cglib/rt/bvh.h>
#include <cglib/rt/ray.h>

namespace cglib {

class TraversalRecorder;

/// What one traversal did.
struct TraversalCounters {
    int nodes_visited = 0; ///< nodes taken from the stack
    int box_tests = 0; ///< ray-box tests
    int triangle_tests = 0; ///< ray-triangle tests
};

/// The order in which the traversal visits two children that the ray both hits.
enum class ChildOrder {
    NearerFirst, ///< the child with the smaller entry distance first (the sheet's rule)
    FartherFirst, ///< the other one first: only for comparing visit counts
};

/// The nearest hit in [ray.tmin, ray.tmax] with the BVH's intersector; false if none (then
/// `*isect` is unchanged). A ray with a non-finite or zero direction, a non-finite origin or
/// tmin > tmax hits nothing. Depth first, nearer child first; a pushed subtree is skipped
/// when its box begins behind the nearest hit found since.
bool intersect_nearest(const BVH& bvh, const Ray& ray, Intersection* isect);
/// `intersect_nearest` with a chosen child order, counting its work into `*counters`
/// (added to what is there).
bool intersect_nearest(const BVH& bvh, const Ray& ray, Intersection* isect, TraversalCounters* counters,
    ChildOrder order = ChildOrder::NearerFirst);
/// `intersect_nearest` that tells `recorder` (the ray inspector's, bvh_trace.h) every box
/// test and leaf test it makes, in order; the same nodes are visited as without it.
bool intersect_nearest(const BVH& bvh, const Ray& ray, Intersection* isect, TraversalRecorder& recorder,
    ChildOrder order = ChildOrder::NearerFirst);
/// True if anything is hit in [ray.tmin, ray.tmax] (any hit, for shadow rays).
bool intersect_any(const BVH& bvh, const Ray& ray);

} // namespace cglib
