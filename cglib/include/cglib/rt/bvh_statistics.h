/// \file
/// `cglib::bvh_statistics`: counts, shape and expected cost of a built `BVH`, as `cg --bvh`
/// prints them and the viewer shows them.
#pragma once

#include <cglib/rt/bvh.h>

#include <vector>

namespace cglib {

/// Counts that describe a built hierarchy.
struct BvhStatistics {
    int triangles = 0, nodes = 0, leaves = 0;
    int depth = 0; ///< edges from the root to the deepest leaf
    std::vector<int> leaf_size_histogram; ///< [n] = number of leaves with n triangles
    /// Expected cost of a random ray that hits the root box, traversal step 1, triangle
    /// test 1: sum over inner nodes of SA(node) / SA(root) plus sum over leaves of
    /// SA(leaf) / SA(root) * triangles(leaf).
    double sah_cost = 0.0;
    /// Bytes per triangle of what the tree holds: nodes, indices, the triangles' boxes and
    /// centres, and the leaves' copy of the vertices.
    double bytes_per_triangle = 0.0;
};

/// The statistics of `bvh` (a walk over its nodes).
BvhStatistics bvh_statistics(const BVH& bvh);

} // namespace cglib
