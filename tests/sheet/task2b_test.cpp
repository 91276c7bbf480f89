// Task 2b: BVH::intersect_recursive, the recursive nearest-hit traversal.
//
// The trees are the reference solution's median trees of a few meshes, stored in
// tests/sheet/data/bvh/ and copied into a BVH, so that these tests never depend on task
// 2a. Every answer is compared with a brute-force test of all triangles with the same
// ray-triangle test the leaves use, on rays from outside and inside, along the axes,
// grazing edges and vertices, with intervals, with an earlier hit and from inner nodes;
// small trees built here check that the nearer child is searched first, by counting the
// leaves tested (sheet::LeafCounting, through the framework's traversal recorder).
#include "sheet_support.h"

#include <cglib/rt/bvh.h>

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

using namespace sheet;
using cglib::TriangleIntersector;
using cglib_test::TestRay;

namespace {

constexpr int rays_per_mesh = 4000;

const char* intersector_name(TriangleIntersector intersector)
{
    return intersector == TriangleIntersector::Watertight ? "watertight" : "Moller-Trumbore";
}

// A stored tree with the mesh's rays and their brute-force answers, made once.
struct Case {
    std::string name;
    const TriangleSoup* soup = nullptr;
    TriangleIntersector intersector = TriangleIntersector::Watertight;
    std::shared_ptr<const BVH> bvh;
    std::vector<TestRay> rays;
    std::vector<char> expected_hit;
    std::vector<Intersection> expected;
};

const std::vector<Case>& cases()
{
    static const std::vector<Case> all = [] {
        std::vector<Case> result;
        unsigned seed = 1;
        for (const NamedMesh& mesh : data_meshes()) {
            const std::vector<TestRay> rays = cglib_test::test_rays(*mesh.soup, rays_per_mesh, seed++);
            for (TriangleIntersector intersector :
                { TriangleIntersector::Watertight, TriangleIntersector::MollerTrumbore }) {
                Case c;
                c.name = mesh.name + ", " + intersector_name(intersector);
                c.soup = mesh.soup.get();
                c.intersector = intersector;
                c.bvh = stored_bvh(mesh, intersector);
                c.rays = rays;
                c.expected.resize(rays.size());
                c.expected_hit.resize(rays.size());
                for (size_t i = 0; i < rays.size(); ++i)
                    c.expected_hit[i] = brute_force(*mesh.soup, rays[i].ray, intersector, &c.expected[i]);
                result.push_back(std::move(c));
            }
        }
        return result;
    }();
    return all;
}

// The students' traversal from `node`, starting with `isect`.
bool recursive(const BVH& bvh, const Ray& ray, Intersection* isect, int node = 0)
{
    return bvh.intersect_recursive(ray, isect, node);
}

} // namespace

TEST(Task2b, FindsTheNearestHitOfEveryRay)
{
    for (const Case& c : cases()) {
        int hits = 0;
        for (size_t i = 0; i < c.rays.size(); ++i) {
            Intersection isect;
            const bool hit = recursive(*c.bvh, c.rays[i].ray, &isect);
            hits += hit;
            ASSERT_TRUE(same_hit(*c.soup, c.intersector, c.rays[i].ray, c.expected_hit[i], c.expected[i], hit, isect))
                << c.name << ": " << describe(c.rays[i], int(i));
        }
        // The rays must both hit and miss, or the comparison proves little.
        EXPECT_GT(hits, rays_per_mesh / 10) << c.name << ": too few hits";
        EXPECT_LT(hits, rays_per_mesh - rays_per_mesh / 10) << c.name << ": too few misses";
    }
}

TEST(Task2b, FindsOnlyHitsWithinTheRayInterval)
{
    // Each ray limited to [tmin, tmax], a different part of its extent through the mesh.
    for (const Case& c : cases()) {
        const auto [lo, hi] = cglib_test::bounds(*c.soup);
        const float size = glm::length(hi - lo);
        for (size_t i = 0; i < c.rays.size(); i += 3) {
            TestRay test = c.rays[i];
            test.ray.tmin = size * float((i * 7919) % 1000) / 1000.0f;
            test.ray.tmax = test.ray.tmin + size * float((i * 104729) % 1000) / 500.0f;
            Intersection expected, isect;
            const bool expected_hit = brute_force(*c.soup, test.ray, c.intersector, &expected);
            const bool hit = recursive(*c.bvh, test.ray, &isect);
            ASSERT_TRUE(same_hit(*c.soup, c.intersector, test.ray, expected_hit, expected, hit, isect))
                << c.name << ": " << describe(test, int(i));
        }
    }
}

