// BVH traversal: every query against a brute-force scan over all triangles, on 100,000
// rays per mesh (random, from inside, axis-parallel, grazing edges and vertices).
#include "bvh_build.h"
#include "bvh_meshes.h"

#include <cglib/rt/bvh.h>
#include <cglib/rt/bvh_traversal.h>
#include <cglib/rt/renderer.h>
#include <cglib/rt/triangle_intersection.h>

#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace cglib_test;

namespace {

// The main comparison (iterative traversal, both intersectors) runs 100,000 rays per mesh;
// the other queries, which share all but their traversal loop, a quarter of that, to keep
// the suite fast.
constexpr int rays_per_mesh = 100000;
constexpr int rays_per_mesh_other_queries = 25000;

struct NamedSoup {
    std::string name;
    TriangleSoup soup;
};

// Moderate sizes: the brute-force oracle costs rays x triangles tests per configuration.
const std::vector<NamedSoup>& meshes()
{
    static const std::vector<NamedSoup> all = {
        {"random 600", random_triangles(600, 1)},
        {"sphere 12x24", sphere(12, 24)},
        {"grid 12x12", grid(12)},
        {"same centre 300", same_centre(300, 2)},
        {"degenerate 200", degenerate(200, 3)},
    };
    return all;
}

// The nearest hit over all triangles with the same ray-triangle test the BVH uses.
bool brute_force(const TriangleSoup& soup, const Ray& ray, TriangleIntersector intersector, Intersection* isect)
{
    const cglib::WatertightRay watertight(ray);
    bool found = false;
    float t_max = ray.tmax;
    for (size_t t = 0; t < soup.num_triangles(); ++t) {
        const glm::vec3* v = &soup.vertices[3 * t];
        cglib::TriangleHit hit;
        const bool hits = intersector == TriangleIntersector::Watertight
                              ? cglib::intersect_watertight(watertight, v[0], v[1], v[2], ray.tmin, t_max, &hit)
                              : cglib::intersect_moller_trumbore(ray, v[0], v[1], v[2], ray.tmin, t_max, &hit);
        if (hits && (!found || hit.t < t_max)) {
            found = true;
            t_max = hit.t;
            *isect = {hit.t, static_cast<int>(t), hit.u, hit.v};
        }
    }
    return found;
}

std::string describe(const TestRay& test, int index)
{
    std::ostringstream out;
    out.precision(9);
    out << test.kind << " ray " << index << " origin (" << test.ray.origin.x << ", " << test.ray.origin.y << ", "
        << test.ray.origin.z << ") direction (" << test.ray.direction.x << ", " << test.ray.direction.y << ", "
        << test.ray.direction.z << ") t in [" << test.ray.tmin << ", " << test.ray.tmax << "]";
    return out.str();
}

// The mesh's test rays; every 8th has a finite tmax and every 16th a positive tmin, so that
// the interval limits are exercised.
std::vector<TestRay> rays_for(const TriangleSoup& soup, int count, unsigned seed)
{
    std::vector<TestRay> rays = test_rays(soup, count, seed);
    const auto [lo, hi] = bounds(soup);
    const float size = glm::length(hi - lo);
    for (size_t i = 0; i < rays.size(); ++i) {
        if (i % 8 == 5)
            rays[i].ray.tmax = size * float((i * 7919) % 1000) / 1000.0f;
        if (i % 16 == 3)
            rays[i].ray.tmin = size * float((i * 104729) % 1000) / 2000.0f;
    }
    return rays;
}

using cglib::jobs::builder_name;
using cglib::jobs::intersector_name;

// Two triangles through which a ray passes at a shared edge or vertex are hit at the same
// distance in exact arithmetic, but each triangle test rounds its own t, a few ulps apart;
// a BVH may then legitimately return either. Farther than this relative margin is no tie.
constexpr float tie_margin = 0x1p-18f;

// Runs `query(bvh, ray, &isect)` on every mesh, both builders and the given intersectors
// against the brute force and fails naming the first mismatching ray of each configuration.
template <class Query>
void expect_equals_brute_force(int ray_count, std::vector<TriangleIntersector> intersectors, const Query& query)
{
    for (const NamedSoup& mesh : meshes()) {
        const std::vector<TestRay> rays = rays_for(mesh.soup, ray_count, 17);
        for (TriangleIntersector intersector : intersectors) {
            std::vector<Intersection> expected(rays.size());
            std::vector<char> expected_hit(rays.size());
            for (size_t i = 0; i < rays.size(); ++i)
                expected_hit[i] = brute_force(mesh.soup, rays[i].ray, intersector, &expected[i]);
            for (BvhBuildMethod builder : {BvhBuildMethod::Median, BvhBuildMethod::SAH}) {
                BvhConfig config;
                config.builder = builder;
                config.intersector = intersector;
                const BVH bvh = make_bvh(mesh.soup, config);
                const std::string where =
                    mesh.name + ", " + builder_name(builder) + ", " + intersector_name(intersector) + ": ";
                int hits = 0;
                for (size_t i = 0; i < rays.size(); ++i) {
                    Intersection isect;
                    const bool hit = query(bvh, rays[i].ray, &isect);
                    hits += hit;
                    ASSERT_EQ(hit, bool(expected_hit[i])) << where << describe(rays[i], int(i));
                    if (!hit)
                        continue;
                    const Intersection& want = expected[i];
                    if (isect.triangle == want.triangle) {
                        ASSERT_EQ(isect.t, want.t) << where << describe(rays[i], int(i));
                        ASSERT_EQ(isect.u, want.u) << where << describe(rays[i], int(i));
                        ASSERT_EQ(isect.v, want.v) << where << describe(rays[i], int(i));
                        continue;
                    }
                    // Another triangle: it must be a real hit of the ray at the reported t,
                    // and a tie with the nearest one.
                    ASSERT_GE(isect.triangle, 0) << where << describe(rays[i], int(i));
                    ASSERT_LT(size_t(isect.triangle), mesh.soup.num_triangles()) << where << describe(rays[i], int(i));
                    TriangleSoup single;
                    single.vertices.assign(mesh.soup.vertices.begin() + 3 * isect.triangle,
                                           mesh.soup.vertices.begin() + 3 * isect.triangle + 3);
                    Intersection own;
                    ASSERT_TRUE(brute_force(single, rays[i].ray, intersector, &own)) << where << describe(rays[i], int(i));
                    ASSERT_EQ(own.t, isect.t) << where << describe(rays[i], int(i));
                    ASSERT_LE(isect.t - want.t, tie_margin * std::abs(want.t))
                        << where << describe(rays[i], int(i)) << ": triangle " << isect.triangle << " at t "
                        << isect.t << " instead of triangle " << want.triangle << " at t " << want.t;
                }
                // The ray set must exercise both outcomes, or the comparison proves little.
                if (mesh.name.rfind("degenerate", 0) != 0) {
                    EXPECT_GT(hits, ray_count / 10) << where << "too few hits";
                    EXPECT_LT(hits, ray_count - ray_count / 10) << where << "too few misses";
                }
            }
        }
    }
}

const std::vector<TriangleIntersector> both_intersectors = {TriangleIntersector::Watertight,
                                                            TriangleIntersector::MollerTrumbore};

} // namespace

