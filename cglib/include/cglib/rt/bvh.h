/// \file
/// `BVH`: the bounding volume hierarchy of exercise sheet 4, task 2, over a `TriangleSoup`.
///
/// The tree is plain data: two arrays, `nodes` and `triangle_indices`, that a builder fills
/// and every query reads. Builders and queries stand beside it:
///  - builders: the sheet's object median split `BVH::build_bvh` (task 2a, in the students'
///    04_bvh/exercise_04.cpp), and any other builder of the registry (jobs/methods.h);
///  - queries: the sheet's `BVH::intersect_recursive` (task 2b), and any other traversal of
///    the registry;
///  - counts and costs of a built tree: bvh_statistics.h.
#pragma once

#include <cglib/rt/aabb.h>
#include <cglib/rt/ray.h>
#include <cglib/rt/triangle_soup.h>

#include <glm/vec3.hpp>

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace cglib {

/// Which ray-triangle test a BVH's leaves use (triangle_intersection.h).
enum class TriangleIntersector {
    MollerTrumbore, ///< Moller and Trumbore 1997: fast, may miss rays through shared edges
    Watertight, ///< Woop, Benthin and Wald 2013: no ray slips between neighbours
};

} // namespace cglib

/// A bounding volume hierarchy over the triangles of a soup, which it shares.
///
/// Thread safety: after construction every query is const and may run on many threads.
class BVH
{
public:
    /// The sheet's leaf size limit: a leaf holds 1 to 8 triangles.
    static constexpr int MAX_TRIANGLES_IN_LEAF = 8;
    /// No leaf is this many levels below the root (a traversal with a stack of this many
    /// entries reaches every leaf). The median split needs at most 31 levels for 2^31
    /// triangles.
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

    /// Fills the tree. It is handed a BVH whose `nodes` hold only the root (all triangles,
    /// an empty box) and whose `triangle_indices` are 0 .. n - 1, and leaves a finished
    /// tree, e.g. the sheet's `[](BVH& b) { b.build_bvh(0, 0); }`.
    using Builder = std::function<void(BVH&)>;

    /// Builds the hierarchy over `soup` with `build` (not called for a soup without
    /// triangles). Leaves test their triangles with `intersector`.
    ///
    /// Throws `std::invalid_argument` for a null soup or more than 2^31 - 1 triangles, and
    /// `std::logic_error` naming the node or entry if the build left no valid tree:
    /// `triangle_indices` not a permutation, a child index out of range, one child only, a
    /// node reached twice or never, a triangle range outside `triangle_indices`, or a leaf
    /// deeper than `max_depth`. Exceptions of `build` itself propagate.
    ///
    /// Any vertex values are accepted; a triangle with a NaN or infinite vertex is kept in
    /// the tree (the index array stays a permutation) but has an empty box and is never hit.
    BVH(std::shared_ptr<const TriangleSoup> soup, const Builder& build,
        cglib::TriangleIntersector intersector = cglib::TriangleIntersector::Watertight);

    /// The triangles the tree was built over.
    const TriangleSoup& soup() const { return *m_soup; }
    const std::shared_ptr<const TriangleSoup>& shared_soup() const { return m_soup; }
    /// The ray-triangle test of the leaves.
    cglib::TriangleIntersector intersector() const { return m_intersector; }

    // ---- What builders and traversals read ----------------------------------------------

    /// The padded box of triangle `triangle` (a soup index); empty if a vertex is not finite.
    /// Both accessors throw `std::out_of_range` for a number that is not a triangle's, so a
    /// wrong index in a student's build is reported instead of read out of bounds.
    const AABB& triangle_aabb(int triangle) const { return m_triangle_boxes[checked(triangle)]; }
    /// The centre of the triangle's box, by which the median split orders triangles; +inf on
    /// every axis for a triangle with a non-finite vertex, so that the order stays a strict
    /// weak ordering (NaN would break std::nth_element) and such triangles go last.
    const glm::vec3& triangle_center(int triangle) const { return m_triangle_centers[checked(triangle)]; }

    /// The leaf part of the sheet's traversal: tests the leaf's triangles and keeps the
    /// nearest hit in [ray.tmin, min(ray.tmax, isect->t)] in `*isect`; true if it found one.
    bool intersect_leaf(const Node& leaf, const Ray& ray, Intersection* isect) const;

    /// The three vertices of a triangle.
    struct LeafTriangle {
        glm::vec3 v0, v1, v2;
    };
    /// The vertices of triangle `triangle_indices[i]` at index i, made once the tree is
    /// built: a leaf's triangles lie side by side, so a leaf test reads one block of memory
    /// instead of gathering vertices from all over the soup.
    const std::vector<LeafTriangle>& leaf_triangles() const { return m_leaf_triangles; }

    // ---- The sheet's task 2 (bodies in 04_bvh/exercise_04.cpp) ----------------------------

    /// Task 2a. Builds the subtree of `nodes[node_idx]`, whose `triangle_idx` and
    /// `num_triangles` are set: computes its box and, if it holds more than
    /// `MAX_TRIANGLES_IN_LEAF` triangles, splits it at the object median along axis
    /// `depth % 3` into two new children.
    void build_bvh(int node_idx, int depth);
    /// Task 2a. Reorders `triangle_indices[first_triangle_idx, + num_triangles)` so that the
    /// first part holds the triangles whose box centres come first along `split_axis`
    /// (0 = X); returns the size of the first part, num_triangles / 2.
    int reorder_triangles_median(int first_triangle_idx, int num_triangles, int split_axis);
    /// Task 2b. Looks in the subtree of `nodes[node_idx]` for a hit nearer than `isect->t`
    /// within [ray.tmin, ray.tmax]; on success stores it in `*isect` and returns true. Start
    /// with a default `Intersection` (t = infinity) at node 0.
    bool intersect_recursive(const Ray& ray, Intersection* isect, int node_idx) const;

private:
    void prepare_triangles();
    void check_tree() const;
    // Inline and small, as it runs in the median split's comparisons: one unsigned
    // comparison (a negative number converts to a huge one) and a call to the out-of-line
    // throw.
    std::size_t checked(int triangle) const
    {
        if (static_cast<std::size_t>(triangle) >= m_triangle_centers.size())
            throw_not_a_triangle(triangle);
        return static_cast<std::size_t>(triangle);
    }
    [[noreturn]] void throw_not_a_triangle(int triangle) const;

    std::shared_ptr<const TriangleSoup> m_soup;
    cglib::TriangleIntersector m_intersector;
    std::vector<AABB> m_triangle_boxes;
    std::vector<glm::vec3> m_triangle_centers;
    std::vector<LeafTriangle> m_leaf_triangles;
};
