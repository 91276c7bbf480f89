// Instructors only: cglib::count_aabb_intersections, the sheet's "AABB Intersection Count"
// mode (every node box a ray meets), against a double-precision slab test written here, on
// an SAH tree and the reference's stored median trees.
#include "sheet_support.h"

#include <cglib/methods/bvh_sah_builder.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/renderer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace sheet;

TEST(CountAabbIntersections, EqualsDoublePrecisionSlabTest)
{
    std::vector<std::pair<std::string, std::shared_ptr<const BVH>>> bvhs = { { "random 1000, SAH leaves <= 4",
        std::make_shared<const BVH>(
            std::make_shared<const TriangleSoup>(cglib_test::random_triangles(1000, 9)), cglib::sah_builder(4)) } };
    for (const NamedMesh& mesh : data_meshes())
        bvhs.emplace_back(mesh.name + ", the reference's median tree", stored_bvh(mesh));
    for (const auto& [name, bvh] : bvhs) {
        const std::vector<cglib_test::TestRay> rays = cglib_test::test_rays(bvh->soup(), 2000, 11);
        for (size_t r = 0; r < rays.size(); ++r) {
            const Ray& ray = rays[r].ray;
            int expected = 0, grazing = 0;
            for (const BVH::Node& node : bvh->nodes) {
                double t_near = ray.tmin, t_far = ray.tmax;
                bool parallel_outside = false;
                for (int a = 0; a < 3; ++a) {
                    const double o = ray.origin[a], d = ray.direction[a];
                    if (d == 0.0) {
                        parallel_outside |= o < node.aabb.min[a] || o > node.aabb.max[a];
                        continue;
                    }
                    double t0 = (node.aabb.min[a] - o) / d, t1 = (node.aabb.max[a] - o) / d;
                    if (t0 > t1)
                        std::swap(t0, t1);
                    t_near = std::max(t_near, t0);
                    t_far = std::min(t_far, t1);
                }
                const bool hit = !parallel_outside && t_near <= t_far;
                expected += hit;
                // Within float rounding of touching: either answer is right.
                grazing += !parallel_outside && std::abs(t_far - t_near) <= 1e-5 * std::max(1.0, std::abs(t_far));
            }
            const int count = cglib::count_aabb_intersections(*bvh, ray);
            ASSERT_LE(std::abs(count - expected), grazing) << name << ": " << describe(rays[r], int(r));
        }
    }
}

TEST(CountAabbIntersections, EmptySoupCountsNothing)
{
    const BVH bvh(std::make_shared<const TriangleSoup>(), cglib::sah_builder(4));
    EXPECT_EQ(cglib::count_aabb_intersections(bvh, Ray {}), 0);
}