TEST(BvhTraversal, IterativeEqualsBruteForce)
{
    expect_equals_brute_force(rays_per_mesh, both_intersectors, [](const BVH& bvh, const Ray& ray, Intersection* isect) {
        return cglib::intersect_nearest(bvh, ray, isect);
    });
}

TEST(BvhTraversal, RecursiveEqualsBruteForce)
{
    // The job layer's query runs the sheet's intersect_recursive from the root; calling it
    // directly must give the same.
    expect_equals_brute_force(rays_per_mesh_other_queries, both_intersectors,
                              [](const BVH& bvh, const Ray& ray, Intersection* isect) {
                                  const bool hit = cglib::jobs::intersect_by_recursion(bvh, ray, isect);
                                  Intersection direct;
                                  const bool direct_hit = bvh.intersect_recursive(ray, &direct, 0);
                                  EXPECT_EQ(direct_hit, hit);
                                  if (hit && direct_hit) {
                                      EXPECT_EQ(direct.triangle, isect->triangle);
                                  }
                                  return hit;
                              });
}

TEST(BvhTraversal, FartherFirstFindsTheSameHits)
{
    expect_equals_brute_force(rays_per_mesh_other_queries, {TriangleIntersector::Watertight},
                              [](const BVH& bvh, const Ray& ray, Intersection* isect) {
                                  cglib::TraversalCounters counters;
                                  return cglib::intersect_nearest(bvh, ray, isect, &counters,
                                                                  cglib::ChildOrder::FartherFirst);
                              });
}

TEST(BvhTraversal, OccludedEqualsBruteForceAnyHit)
{
    // A hit anywhere in [tmin, tmax] exists exactly when the brute force finds a nearest one.
    expect_equals_brute_force(rays_per_mesh_other_queries, {TriangleIntersector::Watertight},
                              [](const BVH& bvh, const Ray& ray, Intersection* isect) {
                                  const bool occluded = cglib::intersect_any(bvh, ray);
                                  Intersection nearest;
                                  const bool hit = cglib::intersect_nearest(bvh, ray, &nearest);
                                  EXPECT_EQ(occluded, hit);
                                  *isect = nearest;
                                  return occluded;
                              });
}

