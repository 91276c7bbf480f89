// BVH build: each invariant of the sheet's list is its own test, checked on many meshes
// (random, sphere, flat grid, 10,000 triangles with one centre, zero-area, huge, tiny and
// far-off coordinates, NaN and infinite vertices, 0, 1, 8 and 9 triangles) and both
// builders where it applies; a failure names the mesh, the builder and the node.
#include "bvh_build.h"
#include "bvh_meshes.h"

#include <cglib/rt/bvh.h>
#include <cglib/rt/bvh_statistics.h>
#include <cglib/rt/bvh_traversal.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using namespace cglib_test;

namespace {

struct NamedSoup {
    std::string name;
    TriangleSoup soup;
};

TriangleSoup with_non_finite_vertices(TriangleSoup soup, unsigned seed)
{
    std::mt19937 rng(seed);
    const float bad[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                         -std::numeric_limits<float>::infinity()};
    for (size_t v = 0; v < soup.vertices.size(); ++v)
        if (rng() % 10 == 0)
            soup.vertices[v][static_cast<int>(rng() % 3)] = bad[rng() % 3];
    return soup;
}

const std::vector<NamedSoup>& meshes()
{
    static const std::vector<NamedSoup> all = [] {
        std::vector<NamedSoup> m = {
            {"empty", TriangleSoup{}},
            {"one triangle", random_triangles(1, 1)},
            {"eight triangles", random_triangles(8, 2)},
            {"nine triangles", random_triangles(9, 3)},
            {"random 20000", random_triangles(20000, 4)},
            {"sphere 64x128", sphere(64, 128)},
            {"grid 64x64", grid(64)},
            {"same centre 10000", same_centre(10000, 5)},
            {"degenerate 5000", degenerate(5000, 6)},
            {"random 3000 scaled 1e30", transformed(random_triangles(3000, 7), 1e30f, glm::vec3(0.0f))},
            {"random 3000 scaled 1e-30", transformed(random_triangles(3000, 8), 1e-30f, glm::vec3(0.0f))},
            {"random 3000 moved by 1e6", transformed(random_triangles(3000, 9), 1.0f, glm::vec3(1e6f, -1e6f, 1e6f))},
            {"random 3000 with NaN and inf", with_non_finite_vertices(random_triangles(3000, 10), 11)},
        };
        // The extremes of float: vertices near +-FLT_MAX and subnormal coordinates.
        TriangleSoup extreme;
        const float big = std::numeric_limits<float>::max(), tiny = std::numeric_limits<float>::denorm_min();
        for (int i = 0; i < 50; ++i) {
            const float s = float(i + 1) / 50.0f;
            add_triangle(extreme, glm::vec3(-big * s, 0.0f, 0.0f), glm::vec3(big * s, tiny * float(i), 0.0f),
                         glm::vec3(0.0f, big, -big));
        }
        m.push_back({"near FLT_MAX and subnormal", extreme});
        return m;
    }();
    return all;
}

struct Built {
    std::string name;
    const TriangleSoup* soup;
    BvhConfig config;
};

// Every mesh with the median builder and with SAH at leaf limits 1, 4 and 8.
std::vector<Built> configurations(bool median_only = false)
{
    std::vector<Built> result;
    for (const NamedSoup& mesh : meshes()) {
        result.push_back({mesh.name + " (median)", &mesh.soup, BvhConfig{}});
        if (median_only)
            continue;
        for (int leaf : {1, 4, 8}) {
            BvhConfig config;
            config.builder = BvhBuildMethod::SAH;
            config.max_triangles_in_leaf = leaf;
            result.push_back({mesh.name + " (SAH, leaves <= " + std::to_string(leaf) + ")", &mesh.soup, config});
        }
    }
    return result;
}

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Depth of every node (root 0), found by walking from the root.
std::vector<int> node_depths(const BVH& bvh)
{
    std::vector<int> depth(bvh.nodes.size(), -1);
    std::vector<int> stack;
    if (!bvh.nodes.empty()) {
        depth[0] = 0;
        stack.push_back(0);
    }
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        const BVH::Node& node = bvh.nodes[static_cast<size_t>(n)];
        if (node.left >= 0) {
            depth[static_cast<size_t>(node.left)] = depth[static_cast<size_t>(n)] + 1;
            depth[static_cast<size_t>(node.right)] = depth[static_cast<size_t>(n)] + 1;
            stack.push_back(node.left);
            stack.push_back(node.right);
        }
    }
    return depth;
}

