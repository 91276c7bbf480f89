// Instructors only: the framework's SAH builder (cglib::build_sah, not in the students'
// package). Its trees keep the sheet's invariants but the median split's own (axis by
// depth, halves) on every mesh of the build tests and leaf limits 1, 4 and 8, cost less
// by the SAH than the reference's median trees, and stay shallow on pathological input.
#include "sheet_support.h"

#include <cglib/methods/bvh_sah_builder.h>
#include <cglib/methods/bvh_traversal.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/bvh_statistics.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

using namespace sheet;

TEST(SahBuilder, KeepsEveryInvariant)
{
    for (const NamedMesh& mesh : build_meshes())
        for (int leaf : { 1, 4, 8 }) {
            const BVH bvh(mesh.soup, cglib::sah_builder(leaf));
            EXPECT_TRUE(all_invariants(bvh, leaf, false)) << mesh.name << ", leaves <= " << leaf;
        }
}

TEST(SahBuilder, HasLowerSahCostThanTheMedianSplit)
{
    for (const NamedMesh& mesh : data_meshes()) {
        if (mesh.name != "random800" && mesh.name != "box")
            continue;
        const double median_cost = cglib::bvh_statistics(*stored_bvh(mesh)).sah_cost;
        const double sah_cost = cglib::bvh_statistics(BVH(mesh.soup, cglib::sah_builder(8))).sah_cost;
        EXPECT_LT(sah_cost, median_cost) << mesh.name << ": the reference's median tree costs " << median_cost;
    }
}

TEST(SahBuilder, DepthStaysBoundedOnExponentiallySpacedTriangles)
{
    // Centres at 1.5^i: every binned SAH split cuts off only the farthest few triangles, so
    // without the fallback to median splits below depth 64 the tree would be about as deep
    // as there are triangles and overflow the traversal stack.
    TriangleSoup soup;
    for (int i = 0; i < 200; ++i) {
        const float x = std::pow(1.5f, float(i) * 0.4f);
        cglib_test::add_triangle(soup, glm::vec3(x, 0, 0), glm::vec3(x * 1.001f, 0, 0), glm::vec3(x, 1, 0));
    }
    const BVH bvh(std::make_shared<const TriangleSoup>(soup), cglib::sah_builder(1));
    EXPECT_LT(cglib::bvh_statistics(bvh).depth, BVH::max_depth);
    EXPECT_GT(cglib::bvh_statistics(bvh).depth, 8) << "the input should be pathological for SAH";
    // And the deep tree is still traversed correctly: each triangle is found from above.
    for (int i = 0; i < 200; ++i) {
        const float x = std::pow(1.5f, float(i) * 0.4f);
        Ray ray;
        ray.origin = glm::vec3(x * 1.0002f, 0.1f, 5.0f);
        ray.direction = glm::vec3(0.0f, 0.0f, -1.0f);
        Intersection isect;
        ASSERT_TRUE(cglib::intersect_nearest(bvh, ray, &isect)) << "triangle " << i;
        EXPECT_EQ(isect.triangle, i);
    }
}

TEST(SahBuilder, RejectsLeafSizesOutOfRange)
{
    EXPECT_THROW(cglib::sah_builder(cglib::min_sah_leaf_size - 1), std::invalid_argument);
    EXPECT_THROW(cglib::sah_builder(cglib::max_sah_leaf_size + 1), std::invalid_argument);
    EXPECT_NO_THROW(cglib::sah_builder(cglib::min_sah_leaf_size));
    EXPECT_NO_THROW(cglib::sah_builder(cglib::max_sah_leaf_size));
}