TEST(BvhTraversal, NearerFirstVisitsFewerNodesThanFartherFirst)
{
    // On a closed sphere seen from outside the far child is mostly behind the first hit,
    // so nearer-first skips it; over many rays it must visit clearly fewer nodes.
    const TriangleSoup soup = sphere(64, 128);
    for (BvhBuildMethod builder : {BvhBuildMethod::Median, BvhBuildMethod::SAH}) {
        BvhConfig config;
        config.builder = builder;
        const BVH bvh = make_bvh(soup, config);
        cglib::TraversalCounters nearer, farther;
        const std::vector<TestRay> rays = test_rays(soup, 20000, 5);
        for (const TestRay& test : rays) {
            if (std::string(test.kind) != "random")
                continue;
            Intersection a, b;
            cglib::intersect_nearest(bvh, test.ray, &a, &nearer, cglib::ChildOrder::NearerFirst);
            cglib::intersect_nearest(bvh, test.ray, &b, &farther, cglib::ChildOrder::FartherFirst);
        }
        EXPECT_LT(nearer.nodes_visited, farther.nodes_visited * 0.8)
            << builder_name(builder) << ": nearer-first " << nearer.nodes_visited << " nodes, farther-first "
            << farther.nodes_visited;
        EXPECT_LT(nearer.triangle_tests, farther.triangle_tests) << builder_name(builder);
    }
}

TEST(BvhTraversal, EmptySoupHitsNothing)
{
    const TriangleSoup soup;
    const BVH bvh = make_bvh(soup);
    EXPECT_TRUE(bvh.nodes.empty());
    Ray ray;
    Intersection isect;
    EXPECT_FALSE(cglib::intersect_nearest(bvh, ray, &isect));
    EXPECT_FALSE(cglib::jobs::intersect_by_recursion(bvh, ray, &isect));
    EXPECT_FALSE(cglib::intersect_any(bvh, ray));
    EXPECT_EQ(cglib::count_aabb_intersections(bvh, ray), 0);
}

TEST(BvhTraversal, InvalidRaysHitNothingAndLeaveTheIntersection)
{
    const TriangleSoup soup = grid(4);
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
    for (BvhTraversal traversal : {BvhTraversal::Iterative, BvhTraversal::Recursive}) {
        BvhConfig config;
        config.traversal = traversal;
        const BVH bvh = make_bvh(soup, config);
        for (size_t i = 0; i < rays.size(); ++i) {
            Intersection isect;
            isect.triangle = 12345;
            EXPECT_FALSE(nearest_hit(bvh, config, rays[i], &isect)) << "ray " << i;
            EXPECT_EQ(isect.triangle, 12345) << "ray " << i;
            EXPECT_FALSE(cglib::intersect_any(bvh, rays[i])) << "ray " << i;
        }
    }
}

TEST(BvhTraversal, CountAabbIntersectionsEqualsDoublePrecisionSlabTest)
{
    const TriangleSoup soup = random_triangles(1000, 9);
    const BVH bvh = make_bvh(soup);
    const std::vector<TestRay> rays = test_rays(soup, 2000, 11);
    for (size_t r = 0; r < rays.size(); ++r) {
        const Ray& ray = rays[r].ray;
        int expected = 0, grazing = 0;
        for (const BVH::Node& node : bvh.nodes) {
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
        const int count = cglib::count_aabb_intersections(bvh, ray);
        ASSERT_LE(std::abs(count - expected), grazing) << describe(rays[r], int(r));
    }
}

namespace {

// A ray-triangle hit in double precision: t and the three barycentric weights.
struct ExactHit {
    double t = std::numeric_limits<double>::infinity();
    double weights[3] = {0.0, 0.0, 0.0};
    int triangle = -1;
};

bool exact_hit(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
               ExactHit* hit)
{
    const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0)
        return false;
    const glm::dvec3 s = o - a, q = glm::cross(s, e1);
    const double u = glm::dot(s, p) / det, v = glm::dot(d, q) / det, t = glm::dot(e2, q) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0 || t < 0.0)
        return false;
    hit->t = t;
    hit->weights[0] = 1.0 - u - v;
    hit->weights[1] = u;
    hit->weights[2] = v;
    return true;
}