// The box-centre coordinate the sheet orders by, computed here from the vertices; +inf for
// a triangle with a non-finite vertex (the framework's documented choice).
float centre(const TriangleSoup& soup, int triangle, int axis)
{
    const glm::vec3* v = &soup.vertices[3 * static_cast<size_t>(triangle)];
    if (!finite(v[0]) || !finite(v[1]) || !finite(v[2]))
        return std::numeric_limits<float>::infinity();
    const float lo = std::min({v[0][axis], v[1][axis], v[2][axis]});
    const float hi = std::max({v[0][axis], v[1][axis], v[2][axis]});
    return 0.5f * lo + 0.5f * hi;
}

std::string node_name(int n) { return "node " + std::to_string(n); }

// True if the tree has an inner node wherever it must: a tree that was never split passes
// the structural invariants below trivially, so they first demand a split where one is due.
::testing::AssertionResult split_where_due(const BVH& bvh, const Built& b)
{
    if (static_cast<int>(b.soup->num_triangles()) <= b.config.max_triangles_in_leaf)
        return ::testing::AssertionSuccess();
    for (const BVH::Node& node : bvh.nodes)
        if (node.left >= 0)
            return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << b.name << ": " << b.soup->num_triangles()
                                         << " triangles but the root was never split (build_bvh does nothing?)";
}

} // namespace

TEST(BvhInvariants, NodeBoxIsSmallestPaddedBoxOfItsTriangles)
{
    for (const Built& b : configurations()) {
        const BVH bvh = make_bvh(*b.soup, b.config);
        for (size_t n = 0; n < bvh.nodes.size(); ++n) {
            const BVH::Node& node = bvh.nodes[n];
            AABB expected; // AABB::extend is checked on its own in aabb_test
            for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i) {
                const glm::vec3* v = &b.soup->vertices[3 * static_cast<size_t>(bvh.triangle_indices[static_cast<size_t>(i)])];
                if (finite(v[0]) && finite(v[1]) && finite(v[2]))
                    for (int k = 0; k < 3; ++k)
                        expected.extend(v[k]);
            }
            for (int a = 0; a < 3; ++a) {
                ASSERT_EQ(node.aabb.min[a], expected.min[a]) << b.name << ": " << node_name(int(n)) << " axis " << a;
                ASSERT_EQ(node.aabb.max[a], expected.max[a]) << b.name << ": " << node_name(int(n)) << " axis " << a;
            }
        }
    }
}

TEST(BvhInvariants, InnerNodeHoldsExactlyItsChildrensTriangles)
{
    for (const Built& b : configurations()) {
        const BVH bvh = make_bvh(*b.soup, b.config);
        ASSERT_TRUE(split_where_due(bvh, b));
        for (size_t n = 0; n < bvh.nodes.size(); ++n) {
            const BVH::Node& node = bvh.nodes[n];
            if (node.left < 0)
                continue;
            const BVH::Node& left = bvh.nodes[static_cast<size_t>(node.left)];
            const BVH::Node& right = bvh.nodes[static_cast<size_t>(node.right)];
            ASSERT_EQ(left.triangle_idx, node.triangle_idx) << b.name << ": left child of " << node_name(int(n));
            ASSERT_EQ(right.triangle_idx, node.triangle_idx + left.num_triangles)
                << b.name << ": right child of " << node_name(int(n)) << " does not follow the left one";
            ASSERT_EQ(left.num_triangles + right.num_triangles, node.num_triangles)
                << b.name << ": children of " << node_name(int(n));
        }
    }
}

