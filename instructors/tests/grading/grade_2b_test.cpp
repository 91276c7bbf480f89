// Instructors only, not shipped. Task 2b on trees the framework makes (its SAH builder, and
// the stored reference median trees), never on the students' build:
//  - the sheet's order: over many rays, intersect_recursive may test no more triangles than
//    the framework's iterative nearer-first traversal (the same visiting rule) but for a
//    small allowance for ties; a farther-first traversal tests about half as many again;
//  - the nearest hit on SAH trees of other shapes (leaves of 1 and 4 triangles) against
//    a brute force, and in the hall against the framework's traversal.
#include "sheet_support.h"

#include <cglib/methods/bvh_sah_builder.h>
#include <cglib/methods/bvh_traversal.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/scene_file.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

using namespace sheet;
using cglib::TriangleIntersector;
using cglib_test::TestRay;

namespace {

struct NamedTree {
    std::string name;
    std::shared_ptr<const BVH> bvh;
};

bool recursive(const BVH& bvh, const Ray& ray, Intersection* isect)
{
    return bvh.intersect_recursive(ray, isect, 0);
}

} // namespace

TEST(Grade2b, NearerChildFirst)
{
    // The framework's traversal visits nodes by the same rule as the sheet's recursion:
    // both children tested against the nearest hit so far, the nearer one (left on a tie)
    // searched first, the other only if its box begins before the nearest hit by then. So
    // a correct intersect_recursive tests the same leaves; the allowance covers solutions
    // that order equal entry distances the other way.
    std::vector<NamedTree> trees;
    const auto sphere = std::make_shared<const TriangleSoup>(cglib_test::sphere(64, 128));
    for (int leaf : { 4, 8 })
        trees.push_back({ "sphere 64x128, SAH leaves <= " + std::to_string(leaf),
            std::make_shared<const BVH>(sphere, cglib::sah_builder(leaf)) });
    for (const NamedMesh& mesh : data_meshes())
        if (mesh.name == "box" || mesh.name == "layers") // closed or stacked: the far child is mostly hidden
            trees.push_back({ mesh.name + ", the reference's median tree", stored_bvh(mesh) });
    for (const NamedTree& tree : trees) {
        const std::vector<TestRay> rays = cglib_test::test_rays(tree.bvh->soup(), 20000, 5);
        cglib::TraversalCounters nearer, farther;
        LeafCounting counting(*tree.bvh);
        for (const TestRay& test : rays) {
            Intersection a, b, c;
            cglib::intersect_nearest(*tree.bvh, test.ray, &a, &nearer, cglib::ChildOrder::NearerFirst);
            cglib::intersect_nearest(*tree.bvh, test.ray, &b, &farther, cglib::ChildOrder::FartherFirst);
            recursive(*tree.bvh, test.ray, &c);
            counting.finish_ray();
        }
        const long long tested = counting.triangles();
        const double allowance = 0.01 * double(nearer.triangle_tests) + 64.0;
        auto ratio_of = [&](long long count) {
            char text[16];
            std::snprintf(text, sizeof text, "%.2f", double(count) / double(nearer.triangle_tests));
            return std::string(text);
        };
        EXPECT_LE(double(tested), double(nearer.triangle_tests) + allowance)
            << tree.name << ": over " << rays.size() << " rays intersect_recursive tested " << tested
            << " triangles in " << counting.leaves() << " distinct leaves, " << ratio_of(tested)
            << " times as many as a traversal that descends into the nearer child first (" << nearer.triangle_tests
            << "; farther child first: " << farther.triangle_tests << ", " << ratio_of(farther.triangle_tests)
            << " times). "
            << (tested * 2 >= nearer.triangle_tests + farther.triangle_tests
                       ? "That is as many as descending into the farther child first: "
                       : "")
            << "descend into the child whose box the ray enters first, and into the other only if its box begins "
               "before the nearest hit found so far";
        // The ray set must make the order matter, or the comparison proves nothing.
        EXPECT_GT(double(farther.triangle_tests), 1.2 * double(nearer.triangle_tests)) << tree.name;
    }
}

TEST(Grade2b, FindsTheNearestHitOnSahTrees)
{
    const std::vector<std::pair<std::string, TriangleSoup>> meshes = {
        { "random 600", cglib_test::random_triangles(600, 1) },
        { "sphere 12x24", cglib_test::sphere(12, 24) },
        { "grid 12x12", cglib_test::grid(12) },
        { "same centre 300", cglib_test::same_centre(300, 2) },
        { "degenerate 200", cglib_test::degenerate(200, 3) },
    };
    for (const auto& [name, mesh] : meshes) {
        const auto soup = std::make_shared<const TriangleSoup>(mesh);
        const std::vector<TestRay> rays = cglib_test::test_rays(*soup, 3000, 17);
        for (TriangleIntersector intersector : { TriangleIntersector::Watertight, TriangleIntersector::MollerTrumbore })
            for (int leaf : { 1, 4 }) {
                const BVH bvh(soup, cglib::sah_builder(leaf), intersector);
                const std::string where = name + ", SAH leaves <= " + std::to_string(leaf) + ", "
                    + (intersector == TriangleIntersector::Watertight ? "watertight" : "Moller-Trumbore");
                for (size_t i = 0; i < rays.size(); ++i) {
                    Intersection expected, isect;
                    const bool expected_hit = brute_force(*soup, rays[i].ray, intersector, &expected);
                    const bool hit = recursive(bvh, rays[i].ray, &isect);
                    ASSERT_TRUE(same_hit(*soup, intersector, rays[i].ray, expected_hit, expected, hit, isect))
                        << where << ": " << describe(rays[i], int(i));
                }
            }
    }
}

TEST(Grade2b, AgreesWithTheFrameworkInTheHall)
{
    const auto soup = std::make_shared<const TriangleSoup>(
        cglib::load_scene(std::string(CGLIB_GRADING_ASSETS_DIR) + "/scenes/hall.glb").soup);
    const BVH bvh(soup, cglib::sah_builder(4));
    const std::vector<TestRay> rays = cglib_test::test_rays(*soup, 20000, 23);
    int hits = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        Intersection expected, isect;
        const bool expected_hit = cglib::intersect_nearest(bvh, rays[i].ray, &expected);
        const bool hit = recursive(bvh, rays[i].ray, &isect);
        hits += hit;
        ASSERT_TRUE(same_hit(*soup, bvh.intersector(), rays[i].ray, expected_hit, expected, hit, isect))
            << "hall.glb, SAH leaves <= 4: " << describe(rays[i], int(i));
    }
    EXPECT_GT(hits, 2000) << "too few hits to prove anything";
}
