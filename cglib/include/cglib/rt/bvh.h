/// \file
/// `BVH`: the bounding volume hierarchy of exercise sheet 4, task 2, over a `TriangleSoup`.
///
/// The builders (the sheet's object median split in 04_bvh/exercise_04.cpp, the binned SAH
/// in cglib) fill two plain arrays, `nodes` and `triangle_indices`; every query reads only
/// those and the triangles' vertices.
#pragma once

#include <cglib/core/huge_pages.h>
#include <cglib/rt/aabb.h>
#include <cglib/rt/ray.h>
#include <cglib/rt/triangle_soup.h>

#include <glm/vec3.hpp>

#include <stdexcept>
#include <string>
#include <vector>

/// How the hierarchy is built.
enum class BvhBuilder {
    Median, ///< the sheet's object median split, axes X, Y, Z by depth
    SAH,    ///< binned surface area heuristic (16 bins per axis, all three axes)
};

/// Which ray-triangle test leaf nodes use.
enum class TriangleIntersector {
    MollerTrumbore, ///< Moller and Trumbore 1997: fast, may miss rays through shared edges
    Watertight,     ///< Woop, Benthin and Wald 2013: no ray slips between neighbours
};

/// Which traversal `BVH::intersect` runs.
enum class BvhTraversal {
    Iterative, ///< explicit stack, nearer child first (the framework's)
    Recursive, ///< the sheet's `intersect_recursive`
};

/// Options of a build, with their defaults.
struct BvhConfig {
    /// The builder; the default is the sheet's median split (SAH traces faster).
    BvhBuilder builder = BvhBuilder::Median;
    /// Leaf size limit of the SAH builder, 1 to 255. The median builder follows the sheet
    /// and always uses `BVH::MAX_TRIANGLES_IN_LEAF`, so with it this must stay at that value.
    int max_triangles_in_leaf = 8;
    /// The ray-triangle test of every query.
    TriangleIntersector intersector = TriangleIntersector::Watertight;
    /// The traversal `BVH::intersect(ray, isect)` runs; `occluded` is always iterative.
    BvhTraversal traversal = BvhTraversal::Iterative;
};

/// Counts that describe a built hierarchy.
struct BvhStatistics {
    int triangles = 0, nodes = 0, leaves = 0;
    int depth = 0;                        ///< edges from the root to the deepest leaf
    std::vector<int> leaf_size_histogram; ///< [n] = number of leaves with n triangles
    /// Expected cost of a random ray that hits the root box, traversal step 1, triangle
    /// test 1: sum over inner nodes of SA(node) / SA(root) plus sum over leaves of
    /// SA(leaf) / SA(root) * triangles(leaf).
    double sah_cost = 0.0;
    double build_seconds = 0.0;      ///< wall time of the constructor
    double bytes_per_triangle = 0.0; ///< nodes, indices and the traversal's triangle copy
};

/// What one traversal did, for the debug views and the study of traversal orders.
struct TraversalCounters {
    int nodes_visited = 0;  ///< nodes taken from the stack (or entered by recursion)
    int box_tests = 0;      ///< ray-box tests
    int triangle_tests = 0; ///< ray-triangle tests
};

/// The order in which the iterative traversal visits two children that the ray both hits.
enum class ChildOrder {
    NearerFirst,  ///< the child with the smaller entry distance first (the sheet's rule)
    FartherFirst, ///< the other one first: only for comparing visit counts
};

/// A bounding volume hierarchy over the triangles of a soup.
///
/// Thread safety: after construction every query is const and may run on many threads.
class BVH
{
public:
    /// The sheet's leaf size limit: a leaf holds 1 to 8 triangles.
    static constexpr int MAX_TRIANGLES_IN_LEAF = 8;
    /// No leaf is this many levels below the root (the traversal's stack holds this many
    /// entries). The median split needs at most 29 levels for 2^31 triangles; the SAH
    /// builder falls back to median splits below level 64.
    static constexpr int max_depth = 128;

    /// A node of the tree (40 bytes). It owns the `num_triangles` entries of
    /// `triangle_indices` starting at `triangle_idx`; an inner node owns exactly the entries
    /// of its two children. `aabb` is the smallest box holding the node's triangles, padded
    /// as `AABB::extend` pads (a triangle with a non-finite vertex adds nothing to it).
    /// A leaf has `left == right == -1`; an inner node has both indices into `nodes`.
    struct Node {
        AABB aabb;
        int left = -1;
        int right = -1;
        int triangle_idx = 0;
        int num_triangles = 0;
    };

    /// The nodes; `nodes[0]` is the root. Empty for a soup without triangles.
    std::vector<Node> nodes;
    /// Triangle numbers of the soup, reordered by the build so that every node's triangles
    /// are contiguous. A permutation of 0 .. triangles - 1.
    std::vector<int> triangle_indices;

    /// Builds the hierarchy over `soup`, which must outlive the BVH. Throws
    /// `std::invalid_argument` for an invalid `config` or more than 2^31 - 1 triangles, and
    /// `std::logic_error` naming the node if the build produced no valid tree (a child
    /// index out of range, one child only, a node reached twice, `max_depth` exceeded).
    /// Any vertex values are accepted; a triangle with a NaN or infinite vertex is kept in
    /// the tree (the index array stays a permutation) but has an empty box and is never hit.
    explicit BVH(const TriangleSoup& soup, const BvhConfig& config = {});