TEST(BvhInvariants, RootHoldsAllTriangles)
{
    for (const Built& b : configurations()) {
        const BVH bvh = make_bvh(*b.soup, b.config);
        ASSERT_TRUE(split_where_due(bvh, b));
        if (b.soup->num_triangles() == 0) {
            EXPECT_TRUE(bvh.nodes.empty()) << b.name << ": no triangles, no nodes (no leaf may be empty)";
            continue;
        }
        ASSERT_FALSE(bvh.nodes.empty()) << b.name;
        EXPECT_EQ(bvh.nodes[0].triangle_idx, 0) << b.name << ": root";
        EXPECT_EQ(size_t(bvh.nodes[0].num_triangles), b.soup->num_triangles()) << b.name << ": root";
    }
}

TEST(BvhInvariants, ChildrenAreBothValidOrBothMinusOne)
{
    for (const Built& b : configurations()) {
        const BVH bvh = make_bvh(*b.soup, b.config);
        ASSERT_TRUE(split_where_due(bvh, b));
        const int count = static_cast<int>(bvh.nodes.size());
        std::vector<int> parents(bvh.nodes.size(), 0);
        for (int n = 0; n < count; ++n) {
            const BVH::Node& node = bvh.nodes[static_cast<size_t>(n)];
            if (node.left == -1 && node.right == -1)
                continue;
            ASSERT_TRUE(node.left > 0 && node.left < count && node.right > 0 && node.right < count)
                << b.name << ": " << node_name(n) << " has children " << node.left << " and " << node.right;
            ASSERT_NE(node.left, node.right) << b.name << ": " << node_name(n);
            ++parents[static_cast<size_t>(node.left)];
            ++parents[static_cast<size_t>(node.right)];
        }
        for (int n = 1; n < count; ++n)
            ASSERT_EQ(parents[static_cast<size_t>(n)], 1) << b.name << ": " << node_name(n) << " has this many parents";
    }
}

TEST(BvhInvariants, TriangleRangeIsContiguousInsideTheIndices)
{
    for (const Built& b : configurations()) {
        const BVH bvh = make_bvh(*b.soup, b.config);
        ASSERT_TRUE(split_where_due(bvh, b));
        const long long size = static_cast<long long>(bvh.triangle_indices.size());
        for (size_t n = 0; n < bvh.nodes.size(); ++n) {
            const BVH::Node& node = bvh.nodes[n];
            ASSERT_GE(node.triangle_idx, 0) << b.name << ": " << node_name(int(n));
            ASSERT_GE(node.num_triangles, 0) << b.name << ": " << node_name(int(n));
            ASSERT_LE(static_cast<long long>(node.triangle_idx) + node.num_triangles, size)
                << b.name << ": " << node_name(int(n)) << " reaches past triangle_indices";
        }
        // Leaves tile the index array: every position belongs to exactly one leaf.
        std::vector<int> owners(bvh.triangle_indices.size(), 0);
        for (const BVH::Node& node : bvh.nodes)
            if (node.left < 0)
                for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i)
                    ++owners[static_cast<size_t>(i)];
        for (size_t i = 0; i < owners.size(); ++i)
            ASSERT_EQ(owners[i], 1) << b.name << ": triangle_indices[" << i << "] is in this many leaves";
    }
}

TEST(BvhInvariants, LeafHoldsAtMostMaxTriangles)
{
    for (const Built& b : configurations()) {
        const BVH bvh = make_bvh(*b.soup, b.config);
        const int limit = b.config.builder == BvhBuildMethod::Median ? BVH::MAX_TRIANGLES_IN_LEAF
                                                                 : b.config.max_triangles_in_leaf;
        for (size_t n = 0; n < bvh.nodes.size(); ++n)
            if (bvh.nodes[n].left < 0) {
                ASSERT_LE(bvh.nodes[n].num_triangles, limit) << b.name << ": leaf " << node_name(int(n));
            }
    }
}

