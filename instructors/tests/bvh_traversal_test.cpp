// Instructors only: the framework's iterative and any-hit traversals (cglib::intersect_nearest
// and cglib::intersect_any, not in the students' package) against a brute-force scan over all
// triangles, on the SAH builder's trees and the reference's stored median trees, with rays
// from outside and inside, along the axes, grazing edges and vertices, with intervals.
#include "sheet_support.h"

#include <cglib/methods/bvh_sah_builder.h>
#include <cglib/methods/bvh_traversal.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/renderer.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace sheet;
using namespace cglib_test;
using cglib::TriangleIntersector;

namespace {

constexpr int rays_per_mesh = 100000;
constexpr int rays_per_mesh_other_queries = 25000;

const std::vector<NamedMesh>& meshes()
{
    static const std::vector<NamedMesh> all = [] {
        auto shared = [](TriangleSoup soup) { return std::make_shared<const TriangleSoup>(std::move(soup)); };
        return std::vector<NamedMesh> {
            { "random 600", shared(random_triangles(600, 1)) },
            { "sphere 12x24", shared(sphere(12, 24)) },
            { "grid 12x12", shared(grid(12)) },
            { "same centre 300", shared(same_centre(300, 2)) },
            { "degenerate 200", shared(degenerate(200, 3)) },
        };
    }();
    return all;
}

// The mesh's test rays; every 8th has a finite tmax and every 16th a positive tmin.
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

const char* intersector_name(TriangleIntersector intersector)
{
    return intersector == TriangleIntersector::Watertight ? "watertight" : "Moller-Trumbore";
}

// The trees of a mesh: SAH with leaves of at most 1 and 8 triangles.
std::vector<std::pair<std::string, std::shared_ptr<const BVH>>> trees(
    const NamedMesh& mesh, TriangleIntersector intersector)
{
    std::vector<std::pair<std::string, std::shared_ptr<const BVH>>> result;
    for (int leaf : { 1, 8 })
        result.emplace_back("SAH leaves <= " + std::to_string(leaf),
            std::make_shared<const BVH>(mesh.soup, cglib::sah_builder(leaf), intersector));
    return result;
}

// Runs `query(bvh, ray, &isect)` on every mesh (SAH trees) and every stored mesh (the
// reference's median trees) with the given intersectors against the brute force.
template <class Query>
void expect_equals_brute_force(int ray_count, std::vector<TriangleIntersector> intersectors, const Query& query)
{
    std::vector<NamedMesh> all = meshes();
    for (const NamedMesh& mesh : data_meshes())
        all.push_back(mesh);
    for (const NamedMesh& mesh : all) {
        // The stored meshes are larger: fewer rays keep the brute force's cost alike.
        const bool stored = std::any_of(
            data_meshes().begin(), data_meshes().end(), [&](const NamedMesh& m) { return m.name == mesh.name; });
        const int count = stored ? ray_count / 4 : ray_count;
        const std::vector<TestRay> rays = rays_for(*mesh.soup, count, 17);
        for (TriangleIntersector intersector : intersectors) {
            std::vector<Intersection> expected(rays.size());
            std::vector<char> expected_hit(rays.size());
            for (size_t i = 0; i < rays.size(); ++i)
                expected_hit[i] = brute_force(*mesh.soup, rays[i].ray, intersector, &expected[i]);
            const auto bvhs = stored
                ? std::vector<std::pair<std::string, std::shared_ptr<const BVH>>> { { "the reference's median tree",
                    stored_bvh(mesh, intersector) } }
                : trees(mesh, intersector);
            for (const auto& [tree, bvh] : bvhs) {
                const std::string where = mesh.name + ", " + tree + ", " + intersector_name(intersector) + ": ";
                int hits = 0;
                for (size_t i = 0; i < rays.size(); ++i) {
                    Intersection isect;
                    const bool hit = query(*bvh, rays[i].ray, &isect);
                    hits += hit;
                    ASSERT_TRUE(
                        same_hit(*mesh.soup, intersector, rays[i].ray, expected_hit[i], expected[i], hit, isect))
                        << where << describe(rays[i], int(i));
                }
                // The ray set must exercise both outcomes, or the comparison proves little.
                if (mesh.name.rfind("degenerate", 0) != 0) {
                    EXPECT_GT(hits, count / 10) << where << "too few hits";
                    EXPECT_LT(hits, count - count / 10) << where << "too few misses";
                }
            }
        }
    }
}

const std::vector<TriangleIntersector> both_intersectors
    = { TriangleIntersector::Watertight, TriangleIntersector::MollerTrumbore };

} // namespace