    /// Nearest hit in [ray.tmin, ray.tmax] with the configured traversal and intersector;
    /// false if none (then `*isect` is unchanged). A ray with a non-finite or zero
    /// direction, a non-finite origin or tmin > tmax hits nothing.
    bool intersect(const Ray& ray, Intersection* isect) const;
    /// `intersect` by the iterative traversal with a chosen child order, counting its work
    /// into `*counters` (added to what is there).
    bool intersect(const Ray& ray, Intersection* isect, TraversalCounters* counters,
                   ChildOrder order = ChildOrder::NearerFirst) const;
    /// True if anything is hit in [ray.tmin, ray.tmax] (any-hit, for shadow rays).
    bool occluded(const Ray& ray) const;
    /// The sheet's "AABB Intersection Count": the number of node boxes of the whole
    /// hierarchy that the ray intersects in [ray.tmin, ray.tmax], testing every node.
    int count_aabb_intersections(const Ray& ray) const;

    /// Counts, SAH cost, build time and memory of the built tree.
    const BvhStatistics& statistics() const { return m_statistics; }
    /// The configuration the tree was built with.
    const BvhConfig& config() const { return m_config; }
    /// The triangles the tree was built over.
    const TriangleSoup& soup() const { return *m_soup; }

    /// The padded box of triangle `triangle` (a soup index); empty if a vertex is not finite.
    /// Both accessors throw `std::out_of_range` for a number that is not a triangle's, so a
    /// wrong index in a student's build is reported instead of read out of bounds.
    const AABB& triangle_aabb(int triangle) const { return m_triangle_boxes[checked(triangle)]; }
    /// The centre of the triangle's box, by which the median split orders triangles; +inf on
    /// every axis for a triangle with a non-finite vertex, so that the order stays a strict
    /// weak ordering (NaN would break std::nth_element) and such triangles go last.
    const glm::vec3& triangle_center(int triangle) const
    {
        return m_triangle_centers[checked(triangle)];
    }
    /// The leaf part of the sheet's traversal: tests the leaf's triangles and keeps the
    /// nearest hit in [ray.tmin, min(ray.tmax, isect->t)] in `*isect`; true if it found one.
    bool intersect_leaf(const Node& leaf, const Ray& ray, Intersection* isect) const;

    // The sheet's functions; their bodies are in 04_bvh/exercise_04.cpp.

    /// Builds the subtree of `nodes[node_idx]`, whose `triangle_idx` and `num_triangles` are
    /// set: computes its box and, if it holds more than `MAX_TRIANGLES_IN_LEAF` triangles,
    /// splits it at the object median along axis `depth % 3` into two new children.
    void build_bvh(int node_idx, int depth);
    /// Reorders `triangle_indices[first_triangle_idx, + num_triangles)` so that the first
    /// part holds the triangles whose box centres come first along `split_axis` (0 = X);
    /// returns the size of the first part, num_triangles / 2.
    int reorder_triangles_median(int first_triangle_idx, int num_triangles, int split_axis);
    /// Looks in the subtree of `nodes[node_idx]` for a hit nearer than `isect->t` within
    /// [ray.tmin, ray.tmax]; on success stores it in `*isect` and returns true. Start with
    /// a default `Intersection` (t = infinity) at node 0.
    bool intersect_recursive(const Ray& ray, Intersection* isect, int node_idx) const;

private:
    /// The three vertices of a triangle, stored in `triangle_indices` order so that a leaf
    /// reads one contiguous block.
    struct LeafTriangle {
        glm::vec3 v0, v1, v2;
    };

    void prepare_triangles();
    void check_triangle_indices() const;
    // Inline and small, as it runs in the median split's comparisons: one unsigned
    // comparison (a negative number converts to a huge one) and a call to the out-of-line
    // throw.
    size_t checked(int triangle) const
    {
        if (static_cast<size_t>(triangle) >= m_triangle_centers.size())
            throw_not_a_triangle(triangle);
        return static_cast<size_t>(triangle);
    }
    [[noreturn]] void throw_not_a_triangle(int triangle) const;
    void build_sah(int node_idx, int depth);
    void compute_statistics();
    template <bool Counting, class LeafTest>
    bool traverse(const Ray& ray, const LeafTest& test_leaf, TraversalCounters* counters, ChildOrder order,
                  bool any_hit) const;
    template <class TriangleTest>
    bool nearest_hit(const Ray& ray, const TriangleTest& test, Intersection* nearest, TraversalCounters* counters,
                     ChildOrder order) const;
    template <class TriangleTest>
    bool any_hit(const Ray& ray, const TriangleTest& test) const;

    const TriangleSoup* m_soup;
    BvhConfig m_config;
    BvhStatistics m_statistics;
    // About 70 bytes per triangle that the build fills at once: on huge pages.
    template <class T>
    using BuildArray = std::vector<T, cglib::HugePageAllocator<T>>;
    BuildArray<AABB> m_triangle_boxes;
    BuildArray<glm::vec3> m_triangle_centers;
    BuildArray<LeafTriangle> m_leaf_triangles;
};
