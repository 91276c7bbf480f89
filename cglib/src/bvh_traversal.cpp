// BVH queries: the iterative nearest-hit traversal with an explicit stack, the any-hit
// query for shadow rays, and the dispatch to the sheet's recursive traversal.
#include "finite.h"

#include <cglib/rt/bvh.h>
#include <cglib/rt/triangle_intersection.h>

#include <cmath>
#include <utility>

namespace {

using cglib::is_finite;

// Rays that cannot hit anything: the tests below would only produce NaN for them.
bool is_valid(const Ray& ray)
{
    return is_finite(ray.origin) && is_finite(ray.direction) && ray.direction != glm::vec3(0.0f) &&
           !std::isnan(ray.tmin) && !std::isnan(ray.tmax) && ray.tmin <= ray.tmax;
}

struct LeafResult {
    bool hit;
    float t;
};

struct StackEntry {
    int node;
    float t_entry;
};

} // namespace

// Depth-first: at an inner node both children's boxes are tested; of two hit children the
// one first in `order` is visited next and the other pushed with its entry distance, which
// is compared with the nearest hit again when it is popped (it may have become farther).
// `test_leaf(leaf, t_max)` tests a leaf against [ray.tmin, t_max] and returns whether it
// hit and the new nearest distance (by value, so that t_best stays in a register).
template <class LeafTest>
bool BVH::traverse(const Ray& ray, const LeafTest& test_leaf, TraversalCounters* counters, ChildOrder order,
                   bool any_hit) const
{
    if (nodes.empty() || !is_valid(ray))
        return false;
    const RaySlabs slabs(ray);
    float t_best = ray.tmax;
    float t_entry = 0.0f;
    if (counters)
        ++counters->box_tests;
    if (!nodes[0].aabb.intersect(slabs, ray.tmin, t_best, &t_entry))
        return false;

    StackEntry stack[max_depth];
    int size = 0;
    int index = 0;
    bool found = false;
    const bool nearer_first = order == ChildOrder::NearerFirst;
    for (;;) {
        const Node& node = nodes[static_cast<size_t>(index)];
        if (counters)
            ++counters->nodes_visited;
        if (node.left < 0) {
            if (counters)
                counters->triangle_tests += node.num_triangles;
            const LeafResult result = test_leaf(node, t_best);
            if (result.hit) {
                t_best = result.t;
                found = true;
                if (any_hit)
                    return true;
            }
        } else {
            float t_left = 0.0f, t_right = 0.0f;
            const bool hit_left = nodes[static_cast<size_t>(node.left)].aabb.intersect(slabs, ray.tmin, t_best, &t_left);
            const bool hit_right =
                nodes[static_cast<size_t>(node.right)].aabb.intersect(slabs, ray.tmin, t_best, &t_right);
            if (counters)
                counters->box_tests += 2;
            if (hit_left && hit_right) {
                const bool left_first = (t_left <= t_right) == nearer_first;
                index = left_first ? node.left : node.right;
                stack[size++] = left_first ? StackEntry{node.right, t_right} : StackEntry{node.left, t_left};
                continue;
            }
            if (hit_left || hit_right) {
                index = hit_left ? node.left : node.right;
                continue;
            }
        }
        // Pop the next subtree whose box still begins before the nearest hit.
        for (;;) {
            if (size == 0)
                return found;
            const StackEntry entry = stack[--size];
            if (entry.t_entry <= t_best) {
                index = entry.node;
                break;
            }
        }
    }
}

bool BVH::intersect(const Ray& ray, Intersection* isect) const
{
    if (m_config.traversal == BvhTraversal::Recursive) {
        if (nodes.empty() || !is_valid(ray))
            return false;
        Intersection nearest;
        if (!intersect_recursive(ray, &nearest, 0))
            return false;
        *isect = nearest;
        return true;
    }
    return intersect(ray, isect, nullptr, ChildOrder::NearerFirst);
}

bool BVH::intersect(const Ray& ray, Intersection* isect, TraversalCounters* counters, ChildOrder order) const
{
    Intersection nearest;
    bool found = false;
    if (m_config.intersector == TriangleIntersector::Watertight) {
        const cglib::WatertightRay watertight(ray);
        found = traverse(
            ray,
            [&](const Node& leaf, float t_max) {
                cglib::TriangleHit hit;
                bool hit_any = false;
                for (int i = leaf.triangle_idx, end = leaf.triangle_idx + leaf.num_triangles; i < end; ++i) {
                    const LeafTriangle& tri = m_leaf_triangles[static_cast<size_t>(i)];
                    if (cglib::intersect_watertight(watertight, tri.v0, tri.v1, tri.v2, ray.tmin, t_max, &hit)) {
                        t_max = hit.t;
                        nearest = {hit.t, i, hit.u, hit.v};
                        hit_any = true;
                    }
                }
                return LeafResult{hit_any, t_max};
            },
            counters, order, false);
    } else {
        found = traverse(
            ray,
            [&](const Node& leaf, float t_max) {
                cglib::TriangleHit hit;
                bool hit_any = false;
                for (int i = leaf.triangle_idx, end = leaf.triangle_idx + leaf.num_triangles; i < end; ++i) {
                    const LeafTriangle& tri = m_leaf_triangles[static_cast<size_t>(i)];
                    if (cglib::intersect_moller_trumbore(ray, tri.v0, tri.v1, tri.v2, ray.tmin, t_max, &hit)) {
                        t_max = hit.t;
                        nearest = {hit.t, i, hit.u, hit.v};
                        hit_any = true;
                    }
                }
                return LeafResult{hit_any, t_max};
            },
            counters, order, false);
    }
    if (!found)
        return false;
    // The leaf loops record the position in triangle_indices; map it to the soup's number once.
    nearest.triangle = triangle_indices[static_cast<size_t>(nearest.triangle)];
    *isect = nearest;
    return true;
}

bool BVH::occluded(const Ray& ray) const
{
    if (m_config.intersector == TriangleIntersector::Watertight) {
        const cglib::WatertightRay watertight(ray);
        return traverse(
            ray,
            [&](const Node& leaf, float t_max) {
                cglib::TriangleHit hit;
                for (int i = leaf.triangle_idx, end = leaf.triangle_idx + leaf.num_triangles; i < end; ++i) {
                    const LeafTriangle& tri = m_leaf_triangles[static_cast<size_t>(i)];
                    if (cglib::intersect_watertight(watertight, tri.v0, tri.v1, tri.v2, ray.tmin, t_max, &hit))
                        return LeafResult{true, hit.t};
                }
                return LeafResult{false, t_max};
            },
            nullptr, ChildOrder::NearerFirst, true);
    }
    return traverse(
        ray,
        [&](const Node& leaf, float t_max) {
            cglib::TriangleHit hit;
            for (int i = leaf.triangle_idx, end = leaf.triangle_idx + leaf.num_triangles; i < end; ++i) {
                const LeafTriangle& tri = m_leaf_triangles[static_cast<size_t>(i)];
                if (cglib::intersect_moller_trumbore(ray, tri.v0, tri.v1, tri.v2, ray.tmin, t_max, &hit))
                    return LeafResult{true, hit.t};
            }
            return LeafResult{false, t_max};
        },
        nullptr, ChildOrder::NearerFirst, true);
}