TEST(Task2b, FindsOnlyHitsNearerThanTheGivenOne)
{
    // isect->t already holds a hit: only a nearer one counts, and without one the
    // intersection is left as it was.
    for (const Case& c : cases()) {
        const auto [lo, hi] = cglib_test::bounds(*c.soup);
        const float size = glm::length(hi - lo);
        for (size_t i = 1; i < c.rays.size(); i += 3) {
            Intersection isect;
            isect.t = size * float((i * 7919) % 1000) / 500.0f;
            isect.triangle = 123456;
            const Intersection given = isect;
            Intersection expected;
            const bool expected_hit = brute_force(*c.soup, c.rays[i].ray, c.intersector, &expected, given.t);
            const bool hit = recursive(*c.bvh, c.rays[i].ray, &isect);
            ASSERT_TRUE(same_hit(*c.soup, c.intersector, c.rays[i].ray, expected_hit, expected, hit, isect))
                << c.name << ": " << describe(c.rays[i], int(i)) << ", given a hit at t " << given.t;
            if (!hit) {
                ASSERT_EQ(isect.t, given.t)
                    << c.name << ": " << describe(c.rays[i], int(i)) << ": no nearer hit, but isect->t changed";
                ASSERT_EQ(isect.triangle, given.triangle)
                    << c.name << ": " << describe(c.rays[i], int(i)) << ": no nearer hit, but isect->triangle changed";
            }
        }
    }
}

TEST(Task2b, SearchesOnlyTheSubtreeOfTheGivenNode)
{
    // From an inner node or a leaf, the nearest hit among that node's triangles.
    for (const Case& c : cases()) {
        const BVH& bvh = *c.bvh;
        const std::vector<int> depth = node_depths(bvh);
        std::vector<int> starts;
        for (size_t n = 1; n < bvh.nodes.size() && starts.size() < 6; ++n)
            if (depth[n] >= 1 && depth[n] <= 3)
                starts.push_back(int(n));
        for (int start : starts) {
            const BVH::Node& node = bvh.nodes[size_t(start)];
            const std::vector<int> triangles(bvh.triangle_indices.begin() + node.triangle_idx,
                bvh.triangle_indices.begin() + node.triangle_idx + node.num_triangles);
            for (size_t i = 0; i < c.rays.size(); i += 4) {
                Intersection expected, isect;
                const bool expected_hit = brute_force(*c.soup, c.rays[i].ray, c.intersector, &expected,
                    std::numeric_limits<float>::infinity(), &triangles);
                const bool hit = recursive(bvh, c.rays[i].ray, &isect, start);
                ASSERT_TRUE(same_hit(*c.soup, c.intersector, c.rays[i].ray, expected_hit, expected, hit, isect))
                    << c.name << ": from node " << start << " (" << node.num_triangles << " triangles), "
                    << describe(c.rays[i], int(i));
            }
        }
    }
}

namespace {

// Two unit squares (two triangles each) parallel to z = 0, at z = 0 and z = -2, each a leaf
// under the root; `near_first` puts the one at z = 0 on the left.
struct TwoLeaves {
    std::shared_ptr<const BVH> bvh;
    int upper_leaf, lower_leaf; // node indices
};

TwoLeaves two_leaves(bool upper_left)
{
    TriangleSoup soup;
    for (float z : { 0.0f, -2.0f }) {
        cglib_test::add_triangle(soup, { 0, 0, z }, { 1, 0, z }, { 1, 1, z });
        cglib_test::add_triangle(soup, { 0, 0, z }, { 1, 1, z }, { 0, 1, z });
    }
    const int upper = upper_left ? 1 : 2, lower = upper_left ? 2 : 1;
    auto builder = [=](BVH& bvh) {
        bvh.nodes.assign(3, BVH::Node {});
        bvh.triangle_indices = upper_left ? std::vector<int> { 0, 1, 2, 3 } : std::vector<int> { 2, 3, 0, 1 };
        bvh.nodes[0].left = 1;
        bvh.nodes[0].right = 2;
        bvh.nodes[0].num_triangles = 4;
        bvh.nodes[1].num_triangles = 2;
        bvh.nodes[2].triangle_idx = 2;
        bvh.nodes[2].num_triangles = 2;
        for (BVH::Node& node : bvh.nodes)
            for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i)
                node.aabb.extend(bvh.triangle_aabb(bvh.triangle_indices[size_t(i)]));
    };
    return { std::make_shared<const BVH>(std::make_shared<const TriangleSoup>(soup), builder), upper, lower };
}

} // namespace

namespace {

// The two-leaf tree with a ray from above or below that meets both squares, and what the
// test's messages say of it.
struct TwoLeafRay {
    TwoLeaves tree;
    Ray ray;
    int nearer_leaf;
    std::string where;
};

std::vector<TwoLeafRay> two_leaf_rays()
{
    std::vector<TwoLeafRay> cases;
    for (bool upper_left : { true, false })
        for (float direction : { -1.0f, 1.0f }) {
            TwoLeafRay c { two_leaves(upper_left), {}, 0, "" };
            c.ray.origin = glm::vec3(0.3f, 0.6f, direction < 0 ? 5.0f : -7.0f);
            c.ray.direction = glm::vec3(0.0f, 0.0f, direction);
            const bool from_above = direction < 0;
            c.nearer_leaf = from_above ? c.tree.upper_leaf : c.tree.lower_leaf;
            c.where = std::string("the square at z = 0 is the ") + (upper_left ? "left" : "right")
                + " child, the ray comes from " + (from_above ? "above" : "below")
                + " and meets the square at z = " + (from_above ? "0" : "-2") + " first";
            cases.push_back(std::move(c));
        }
    return cases;
}

} // namespace