TEST(BvhTraversal, IterativeEqualsBruteForce)
{
    expect_equals_brute_force(rays_per_mesh, both_intersectors,
        [](const BVH& bvh, const Ray& ray, Intersection* isect) { return cglib::intersect_nearest(bvh, ray, isect); });
}

TEST(BvhTraversal, FartherFirstFindsTheSameHits)
{
    expect_equals_brute_force(rays_per_mesh_other_queries, { TriangleIntersector::Watertight },
        [](const BVH& bvh, const Ray& ray, Intersection* isect) {
            cglib::TraversalCounters counters;
            return cglib::intersect_nearest(bvh, ray, isect, &counters, cglib::ChildOrder::FartherFirst);
        });
}

TEST(BvhTraversal, OccludedEqualsBruteForceAnyHit)
{
    // A hit anywhere in [tmin, tmax] exists exactly when the brute force finds a nearest one.
    expect_equals_brute_force(rays_per_mesh_other_queries, { TriangleIntersector::Watertight },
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
    // On a closed surface seen from outside the far child is mostly behind the first hit,
    // so nearer-first skips it; over many rays it must visit clearly fewer nodes.
    const auto sphere_soup = std::make_shared<const TriangleSoup>(sphere(64, 128));
    std::vector<std::pair<std::string, std::shared_ptr<const BVH>>> bvhs
        = { { "sphere 64x128, SAH leaves <= 8", std::make_shared<const BVH>(sphere_soup, cglib::sah_builder(8)) },
              { "sphere 64x128, SAH leaves <= 1", std::make_shared<const BVH>(sphere_soup, cglib::sah_builder(1)) } };
    for (const NamedMesh& mesh : data_meshes())
        if (mesh.name == "box")
            bvhs.emplace_back("box, the reference's median tree", stored_bvh(mesh));
    for (const auto& [name, bvh] : bvhs) {
        cglib::TraversalCounters nearer, farther;
        const std::vector<TestRay> rays = test_rays(bvh->soup(), 20000, 5);
        for (const TestRay& test : rays) {
            if (std::string(test.kind) != "random")
                continue;
            Intersection a, b;
            cglib::intersect_nearest(*bvh, test.ray, &a, &nearer, cglib::ChildOrder::NearerFirst);
            cglib::intersect_nearest(*bvh, test.ray, &b, &farther, cglib::ChildOrder::FartherFirst);
        }
        EXPECT_LT(nearer.nodes_visited, farther.nodes_visited * 0.8)
            << name << ": nearer-first " << nearer.nodes_visited << " nodes, farther-first " << farther.nodes_visited;
        EXPECT_LT(nearer.triangle_tests, farther.triangle_tests) << name;
    }
}

TEST(BvhTraversal, EmptySoupHitsNothing)
{
    const BVH bvh(std::make_shared<const TriangleSoup>(), cglib::sah_builder(4));
    EXPECT_TRUE(bvh.nodes.empty());
    Ray ray;
    Intersection isect;
    EXPECT_FALSE(cglib::intersect_nearest(bvh, ray, &isect));
    EXPECT_FALSE(cglib::intersect_any(bvh, ray));
}

TEST(BvhTraversal, InvalidRaysHitNothingAndLeaveTheIntersection)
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
    for (size_t i = 0; i < rays.size(); ++i) {
        Intersection isect;
        isect.triangle = 12345;
        EXPECT_FALSE(cglib::intersect_nearest(bvh, rays[i], &isect)) << "ray " << i;
        EXPECT_EQ(isect.triangle, 12345) << "ray " << i;
        EXPECT_FALSE(cglib::intersect_any(bvh, rays[i])) << "ray " << i;
    }
}