TEST(BvhInvariants, LeafHoldsAtLeastOneTriangle)
{
    for (const Built& b : configurations()) {
        const BVH bvh = make_bvh(*b.soup, b.config);
        ASSERT_TRUE(split_where_due(bvh, b));
        for (size_t n = 0; n < bvh.nodes.size(); ++n)
            if (bvh.nodes[n].left < 0) {
                ASSERT_GE(bvh.nodes[n].num_triangles, 1) << b.name << ": leaf " << node_name(int(n));
            }
    }
}

TEST(BvhInvariants, MedianSplitsAlongXYZByDepth)
{
    // The children of an inner node at depth d are ordered along axis d % 3 (X at the
    // root): no centre of the left child lies after a centre of the right child there.
    for (const Built& b : configurations(true)) {
        const BVH bvh = make_bvh(*b.soup, b.config);
        ASSERT_TRUE(split_where_due(bvh, b));
        const std::vector<int> depth = node_depths(bvh);
        for (size_t n = 0; n < bvh.nodes.size(); ++n) {
            const BVH::Node& node = bvh.nodes[n];
            if (node.left < 0)
                continue;
            const int axis = depth[n] % 3;
            const BVH::Node& left = bvh.nodes[static_cast<size_t>(node.left)];
            float left_max = -std::numeric_limits<float>::infinity(), right_min = std::numeric_limits<float>::infinity();
            for (int i = left.triangle_idx; i < left.triangle_idx + node.num_triangles; ++i) {
                const float c = centre(*b.soup, bvh.triangle_indices[static_cast<size_t>(i)], axis);
                if (i < left.triangle_idx + left.num_triangles)
                    left_max = std::max(left_max, c);
                else
                    right_min = std::min(right_min, c);
            }
            ASSERT_LE(left_max, right_min) << b.name << ": " << node_name(int(n)) << " at depth " << depth[n]
                                           << " is not split along axis " << "XYZ"[axis];
        }
    }
}

TEST(BvhInvariants, MedianSplitPartsDifferByAtMostOne)
{
    for (const Built& b : configurations(true)) {
        const BVH bvh = make_bvh(*b.soup, b.config);
        ASSERT_TRUE(split_where_due(bvh, b));
        for (size_t n = 0; n < bvh.nodes.size(); ++n) {
            const BVH::Node& node = bvh.nodes[n];
            if (node.left < 0)
                continue;
            const int l = bvh.nodes[static_cast<size_t>(node.left)].num_triangles;
            const int r = bvh.nodes[static_cast<size_t>(node.right)].num_triangles;
            ASSERT_LE(std::abs(l - r), 1) << b.name << ": " << node_name(int(n)) << " splits into " << l << " and " << r;
        }
    }
}

TEST(BvhInvariants, ReorderPutsNoFirstPartCentreAfterASecondPartCentre)
{
    // reorder_triangles_median on its own, on sub-ranges of every length 1 to 40 and on the
    // whole mesh, along each axis: returns n / 2, permutes only its range, and orders it.
    for (const NamedSoup& mesh : meshes()) {
        BVH bvh = make_bvh(mesh.soup);
        const int size = static_cast<int>(bvh.triangle_indices.size());
        std::vector<std::pair<int, int>> ranges = {{0, size}};
        for (int n = 1; n <= 40 && n <= size; ++n)
            ranges.emplace_back((n * 7919) % (size - n + 1), n);
        for (const auto& [first, count] : ranges)
            for (int axis = 0; axis < 3; ++axis) {
                const std::vector<int> before = bvh.triangle_indices;
                const int half = bvh.reorder_triangles_median(first, count, axis);
                const std::string where = mesh.name + ": range [" + std::to_string(first) + ", +" +
                                          std::to_string(count) + ") axis " + "XYZ"[axis];
                ASSERT_EQ(half, count / 2) << where;
                std::vector<int> a(before.begin() + first, before.begin() + first + count);
                std::vector<int> b(bvh.triangle_indices.begin() + first, bvh.triangle_indices.begin() + first + count);
                std::sort(a.begin(), a.end());
                std::sort(b.begin(), b.end());
                ASSERT_EQ(a, b) << where << ": the range is not a permutation of itself";
                ASSERT_TRUE(std::equal(before.begin(), before.begin() + first, bvh.triangle_indices.begin()) &&
                            std::equal(before.begin() + first + count, before.end(),
                                       bvh.triangle_indices.begin() + first + count))
                    << where << ": entries outside the range changed";
                float first_max = -std::numeric_limits<float>::infinity();
                float second_min = std::numeric_limits<float>::infinity();
                for (int i = first; i < first + count; ++i) {
                    const float c = centre(mesh.soup, bvh.triangle_indices[static_cast<size_t>(i)], axis);
                    if (i < first + half)
                        first_max = std::max(first_max, c);
                    else
                        second_min = std::min(second_min, c);
                }
                ASSERT_LE(first_max, second_min) << where;
            }
    }
}

