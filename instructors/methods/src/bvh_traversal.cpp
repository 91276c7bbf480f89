// The framework's BVH queries (see bvh_traversal.h): the iterative nearest-hit traversal
// with an explicit stack and the any-hit query for shadow rays.
#include <cglib/methods/bvh_traversal.h>
#include <cglib/rt/bvh_trace.h>
#include <cglib/rt/triangle_intersection.h>

#include <cmath>
#include <utility>

namespace cglib {

namespace {

using Node = BVH::Node;
using LeafTriangle = BVH::LeafTriangle;

struct LeafResult {
    bool hit;
    float t;
};

struct StackEntry {
    int node;
    float t_entry;
};

// Depth-first: at an inner node both children's boxes are tested; of two hit children the
// one first in `order` is visited next and the other pushed with its entry distance, which
// is compared with the nearest hit again when it is popped (it may have become farther).
// `test_leaf(leaf, t_max)` tests a leaf against [ray.tmin, t_max] and returns whether it
// hit and the new nearest distance (by value, so that t_best stays in a register).
// `Counting` is a template parameter so that the queries without counters carry no
// counting code in their innermost loop; `Recording` likewise for the ray inspector's
// recorder, which is told every box test (its leaf tests are told by `test_leaf`).
template <bool Counting, bool Recording, class LeafTest>
bool traverse(const BVH& bvh, const Ray& ray, const LeafTest& test_leaf, TraversalCounters* counters, ChildOrder order,
    bool any_hit, TraversalRecorder* recorder = nullptr)
{
    const std::vector<Node>& nodes = bvh.nodes;
    if (nodes.empty() || !is_valid_query(ray))
        return false;
    const RaySlabs slabs(ray);
    float t_best = ray.tmax;
    float t_entry = 0.0f;
    if (Counting)
        ++counters->box_tests;
    const bool hit_root = nodes[0].aabb.intersect(slabs, ray.tmin, t_best, &t_entry);
    if (Recording)
        recorder->box_test(nodes[0].aabb, ray.tmin, t_best, hit_root, t_entry);
    if (!hit_root)
        return false;

    StackEntry stack[BVH::max_depth];
    int size = 0;
    int index = 0;
    bool found = false;
    const bool nearer_first = order == ChildOrder::NearerFirst;
    for (;;) {
        const Node& node = nodes[static_cast<size_t>(index)];
        if (Counting)
            ++counters->nodes_visited;
        if (node.left < 0) {
            if (Counting)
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
            const bool hit_left
                = nodes[static_cast<size_t>(node.left)].aabb.intersect(slabs, ray.tmin, t_best, &t_left);
            const bool hit_right
                = nodes[static_cast<size_t>(node.right)].aabb.intersect(slabs, ray.tmin, t_best, &t_right);
            if (Counting)
                counters->box_tests += 2;
            if (Recording) {
                recorder->box_test(nodes[static_cast<size_t>(node.left)].aabb, ray.tmin, t_best, hit_left, t_left);
                recorder->box_test(nodes[static_cast<size_t>(node.right)].aabb, ray.tmin, t_best, hit_right, t_right);
            }
            // Branches, not selects, choose the next node: the processor then predicts the
            // choice and starts loading that node while the box tests are still being
            // decided. Written with `a ? b : c`, which the compiler turned into conditional
            // moves, every step waited for its box tests before the next load began, and
            // this traversal was a third slower than the sheet's recursive one (the same
            // nodes visited, 32 per primary ray of the hall).
            if (hit_left) {
                if (!hit_right) {
                    index = node.left;
                } else if ((t_left <= t_right) == nearer_first) {
                    stack[size++] = { node.right, t_right };
                    index = node.left;
                } else {
                    stack[size++] = { node.left, t_left };
                    index = node.right;
                }
                continue;
            }
            if (hit_right) {
                index = node.right;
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

// The two ray-triangle tests behind one call shape, so that each leaf loop below is written
// once for both.
struct WatertightTest {
    WatertightRay ray;
    float tmin;
    bool operator()(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2, float t_max, TriangleHit* hit) const
    {
        return intersect_watertight(ray, v0, v1, v2, tmin, t_max, hit);
    }
};

struct MollerTrumboreTest {
    const Ray& ray;
    bool operator()(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2, float t_max, TriangleHit* hit) const
    {
        return intersect_moller_trumbore(ray, v0, v1, v2, ray.tmin, t_max, hit);
    }
};

template <class TriangleTest>
bool nearest_hit(const BVH& bvh, const Ray& ray, const TriangleTest& test, Intersection* nearest,
    TraversalCounters* counters, ChildOrder order, TraversalRecorder* recorder = nullptr)
{
    const std::vector<LeafTriangle>& triangles = bvh.leaf_triangles();
    // The leaf loop records the position in triangle_indices; it is mapped to the soup's
    // number once, at the end.
    const auto test_leaf = [&](const Node& leaf, float t_max) {
        TriangleHit hit;
        bool hit_any = false;
        for (int i = leaf.triangle_idx, end = leaf.triangle_idx + leaf.num_triangles; i < end; ++i) {
            const LeafTriangle& tri = triangles[static_cast<size_t>(i)];
            if (test(tri.v0, tri.v1, tri.v2, t_max, &hit)) {
                t_max = hit.t;
                *nearest = { hit.t, i, hit.u, hit.v };
                hit_any = true;
            }
        }
        return LeafResult { hit_any, t_max };
    };
    // The recorder is told each leaf's result with the triangle as the soup numbers it.
    const auto recorded_leaf = [&](const Node& leaf, float t_max) {
        const LeafResult result = test_leaf(leaf, t_max);
        Intersection best = *nearest;
        if (best.triangle >= 0)
            best.triangle = bvh.triangle_indices[static_cast<size_t>(best.triangle)];
        recorder->leaf_test(leaf, result.hit, best);
        return result;
    };
    const bool found = recorder ? traverse<false, true>(bvh, ray, recorded_leaf, nullptr, order, false, recorder)
        : counters              ? traverse<true, false>(bvh, ray, test_leaf, counters, order, false)
                                : traverse<false, false>(bvh, ray, test_leaf, nullptr, order, false);
    if (found)
        nearest->triangle = bvh.triangle_indices[static_cast<size_t>(nearest->triangle)];
    return found;
}

template <class TriangleTest> bool any_hit(const BVH& bvh, const Ray& ray, const TriangleTest& test)
{
    const std::vector<LeafTriangle>& triangles = bvh.leaf_triangles();
    const auto test_leaf = [&](const Node& leaf, float t_max) {
        TriangleHit hit;
        for (int i = leaf.triangle_idx, end = leaf.triangle_idx + leaf.num_triangles; i < end; ++i) {
            const LeafTriangle& tri = triangles[static_cast<size_t>(i)];
            if (test(tri.v0, tri.v1, tri.v2, t_max, &hit))
                return LeafResult { true, hit.t };
        }
        return LeafResult { false, t_max };
    };
    return traverse<false, false>(bvh, ray, test_leaf, nullptr, ChildOrder::NearerFirst, true);
}

} // namespace

bool intersect_nearest(const BVH& bvh, const Ray& ray, Intersection* isect)
{
    return intersect_nearest(bvh, ray, isect, nullptr, ChildOrder::NearerFirst);
}

bool intersect_nearest(
    const BVH& bvh, const Ray& ray, Intersection* isect, TraversalCounters* counters, ChildOrder order)
{
    Intersection nearest;
    const bool found = bvh.intersector() == TriangleIntersector::Watertight
        ? nearest_hit(bvh, ray, WatertightTest { WatertightRay(ray), ray.tmin }, &nearest, counters, order)
        : nearest_hit(bvh, ray, MollerTrumboreTest { ray }, &nearest, counters, order);
    if (found)
        *isect = nearest;
    return found;
}

bool intersect_nearest(
    const BVH& bvh, const Ray& ray, Intersection* isect, TraversalRecorder& recorder, ChildOrder order)
{
    Intersection nearest;
    const bool found = bvh.intersector() == TriangleIntersector::Watertight
        ? nearest_hit(bvh, ray, WatertightTest { WatertightRay(ray), ray.tmin }, &nearest, nullptr, order, &recorder)
        : nearest_hit(bvh, ray, MollerTrumboreTest { ray }, &nearest, nullptr, order, &recorder);
    if (found)
        *isect = nearest;
    return found;
}

bool intersect_any(const BVH& bvh, const Ray& ray)
{
    return bvh.intersector() == TriangleIntersector::Watertight
        ? any_hit(bvh, ray, WatertightTest { WatertightRay(ray), ray.tmin })
        : any_hit(bvh, ray, MollerTrumboreTest { ray });
}

} // namespace cglib
