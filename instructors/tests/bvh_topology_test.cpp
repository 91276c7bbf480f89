// What the BVH explorer reads of a built tree: parents, depths, levels and leaves agree
// with the nodes; the inferred split of the sheet's median build is its axis and lies
// between the children; a subtree's SAH cost is the statistics' cost at the root.
#include "bvh_build.h"
#include "bvh_meshes.h"

#include <cglib/rt/bvh_statistics.h>
#include <cglib/rt/bvh_topology.h>

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

using namespace cglib_test;

TEST(BvhTopology, ParentsDepthsLevelsAndLeavesAgreeWithTheNodes)
{
    const BVH bvh = make_bvh(random_triangles(700, 4));
    const cglib::BvhTopology topology(bvh);
    ASSERT_EQ(topology.parent.size(), bvh.nodes.size());
    EXPECT_EQ(topology.parent[0], -1);
    EXPECT_EQ(topology.depth[0], 0);
    std::vector<int> position_in_post_order(bvh.nodes.size(), -1);
    for (size_t i = 0; i < topology.post_order.size(); ++i)
        position_in_post_order[size_t(topology.post_order[i])] = int(i);
    size_t in_levels = 0;
    for (size_t d = 0; d < topology.levels.size(); ++d)
        for (const int node : topology.levels[d]) {
            EXPECT_EQ(topology.depth[size_t(node)], int(d));
            ++in_levels;
        }
    EXPECT_EQ(in_levels, bvh.nodes.size());
    EXPECT_EQ(topology.max_depth(), cglib::bvh_statistics(bvh).depth);
    for (int i = 0; i < int(bvh.nodes.size()); ++i) {
        const BVH::Node& node = bvh.nodes[size_t(i)];
        ASSERT_GE(position_in_post_order[size_t(i)], 0) << "node " << i << " is not in post order";
        if (node.left < 0) {
            for (int k = node.triangle_idx; k < node.triangle_idx + node.num_triangles; ++k)
                EXPECT_EQ(topology.leaf_of_position[size_t(k)], i) << "entry " << k;
            continue;
        }
        for (const int child : { node.left, node.right }) {
            EXPECT_EQ(topology.parent[size_t(child)], i);
            EXPECT_EQ(topology.depth[size_t(child)], topology.depth[size_t(i)] + 1);
            EXPECT_LT(position_in_post_order[size_t(child)], position_in_post_order[size_t(i)])
                << "child " << child << " comes after its parent " << i;
            EXPECT_TRUE(topology.is_ancestor_or_self(i, child));
            EXPECT_FALSE(topology.is_ancestor_or_self(child, i));
        }
    }
}

// The median split orders by the centres along depth % 3 and halves: no centre of the
// first child lies after one of the second, so the split is clean along that axis (when
// the centres differ along it, as random triangles' do) and lies between the two.
TEST(BvhTopology, InferredSplitOfTheMedianBuildIsItsAxisBetweenTheChildren)
{
    const BVH bvh = make_bvh(random_triangles(900, 8));
    const cglib::BvhTopology topology(bvh);
    int inner = 0, on_the_axis = 0;
    for (int i = 0; i < int(bvh.nodes.size()); ++i) {
        const cglib::NodeSplit split = cglib::infer_split(bvh, i);
        const BVH::Node& node = bvh.nodes[size_t(i)];
        ASSERT_EQ(split.inner, node.left >= 0) << "node " << i;
        if (!split.inner)
            continue;
        ++inner;
        ASSERT_TRUE(split.clean) << "node " << i;
        on_the_axis += split.axis == topology.depth[size_t(i)] % 3;
        for (const auto& [child, first] : { std::pair { node.left, true }, std::pair { node.right, false } })
            for (int k = bvh.nodes[size_t(child)].triangle_idx;
                 k < bvh.nodes[size_t(child)].triangle_idx + bvh.nodes[size_t(child)].num_triangles; ++k) {
                const float c = bvh.triangle_center(bvh.triangle_indices[size_t(k)])[split.axis];
                if (first)
                    EXPECT_LE(c, split.position) << "node " << i << ", left child " << child;
                else
                    EXPECT_GE(c, split.position) << "node " << i << ", right child " << child;
            }
    }
    ASSERT_GT(inner, 50);
    // Another axis may separate the children too, and more widely; most often it is the
    // build's own.
    EXPECT_GT(on_the_axis, inner * 2 / 3) << on_the_axis << " of " << inner;
}

TEST(BvhTopology, SubtreeSahCostOfTheRootIsTheStatisticsCost)
{
    const BVH bvh = make_bvh(sphere(14, 28));
    const double cost = cglib::subtree_sah_cost(bvh, 0);
    EXPECT_NEAR(cost, cglib::bvh_statistics(bvh).sah_cost, 1e-9 * cost);
    // A leaf costs its triangle count; an inner node 1 plus its children's costs weighted
    // by their share of its area.
    for (int i = 0; i < int(bvh.nodes.size()); ++i) {
        const BVH::Node& node = bvh.nodes[size_t(i)];
        const double own = cglib::subtree_sah_cost(bvh, i);
        if (node.left < 0) {
            EXPECT_DOUBLE_EQ(own, node.num_triangles) << "leaf " << i;
            continue;
        }
        const double area = node.aabb.surface_area();
        const double expected = 1.0
            + bvh.nodes[size_t(node.left)].aabb.surface_area() / area * cglib::subtree_sah_cost(bvh, node.left)
            + bvh.nodes[size_t(node.right)].aabb.surface_area() / area * cglib::subtree_sah_cost(bvh, node.right);
        EXPECT_NEAR(own, expected, 1e-9 * expected) << "node " << i;
    }
}