TEST(BvhInvariants, TriangleIndicesArePermutation)
{
    for (const Built& b : configurations()) {
        const BVH bvh = make_bvh(*b.soup, b.config);
        ASSERT_EQ(bvh.triangle_indices.size(), b.soup->num_triangles()) << b.name;
        std::vector<char> seen(bvh.triangle_indices.size(), 0);
        for (size_t i = 0; i < bvh.triangle_indices.size(); ++i) {
            const int t = bvh.triangle_indices[i];
            ASSERT_TRUE(t >= 0 && size_t(t) < seen.size()) << b.name << ": triangle_indices[" << i << "] = " << t;
            ASSERT_FALSE(seen[static_cast<size_t>(t)]) << b.name << ": triangle " << t << " appears twice";
            seen[static_cast<size_t>(t)] = 1;
        }
    }
}

TEST(BvhBuild, NonFiniteTrianglesAreOrderedLastAndNeverHit)
{
    // NaN would break nth_element's strict weak ordering; such triangles get the centre
    // +inf instead, so they sort last, and an empty box, so no ray reaches them.
    TriangleSoup soup;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int i = 0; i < 40; ++i) {
        const float x = float(i);
        if (i % 2)
            add_triangle(soup, glm::vec3(x, 0, 0), glm::vec3(x + 1, 0, 0), glm::vec3(x, 1, 0));
        else
            add_triangle(soup, glm::vec3(x, 0, 0), glm::vec3(nan, 0, 0), glm::vec3(x, 1, 0));
    }
    const BVH bvh = make_bvh(soup);
    for (size_t i = 0; i < bvh.triangle_indices.size(); ++i)
        EXPECT_EQ(bvh.triangle_indices[i] % 2, i < 20 ? 1 : 0) << "triangle_indices[" << i << "]";
    for (int i = 0; i < 40; i += 2)
        EXPECT_TRUE(bvh.triangle_aabb(i).empty()) << "triangle " << i;
    for (int i = 0; i < 40; ++i) {
        Ray ray;
        ray.origin = glm::vec3(float(i) + 0.25f, 0.25f, 1.0f);
        ray.direction = glm::vec3(0, 0, -1);
        Intersection isect;
        const bool hit = cglib::intersect_nearest(bvh, ray, &isect);
        EXPECT_EQ(hit, i % 2 == 1) << "ray above triangle " << i;
        if (hit) {
            EXPECT_EQ(isect.triangle, i);
        }
    }
}

TEST(BvhBuild, EightTrianglesMakeOneLeafAndNineMakeTwo)
{
    const TriangleSoup eight = random_triangles(8, 1), nine = random_triangles(9, 1);
    const BVH a = make_bvh(eight), b = make_bvh(nine);
    ASSERT_EQ(a.nodes.size(), 1u);
    EXPECT_EQ(a.nodes[0].num_triangles, 8);
    ASSERT_EQ(b.nodes.size(), 3u);
    EXPECT_EQ(b.nodes[size_t(b.nodes[0].left)].num_triangles, 4);
    EXPECT_EQ(b.nodes[size_t(b.nodes[0].right)].num_triangles, 5);
}

