// Instructors only: cglib::bvh_statistics, the counts and the SAH cost of a built tree, on
// the SAH builder's trees of every mesh of the build tests and the reference's stored median
// trees, against a walk over the nodes written here.
#include "sheet_support.h"

#include <cglib/methods/bvh_sah_builder.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/bvh_statistics.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

using namespace sheet;

TEST(BvhStatistics, CountsDescribeTheTree)
{
    std::vector<std::pair<std::string, std::shared_ptr<const BVH>>> bvhs;
    for (const NamedMesh& mesh : build_meshes())
        for (int leaf : { 1, 4, 8 })
            bvhs.emplace_back(mesh.name + ", SAH leaves <= " + std::to_string(leaf),
                std::make_shared<const BVH>(mesh.soup, cglib::sah_builder(leaf)));
    for (const NamedMesh& mesh : data_meshes())
        bvhs.emplace_back(mesh.name + ", the reference's median tree", stored_bvh(mesh));
    for (const auto& [name, bvh] : bvhs) {
        const cglib::BvhStatistics s = cglib::bvh_statistics(*bvh);
        const std::vector<int> depth = node_depths(*bvh);
        int leaves = 0, max_depth = 0;
        double cost = 0.0;
        std::vector<int> histogram(s.leaf_size_histogram.size(), 0);
        const double root_area = bvh->nodes.empty() ? 0.0 : bvh->nodes[0].aabb.surface_area();
        for (size_t n = 0; n < bvh->nodes.size(); ++n) {
            const BVH::Node& node = bvh->nodes[n];
            max_depth = std::max(max_depth, depth[n]);
            const double ratio = root_area > 0.0 ? node.aabb.surface_area() / root_area : 0.0;
            if (node.left < 0) {
                ++leaves;
                ASSERT_LT(size_t(node.num_triangles), histogram.size()) << name;
                ++histogram[size_t(node.num_triangles)];
                cost += ratio * node.num_triangles;
            } else {
                cost += ratio;
            }
        }
        EXPECT_EQ(s.triangles, int(bvh->soup().num_triangles())) << name;
        EXPECT_EQ(s.nodes, int(bvh->nodes.size())) << name;
        EXPECT_EQ(s.leaves, leaves) << name;
        EXPECT_EQ(s.depth, max_depth) << name;
        EXPECT_EQ(s.leaf_size_histogram, histogram) << name;
        EXPECT_NEAR(s.sah_cost, cost, 1e-9 * std::max(1.0, cost)) << name;
        if (s.triangles > 0) {
            EXPECT_GT(s.bytes_per_triangle, 36.0) << name << ": at least the vertex copy";
        }
    }
}
