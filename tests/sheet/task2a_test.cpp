// Task 2a: BVH::build_bvh and BVH::reorder_triangles_median, the object median split.
//
// Each rule of the sheet's list is its own test, checked on many meshes: random, sphere,
// flat grid, 10,000 triangles with one box centre, zero-area triangles, huge, tiny and
// far-off coordinates, NaN and infinite vertices, the extremes of float, 0, 1, 8 and 9
// triangles. A failure names the mesh, the node and the values that break the rule.
#include "sheet_support.h"

#include <cglib/rt/bvh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace sheet;
using namespace cglib_test;

namespace {

// The students' build of every mesh, made once: [](BVH& b) { b.build_bvh(0, 0); }.
const BuildResult& built(const NamedMesh& mesh)
{
    static std::map<std::string, BuildResult> builds;
    auto found = builds.find(mesh.name);
    if (found == builds.end())
        found = builds.emplace(mesh.name, try_build(mesh.soup, [](BVH& bvh) { bvh.build_bvh(0, 0); })).first;
    return found->second;
}

// Runs `check` on the build of every mesh, after the checks it relies on.
template <class Check> void expect_on_every_mesh(const Check& check, bool needs_structure = true)
{
    for (const NamedMesh& mesh : build_meshes()) {
        const BuildResult& build = built(mesh);
        if (!build.bvh) {
            FAIL() << mesh.name << ": the build threw: " << build.error;
        }
        const BVH& bvh = *build.bvh;
        if (needs_structure) {
            // The BVH constructor has checked that the nodes form a tree over a permutation.
            ASSERT_TRUE(split_where_due(bvh, BVH::MAX_TRIANGLES_IN_LEAF)) << mesh.name;
        }
        ASSERT_TRUE(check(bvh)) << mesh.name;
    }
}

} // namespace

TEST(Task2a, NodeBoxIsTheSmallestPaddedBoxOfItsTriangles)
{
    expect_on_every_mesh(boxes_are_smallest_padded, false);
}

TEST(Task2a, InnerNodeHoldsExactlyItsChildrensTriangles)
{
    expect_on_every_mesh(inner_nodes_hold_their_childrens_triangles);
}

TEST(Task2a, RootHoldsAllTriangles)
{
    expect_on_every_mesh(root_holds_all_triangles);
}

TEST(Task2a, ChildrenAreBothValidOrBothMinusOne)
{
    expect_on_every_mesh(children_both_valid_or_both_minus_one);
}

TEST(Task2a, TriangleRangesAreContiguousAndLeavesTileTheIndices)
{
    expect_on_every_mesh(ranges_are_contiguous_and_leaves_tile_the_indices);
}

TEST(Task2a, LeafHoldsAtMostMaxTriangles)
{
    expect_on_every_mesh([](const BVH& bvh) { return leaves_hold_at_most(bvh, BVH::MAX_TRIANGLES_IN_LEAF); });
}

TEST(Task2a, LeafHoldsAtLeastOneTriangle)
{
    expect_on_every_mesh(leaves_hold_at_least_one);
}

TEST(Task2a, SplitsAlongXYZByDepth)
{
    expect_on_every_mesh(split_along_xyz_by_depth);
}

TEST(Task2a, LeftChildGetsHalfTheTriangles)
{
    expect_on_every_mesh(left_child_holds_half);
}

TEST(Task2a, TriangleIndicesArePermutation)
{
    expect_on_every_mesh(indices_are_a_permutation, false);
}

TEST(Task2a, EightTrianglesMakeOneLeafAndNineMakeTwo)
{
    const auto eight = std::make_shared<const TriangleSoup>(random_triangles(8, 1));
    const auto nine = std::make_shared<const TriangleSoup>(random_triangles(9, 1));
    const BuildResult a = try_build(eight, [](BVH& bvh) { bvh.build_bvh(0, 0); });
    const BuildResult b = try_build(nine, [](BVH& bvh) { bvh.build_bvh(0, 0); });
    if (!a.bvh) {
        FAIL() << "eight triangles: the build threw: " << a.error;
    }
    if (!b.bvh) {
        FAIL() << "nine triangles: the build threw: " << b.error;
    }
    ASSERT_EQ(a.bvh->nodes.size(), 1u) << "eight triangles fit one leaf";
    EXPECT_EQ(a.bvh->nodes[0].num_triangles, 8);
    ASSERT_EQ(b.bvh->nodes.size(), 3u) << "nine triangles: a root and two leaves";
    EXPECT_EQ(b.bvh->nodes[size_t(b.bvh->nodes[0].left)].num_triangles, 4) << "left child of nine";
    EXPECT_EQ(b.bvh->nodes[size_t(b.bvh->nodes[0].right)].num_triangles, 5) << "right child of nine";
}