TEST(BvhBuild, InvalidConfigIsRejected)
{
    const TriangleSoup soup = random_triangles(10, 1);
    BvhConfig config;
    config.max_triangles_in_leaf = 4; // the median builder is the sheet's: always 8
    EXPECT_THROW(make_bvh(soup, config), std::invalid_argument);
    config.builder = BvhBuildMethod::SAH;
    EXPECT_NO_THROW(make_bvh(soup, config));
    config.max_triangles_in_leaf = 0;
    EXPECT_THROW(make_bvh(soup, config), std::invalid_argument);
    config.max_triangles_in_leaf = 256;
    EXPECT_THROW(make_bvh(soup, config), std::invalid_argument);
}

TEST(BvhStatistics, CountsDescribeTheTree)
{
    for (const Built& b : configurations()) {
        const BVH bvh = make_bvh(*b.soup, b.config);
        const cglib::BvhStatistics s = cglib::bvh_statistics(bvh);
        const std::vector<int> depth = node_depths(bvh);
        int leaves = 0, max_depth = 0;
        double cost = 0.0;
        std::vector<int> histogram(s.leaf_size_histogram.size(), 0);
        const double root_area = bvh.nodes.empty() ? 0.0 : bvh.nodes[0].aabb.surface_area();
        for (size_t n = 0; n < bvh.nodes.size(); ++n) {
            const BVH::Node& node = bvh.nodes[n];
            max_depth = std::max(max_depth, depth[n]);
            const double ratio = root_area > 0.0 ? node.aabb.surface_area() / root_area : 0.0;
            if (node.left < 0) {
                ++leaves;
                ASSERT_LT(size_t(node.num_triangles), histogram.size()) << b.name;
                ++histogram[size_t(node.num_triangles)];
                cost += ratio * node.num_triangles;
            } else {
                cost += ratio;
            }
        }
        EXPECT_EQ(s.triangles, int(b.soup->num_triangles())) << b.name;
        EXPECT_EQ(s.nodes, int(bvh.nodes.size())) << b.name;
        EXPECT_EQ(s.leaves, leaves) << b.name;
        EXPECT_EQ(s.depth, max_depth) << b.name;
        EXPECT_EQ(s.leaf_size_histogram, histogram) << b.name;
        EXPECT_NEAR(s.sah_cost, cost, 1e-9 * std::max(1.0, cost)) << b.name;
        if (s.triangles > 0) {
            EXPECT_GT(s.bytes_per_triangle, 36.0) << b.name << ": at least the vertex copy";
        }
    }
}

TEST(BvhStatistics, SahBuilderHasLowerSahCostThanMedian)
{
    const TriangleSoup soup = random_triangles(20000, 4);
    BvhConfig sah;
    sah.builder = BvhBuildMethod::SAH;
    const double median_cost = cglib::bvh_statistics(make_bvh(soup)).sah_cost;
    const double sah_cost = cglib::bvh_statistics(make_bvh(soup, sah)).sah_cost;
    EXPECT_LT(sah_cost, median_cost);
}

TEST(BvhBuild, SahDepthStaysBoundedOnExponentiallySpacedTriangles)
{
    // Centres at 1.5^i: every binned SAH split cuts off only the farthest few triangles, so
    // without the fallback to median splits below depth 64 the tree would be about as deep
    // as there are triangles and overflow the traversal stack.
    TriangleSoup soup;
    for (int i = 0; i < 200; ++i) {
        const float x = std::pow(1.5f, float(i) * 0.4f);
        add_triangle(soup, glm::vec3(x, 0, 0), glm::vec3(x * 1.001f, 0, 0), glm::vec3(x, 1, 0));
    }
    BvhConfig config;
    config.builder = BvhBuildMethod::SAH;
    config.max_triangles_in_leaf = 1;
    const BVH bvh = make_bvh(soup, config);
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
