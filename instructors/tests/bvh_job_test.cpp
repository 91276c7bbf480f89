// The job layer's BVH queries and checks (cglib/jobs/bvh_job.h): the sheet's recursion as a
// query from the root, which also turns away invalid rays and empty trees before the
// students' code sees them, and the check of a BvhConfig. Linked with the exercise (the
// job layer calls it); the trees are the framework's SAH trees.
#include "bvh_build.h"
#include "sheet_support.h"

#include <cglib/jobs/bvh_job.h>
#include <cglib/methods/bvh_sah_builder.h>
#include <cglib/rt/bvh.h>

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

using namespace cglib_test;

TEST(BvhJob, RecursionQueryIsTheDirectCallFromTheRoot)
{
    const auto soup = std::make_shared<const TriangleSoup>(random_triangles(600, 1));
    const BVH bvh(soup, cglib::sah_builder(4));
    const std::vector<TestRay> rays = test_rays(*soup, 5000, 3);
    for (size_t i = 0; i < rays.size(); ++i) {
        Intersection by_query, direct;
        const bool hit = cglib::jobs::intersect_by_recursion(bvh, rays[i].ray, &by_query);
        const bool direct_hit = bvh.intersect_recursive(rays[i].ray, &direct, 0);
        ASSERT_EQ(hit, direct_hit) << sheet::describe(rays[i], int(i));
        if (hit) {
            ASSERT_EQ(by_query.triangle, direct.triangle) << sheet::describe(rays[i], int(i));
            ASSERT_EQ(by_query.t, direct.t) << sheet::describe(rays[i], int(i));
        }
    }
}

TEST(BvhJob, EmptySoupHitsNothing)
{
    const BVH bvh(std::make_shared<const TriangleSoup>(), cglib::sah_builder(4));
    Intersection isect;
    EXPECT_FALSE(cglib::jobs::intersect_by_recursion(bvh, Ray {}, &isect));
}

TEST(BvhJob, InvalidRaysHitNothingAndLeaveTheIntersection)
{
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<Ray> rays(6);
    for (Ray& ray : rays) {
        ray.origin = glm::vec3(1.5f, 1.5f, 1.0f);
        ray.direction = glm::vec3(0.0f, 0.0f, -1.0f);
    }
    rays[0].direction = glm::vec3(0.0f);
    rays[1].direction.z = nan;
    rays[2].origin.x = nan;
    rays[3].origin.y = inf;
    rays[4].tmin = 2.0f; // tmin > tmax
    rays[4].tmax = 1.5f;
    rays[5].tmax = nan;
    const BVH bvh(std::make_shared<const TriangleSoup>(grid(4)), cglib::sah_builder(4));
    for (std::string traversal : { "iterative", "recursive" }) {
        BvhConfig config;
        config.traversal = traversal;
        for (size_t i = 0; i < rays.size(); ++i) {
            Intersection isect;
            isect.triangle = 12345;
            EXPECT_FALSE(nearest_hit(bvh, config, rays[i], &isect)) << traversal << " ray " << i;
            EXPECT_EQ(isect.triangle, 12345) << traversal << " ray " << i;
        }
    }
}

TEST(BvhJob, InvalidConfigIsRejected)
{
    const TriangleSoup soup = random_triangles(10, 1);
    BvhConfig config;
    config.max_triangles_in_leaf = 4; // the median builder is the sheet's: always 8
    EXPECT_THROW(cglib::jobs::check_bvh_config(config), std::invalid_argument);
    config.builder = "sah";
    EXPECT_NO_THROW(make_bvh(soup, config));
    config.max_triangles_in_leaf = 0;
    EXPECT_THROW(make_bvh(soup, config), std::invalid_argument);
    config.max_triangles_in_leaf = 256;
    EXPECT_THROW(make_bvh(soup, config), std::invalid_argument);
}
