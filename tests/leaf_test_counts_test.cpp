// cglib::count_leaf_tests, the counting hook of BVH::intersect_leaf that the tests of task
// 2b use: off by default, counts the calling thread's leaf tests and their triangles while
// set, and hands back the previous target so that counts nest.
#include "sheet_support.h"

#include <cglib/rt/bvh.h>
#include <cglib/rt/bvh_sah_builder.h>

#include <gtest/gtest.h>

#include <memory>
#include <thread>

TEST(LeafTestCounts, CountTheLeavesAndTrianglesTestedWhileSet)
{
    const BVH bvh(std::make_shared<const TriangleSoup>(cglib_test::grid(8)), cglib::sah_builder(4));
    Ray ray;
    ray.origin = glm::vec3(0.5f, 0.5f, 1.0f);
    Intersection isect;
    const BVH::Node* leaf = nullptr;
    for (const BVH::Node& node : bvh.nodes)
        if (node.left < 0)
            leaf = &node;
    ASSERT_NE(leaf, nullptr);

    EXPECT_EQ(cglib::count_leaf_tests(nullptr), nullptr) << "counting is off by default";
    bvh.intersect_leaf(*leaf, ray, &isect); // not counted anywhere
    cglib::LeafTestCounts outer, inner;
    EXPECT_EQ(cglib::count_leaf_tests(&outer), nullptr);
    bvh.intersect_leaf(*leaf, ray, &isect);
    EXPECT_EQ(cglib::count_leaf_tests(&inner), &outer);
    bvh.intersect_leaf(*leaf, ray, &isect);
    bvh.intersect_leaf(*leaf, ray, &isect);
    std::thread other([&] { bvh.intersect_leaf(*leaf, ray, &isect); }); // another thread: not counted
    other.join();
    EXPECT_EQ(cglib::count_leaf_tests(&outer), &inner);
    EXPECT_EQ(cglib::count_leaf_tests(nullptr), &outer);
    EXPECT_EQ(outer.leaves, 1);
    EXPECT_EQ(outer.triangles, leaf->num_triangles);
    EXPECT_EQ(inner.leaves, 2);
    EXPECT_EQ(inner.triangles, 2LL * leaf->num_triangles);
}

TEST(LeafTestCounts, LeafCountingRestoresThePreviousTarget)
{
    cglib::LeafTestCounts outer;
    cglib::count_leaf_tests(&outer);
    {
        sheet::LeafCounting counting;
        EXPECT_EQ(cglib::count_leaf_tests(&counting.counts), &counting.counts);
    }
    EXPECT_EQ(cglib::count_leaf_tests(nullptr), &outer);
}
