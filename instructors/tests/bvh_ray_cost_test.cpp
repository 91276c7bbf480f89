// The cost of single rays through a BVH (cglib/jobs/bvh_ray_cost.h), as the viewer's BVH
// panel plots it: which rays are sampled, and what is counted per ray.
#include "bvh_build.h"
#include "bvh_meshes.h"

#include <cglib/jobs/bvh_ray_cost.h>
#include <cglib/rt/camera.h>
#include <cglib/rt/renderer.h>
#if CGLIB_INSTRUCTOR_EDITION
#include <cglib/methods/bvh_traversal.h>
#endif

#include <gtest/gtest.h>

#include <array>
#include <set>

using namespace cglib_test;

namespace {

const cglib::Camera camera(glm::vec3(0.0f, 0.0f, 4.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f), 45.0f, 160, 90);

std::array<float, 3> key(const Ray& ray)
{
    return { ray.direction.x, ray.direction.y, ray.direction.z };
}

// The directions of the camera's rays through every pixel centre.
const std::set<std::array<float, 3>>& pixel_centre_rays()
{
    static const std::set<std::array<float, 3>> rays = [] {
        std::set<std::array<float, 3>> all;
        for (int y = 0; y < 90; ++y)
            for (int x = 0; x < 160; ++x)
                all.insert(key(camera.ray(float(x) + 0.5f, float(y) + 0.5f)));
        return all;
    }();
    return rays;
}

} // namespace

TEST(BvhRayCost, SampledRaysAreCameraRaysThroughPixelCentresSpreadOverThePicture)
{
    for (int max_rays : { 1, 7, 100, 14400, 100000 }) {
        const std::vector<Ray> rays = cglib::jobs::sample_primary_rays(camera, max_rays);
        ASSERT_FALSE(rays.empty()) << max_rays;
        EXPECT_LE(int(rays.size()), std::max(max_rays, 1)) << max_rays;
        EXPECT_LE(rays.size(), size_t(160 * 90)) << max_rays;
        // Every ray is the camera's ray through the centre of some pixel.
        for (const Ray& ray : rays)
            ASSERT_EQ(pixel_centre_rays().count(key(ray)), 1u) << max_rays << " rays: a ray through no pixel centre";
    }
    // A grid over the whole picture: the first and last rays lie in opposite quarters.
    const std::vector<Ray> rays = cglib::jobs::sample_primary_rays(camera, 400);
    EXPECT_LT(rays.front().direction.x, 0.0f);
    EXPECT_GT(rays.front().direction.y, 0.0f);
    EXPECT_GT(rays.back().direction.x, 0.0f);
    EXPECT_LT(rays.back().direction.y, 0.0f);
}

TEST(BvhRayCost, CountsTheBoxTestsOfEveryRayAndATimeForEach)
{
    const BVH bvh = make_bvh(sphere(24, 48));
    const std::vector<Ray> rays = cglib::jobs::sample_primary_rays(camera, 500);
    const cglib::jobs::RayCosts costs = cglib::jobs::measure_ray_costs(bvh, BvhConfig {}, rays);
    ASSERT_EQ(costs.nanoseconds.size(), rays.size());
    ASSERT_EQ(costs.box_tests.size(), rays.size());
    for (size_t i = 0; i < rays.size(); ++i) {
        EXPECT_GE(costs.nanoseconds[i], 0.0f) << "ray " << i;
#if CGLIB_INSTRUCTOR_EDITION
        cglib::TraversalCounters counters;
        Intersection isect;
        cglib::intersect_nearest(bvh, rays[i], &isect, &counters);
        EXPECT_EQ(costs.box_tests[i], float(counters.box_tests)) << "ray " << i;
#else
        EXPECT_EQ(costs.box_tests[i], float(cglib::count_aabb_intersections(bvh, rays[i]))) << "ray " << i;
#endif
    }
    EXPECT_GT(costs.mean_box_tests(), 0.0);
}

TEST(BvhRayCost, StopsWhenCancelled)
{
    const BVH bvh = make_bvh(sphere(8, 16));
    const std::atomic<bool> cancelled { true };
    const cglib::jobs::RayCosts costs
        = cglib::jobs::measure_ray_costs(bvh, BvhConfig {}, cglib::jobs::sample_primary_rays(camera, 100), &cancelled);
    EXPECT_TRUE(costs.nanoseconds.empty());
    EXPECT_TRUE(costs.box_tests.empty());
}