TEST(BvhTraversal, NonFiniteTrianglesAreNeverHit)
{
    // A triangle with a NaN vertex gets an empty box (BVH::triangle_aabb), so no ray reaches it.
    TriangleSoup soup;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int i = 0; i < 40; ++i) {
        const float x = float(i);
        if (i % 2)
            add_triangle(soup, glm::vec3(x, 0, 0), glm::vec3(x + 1, 0, 0), glm::vec3(x, 1, 0));
        else
            add_triangle(soup, glm::vec3(x, 0, 0), glm::vec3(nan, 0, 0), glm::vec3(x, 1, 0));
    }
    const BVH bvh(std::make_shared<const TriangleSoup>(soup), cglib::sah_builder(4));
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

namespace {

// A ray-triangle hit in double precision: t and the three barycentric weights.
struct ExactHit {
    double t = std::numeric_limits<double>::infinity();
    double weights[3] = { 0.0, 0.0, 0.0 };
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
    const std::vector<std::pair<std::string, TriangleSoup>> scenes = {
        { "random 600", on_64th_grid(transformed(random_triangles(600, 21), 64.0f, glm::vec3(0.0f))) },
        { "sphere 16x32", on_64th_grid(sphere(16, 32, glm::vec3(32.0f), 20.0f)) },
    };
    struct Transform {
        const char* name;
        float scale;
        glm::vec3 offset;
    };
    const Transform transforms[]
        = { { "identity", 1.0f, glm::vec3(0.0f) }, { "scaled by 1e-4", 1e-4f, glm::vec3(0.0f) },
              { "scaled by 1e4", 1e4f, glm::vec3(0.0f) }, { "moved by 1e5", 1.0f, glm::vec3(1e5f, -1e5f, 1e5f) } };
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    for (const auto& [scene_name, scene] : scenes) {
        std::vector<Ray> rays(20000);
        std::vector<ExactHit> expected(rays.size());
        std::vector<char> clear(rays.size(), 0);
        int clear_count = 0;
        for (size_t r = 0; r < rays.size(); ++r) {
            Ray& ray = rays[r];
            ray.origin = glm::round(draw_vec3([&] { return unit(rng); }) * 128.0f * 64.0f - 32.0f * 64.0f) / 64.0f;
            // Half the rays aim at the mesh so that there are many hits.
            const glm::vec3 target = scene.vertices[rng() % scene.vertices.size()];
            ray.direction = r % 2 ? glm::normalize(draw_vec3([&] { return normal(rng); }))
                                  : glm::normalize(target + draw_vec3([&] { return normal(rng); }) - ray.origin);
            ExactHit nearest, second;
            for (size_t t = 0; t < scene.num_triangles(); ++t) {
                ExactHit hit;
                const glm::vec3* v = &scene.vertices[3 * t];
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
            const double min_weight = std::min({ nearest.weights[0], nearest.weights[1], nearest.weights[2] });
            clear[r] = miss || (min_weight >= 1e-4 && second.t - nearest.t > 1e-4 * nearest.t && nearest.t > 1e-3);
            clear_count += clear[r];
        }
        ASSERT_GT(clear_count, int(rays.size()) / 2) << scene_name << ": too few clear rays to prove anything";
        for (const Transform& transform : transforms) {
            const auto moved
                = std::make_shared<const TriangleSoup>(transformed(scene, transform.scale, transform.offset));
            for (int leaf : { 1, 8 })
                for (TriangleIntersector intersector : both_intersectors) {
                    const BVH bvh(moved, cglib::sah_builder(leaf), intersector);
                    int hits = 0;
                    for (size_t r = 0; r < rays.size(); ++r) {
                        if (!clear[r])
                            continue;
                        Ray ray = rays[r];
                        ray.origin = ray.origin * transform.scale + transform.offset;
                        Intersection isect;
                        const bool hit = cglib::intersect_nearest(bvh, ray, &isect);
                        hits += hit;
                        const std::string where = scene_name + " " + transform.name
                            + ", SAH leaves <= " + std::to_string(leaf) + ", " + intersector_name(intersector)
                            + ": ray " + std::to_string(r);
                        ASSERT_EQ(hit, expected[r].triangle >= 0) << where;
                        if (hit) {
                            ASSERT_EQ(isect.triangle, expected[r].triangle) << where;
                        }
                    }
                    EXPECT_GT(hits, clear_count / 10) << scene_name << " " << transform.name << ": too few hits";
                }
        }
    }
}