// Rounds every coordinate to a multiple of 1/64: such meshes and origins move by 1e5
// without rounding (floats near 1e5 are spaced 1/128 apart).
TriangleSoup on_64th_grid(TriangleSoup soup)
{
    for (glm::vec3& v : soup.vertices)
        v = glm::round(v * 64.0f) / 64.0f;
    return soup;
}

} // namespace

TEST(BvhTraversal, HitsAreInvariantUnderScalingAndTranslation)
{
    // Against a double-precision brute force in the original frame: for every ray that
    // does not graze an edge (all barycentric weights of the nearest hit >= 1e-4, the next
    // hit or a miss more than 1e-4 of t away) the transformed scene must give the same
    // hit or miss and the same triangle.
    const std::vector<NamedSoup> scenes = {
        {"random 600", on_64th_grid(transformed(random_triangles(600, 21), 64.0f, glm::vec3(0.0f)))},
        {"sphere 16x32", on_64th_grid(sphere(16, 32, glm::vec3(32.0f), 20.0f))},
    };
    struct Transform {
        const char* name;
        float scale;
        glm::vec3 offset;
    };
    const Transform transforms[] = {{"identity", 1.0f, glm::vec3(0.0f)},
                                    {"scaled by 1e-4", 1e-4f, glm::vec3(0.0f)},
                                    {"scaled by 1e4", 1e4f, glm::vec3(0.0f)},
                                    {"moved by 1e5", 1.0f, glm::vec3(1e5f, -1e5f, 1e5f)}};
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    for (const NamedSoup& scene : scenes) {
        std::vector<Ray> rays(20000);
        std::vector<ExactHit> expected(rays.size());
        std::vector<char> clear(rays.size(), 0);
        int clear_count = 0;
        for (size_t r = 0; r < rays.size(); ++r) {
            Ray& ray = rays[r];
            ray.origin = glm::round(draw_vec3([&] { return unit(rng); }) * 128.0f * 64.0f - 32.0f * 64.0f) / 64.0f;
            // Half the rays aim at the mesh so that there are many hits.
            const glm::vec3 target = scene.soup.vertices[rng() % scene.soup.vertices.size()];
            ray.direction = r % 2 ? glm::normalize(draw_vec3([&] { return normal(rng); }))
                                  : glm::normalize(target + draw_vec3([&] { return normal(rng); }) - ray.origin);
            ExactHit nearest, second;
            for (size_t t = 0; t < scene.soup.num_triangles(); ++t) {
                ExactHit hit;
                const glm::vec3* v = &scene.soup.vertices[3 * t];
                if (!exact_hit(ray.origin, ray.direction, v[0], v[1], v[2], &hit))
                    continue;
                hit.triangle = int(t);
                if (hit.t < nearest.t) {
                    second = nearest;
                    nearest = hit;
                } else if (hit.t < second.t) {
                    second = hit;
                }
            }
            expected[r] = nearest;
            const bool miss = nearest.triangle < 0;
            const double min_weight = std::min({nearest.weights[0], nearest.weights[1], nearest.weights[2]});
            clear[r] = miss || (min_weight >= 1e-4 && second.t - nearest.t > 1e-4 * nearest.t && nearest.t > 1e-3);
            clear_count += clear[r];
        }
        ASSERT_GT(clear_count, int(rays.size()) / 2) << scene.name << ": too few clear rays to prove anything";
        for (const Transform& transform : transforms) {
            const TriangleSoup moved = transformed(scene.soup, transform.scale, transform.offset);
            for (BvhBuildMethod builder : {BvhBuildMethod::Median, BvhBuildMethod::SAH})
                for (TriangleIntersector intersector : both_intersectors) {
                    BvhConfig config;
                    config.builder = builder;
                    config.intersector = intersector;
                    const BVH bvh = make_bvh(moved, config);
                    int hits = 0;
                    for (size_t r = 0; r < rays.size(); ++r) {
                        if (!clear[r])
                            continue;
                        Ray ray = rays[r];
                        ray.origin = ray.origin * transform.scale + transform.offset;
                        Intersection isect;
                        const bool hit = cglib::intersect_nearest(bvh, ray, &isect);
                        hits += hit;
                        const std::string where = scene.name + " " + transform.name + ", " + builder_name(builder) +
                                                  ", " + intersector_name(intersector) + ": ray " + std::to_string(r);
                        ASSERT_EQ(hit, expected[r].triangle >= 0) << where;
                        if (hit) {
                            ASSERT_EQ(isect.triangle, expected[r].triangle) << where;
                        }
                    }
                    EXPECT_GT(hits, clear_count / 10) << scene.name << " " << transform.name << ": too few hits";
                }
        }
    }
}