TEST(Task2a, NonFiniteTrianglesGoLast)
{
    // A triangle with a NaN vertex has the centre +inf (BVH::triangle_center), so the
    // median splits put all 20 of them after the 20 finite ones.
    TriangleSoup soup;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int i = 0; i < 40; ++i) {
        const float x = float(i);
        if (i % 2)
            add_triangle(soup, glm::vec3(x, 0, 0), glm::vec3(x + 1, 0, 0), glm::vec3(x, 1, 0));
        else
            add_triangle(soup, glm::vec3(x, 0, 0), glm::vec3(nan, 0, 0), glm::vec3(x, 1, 0));
    }
    const BuildResult build
        = try_build(std::make_shared<const TriangleSoup>(soup), [](BVH& bvh) { bvh.build_bvh(0, 0); });
    if (!build.bvh) {
        FAIL() << "the build threw: " << build.error;
    }
    for (size_t i = 0; i < build.bvh->triangle_indices.size(); ++i)
        EXPECT_EQ(build.bvh->triangle_indices[i] % 2, i < 20 ? 1 : 0)
            << "triangle_indices[" << i << "] = " << build.bvh->triangle_indices[i] << ": the "
            << (i < 20 ? "first 20 entries should be the finite (odd) triangles"
                       : "last 20 entries should be the NaN (even) triangles");
}

TEST(Task2a, ReorderOrdersItsRangeAlongTheAxis)
{
    // reorder_triangles_median on its own, on a tree that is only the root (a builder that
    // does nothing), on sub-ranges of every length 1 to 40 and the whole mesh, along each
    // axis: it returns n / 2, permutes only its range, and puts no centre of the first part
    // after a centre of the second.
    for (const NamedMesh& mesh : build_meshes()) {
        if (mesh.soup->num_triangles() == 0)
            continue;
        BVH bvh(mesh.soup, [](BVH&) {});
        const int size = static_cast<int>(bvh.triangle_indices.size());
        std::vector<std::pair<int, int>> ranges = { { 0, size } };
        for (int n = 1; n <= 40 && n <= size; ++n)
            ranges.emplace_back((n * 7919) % (size - n + 1), n);
        for (const auto& [first, count] : ranges)
            for (int axis = 0; axis < 3; ++axis) {
                const std::vector<int> before = bvh.triangle_indices;
                const int half = bvh.reorder_triangles_median(first, count, axis);
                const std::string where = mesh.name + ": range [" + std::to_string(first) + ", "
                    + std::to_string(first + count) + ") along " + "XYZ"[axis];
                ASSERT_EQ(half, count / 2) << where << ": the size of the first part";
                std::vector<int> a(before.begin() + first, before.begin() + first + count);
                std::vector<int> b(bvh.triangle_indices.begin() + first, bvh.triangle_indices.begin() + first + count);
                std::sort(a.begin(), a.end());
                std::sort(b.begin(), b.end());
                ASSERT_EQ(a, b) << where << ": the range is not a permutation of itself";
                for (int i = 0; i < size; ++i)
                    if (i < first || i >= first + count) {
                        ASSERT_EQ(bvh.triangle_indices[size_t(i)], before[size_t(i)])
                            << where << ": triangle_indices[" << i << "] outside the range changed";
                    }
                float first_max = -std::numeric_limits<float>::infinity();
                float second_min = std::numeric_limits<float>::infinity();
                int first_triangle = -1, second_triangle = -1;
                for (int i = first; i < first + count; ++i) {
                    const int t = bvh.triangle_indices[size_t(i)];
                    const float c = centre_along(*mesh.soup, t, axis);
                    if (i < first + half && c >= first_max) {
                        first_max = c;
                        first_triangle = t;
                    } else if (i >= first + half && c <= second_min) {
                        second_min = c;
                        second_triangle = t;
                    }
                }
                ASSERT_LE(first_max, second_min)
                    << where << ": triangle " << first_triangle << " of the first part has the centre " << first_max
                    << ", triangle " << second_triangle << " of the second part " << second_min;
            }
    }
}
