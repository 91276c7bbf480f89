/// \file
/// `BvhTopology`: the shape of a built `BVH` as the ray inspector and the BVH explorer read
/// it (each node's parent and depth, the leaf of every triangle, the nodes level by level),
/// and what the explorer shows about one node: its split, surface area and the SAH cost of
/// its subtree.
#pragma once

#include <cglib/rt/bvh.h>

#include <vector>

namespace cglib {

/// Parents, depths and levels of a built tree (one walk over its nodes).
struct BvhTopology {
    std::vector<int> parent; ///< per node; -1 for the root
    std::vector<int> depth; ///< per node: edges from the root
    std::vector<int> leaf_of_position; ///< per entry of `triangle_indices`: the leaf that owns it
    std::vector<std::vector<int>> levels; ///< levels[d]: the nodes at depth d, in index order
    std::vector<int> post_order; ///< every node, children before their parent

    /// The topology of `bvh`, whose constructor has checked that its nodes form a tree.
    explicit BvhTopology(const BVH& bvh);
    BvhTopology() = default;

    /// True if `ancestor` is `node` or lies on the path from the root to `node`.
    bool is_ancestor_or_self(int ancestor, int node) const;
    /// The deepest depth of any node (0 for a tree of one node, -1 for no nodes).
    int max_depth() const { return static_cast<int>(levels.size()) - 1; }
};

/// How an inner node's triangles were divided between its children, as far as the tree
/// shows it: the tree keeps no split plane, so it is inferred from the children's triangle
/// centres (the centres of the triangles' boxes, by which the median builder sorts).
struct NodeSplit {
    bool inner = false; ///< false for a leaf (then nothing else is set)
    int axis = 0; ///< 0 x, 1 y, 2 z
    /// The plane between the two children: halfway between the largest centre on the one
    /// side and the smallest on the other along `axis`.
    float position = 0.0f;
    /// True if every centre of one child lies on or before `position` and every centre of
    /// the other on or after it (false when no axis separates them, e.g. equal centres).
    bool clean = false;
};

/// The split of `node` (see `NodeSplit`): of the axes along which the children's centres
/// do not overlap, the one with the widest gap relative to the node's extent; if none, the
/// axis along which the children's centre bounds lie farthest apart.
NodeSplit infer_split(const BVH& bvh, int node);

/// The SAH cost of the subtree of `node` for a ray that hits its box (traversal step 1,
/// triangle test 1): sum over its inner nodes n of SA(n) / SA(node), plus sum over its
/// leaves of SA(leaf) / SA(node) * triangles; for the root it equals `BvhStatistics::sah_cost`.
/// 0 if the node's box has no area.
double subtree_sah_cost(const BVH& bvh, int node);

} // namespace cglib