TEST(Task2b, DescendsIntoTheNearerChildFirst)
{
    // The order alone: of the two leaves, the one whose box the ray enters first is tested
    // first (whether the other is then skipped is the next test's).
    for (const TwoLeafRay& c : two_leaf_rays()) {
        cglib::TraversalRecorder recorder(*c.tree.bvh, cglib::TraversalRecorder::Mode::Events);
        Intersection isect;
        bool hit = false;
        {
            const cglib::RecorderScope scope(recorder);
            hit = recursive(*c.tree.bvh, c.ray, &isect);
        }
        ASSERT_TRUE(hit) << c.where;
        // A leaf by its range of triangles, which also tells a copied node.
        const int nearer_range = c.tree.bvh->nodes[size_t(c.nearer_leaf)].triangle_idx;
        int first_range = -1;
        for (const cglib::TraceEvent& event : recorder.events())
            if (event.kind == cglib::TraceEvent::Kind::LeafTest) {
                first_range = event.triangle_idx;
                break;
            }
        ASSERT_NE(first_range, -1) << c.where << ": no leaf was tested";
        EXPECT_EQ(first_range, nearer_range)
            << c.where << ": the first leaf tested was the farther child; the nearer child (node " << c.nearer_leaf
            << ", whose box the ray enters first) must be searched first";
    }
}

TEST(Task2b, SkipsTheFartherChildBehindTheHit)
{
    // Pruning: the nearer child's hit at t = 5 lies before the farther child's box begins
    // (t = 7), so only the nearer leaf may be tested.
    for (const TwoLeafRay& c : two_leaf_rays()) {
        Intersection isect;
        LeafCounting counting(*c.tree.bvh);
        const bool hit = recursive(*c.tree.bvh, c.ray, &isect);
        counting.finish_ray();
        ASSERT_TRUE(hit) << c.where;
        EXPECT_EQ(isect.t, 5.0f) << c.where;
        EXPECT_EQ(isect.triangle / 2, c.nearer_leaf == c.tree.upper_leaf ? 0 : 1)
            << c.where << ": hit triangle " << isect.triangle;
        EXPECT_EQ(counting.leaves(), 1) << c.where << ": " << counting.leaves()
                                        << " leaves tested; the hit at t = 5 in the nearer child lies before the "
                                        << "farther child's box begins (t = 7), so the farther child need not be "
                                        << "searched: skip a child whose box begins behind the nearest hit so far";
    }
}

TEST(Task2b, SearchesTheFartherChildWhenItsBoxBeginsBeforeTheHit)
{
    // Children may overlap: the nearer child's box (a slanted triangle from z = 0 down to
    // z = -4) is entered first, but its hit (z = -3) lies behind the start of the other
    // child's box, whose triangle (z = -1) is nearer.
    TriangleSoup soup;
    cglib_test::add_triangle(soup, { 0, 0, 0 }, { 4, 0, -4 }, { 0, 4, 0 }); // z = -x
    cglib_test::add_triangle(soup, { 2, 0, -1 }, { 4, 0, -1 }, { 3, 4, -1 }); // z = -1
    auto builder = [](BVH& bvh) {
        bvh.nodes.assign(3, BVH::Node {});
        bvh.nodes[0].left = 1;
        bvh.nodes[0].right = 2;
        bvh.nodes[0].num_triangles = 2;
        bvh.nodes[1].num_triangles = 1;
        bvh.nodes[2].triangle_idx = 1;
        bvh.nodes[2].num_triangles = 1;
        for (BVH::Node& node : bvh.nodes)
            for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i)
                node.aabb.extend(bvh.triangle_aabb(bvh.triangle_indices[size_t(i)]));
    };
    const BVH bvh(std::make_shared<const TriangleSoup>(soup), builder);
    Ray ray;
    ray.origin = glm::vec3(3.0f, 0.5f, 5.0f);
    ray.direction = glm::vec3(0.0f, 0.0f, -1.0f);
    Intersection isect;
    ASSERT_TRUE(recursive(bvh, ray, &isect)) << "the ray hits both triangles";
    EXPECT_EQ(isect.triangle, 1) << "hit triangle " << isect.triangle << " at t " << isect.t
                                 << "; the nearest hit is triangle 1 at t 6, in the child whose box is entered second";
    EXPECT_EQ(isect.t, 6.0f);
}
