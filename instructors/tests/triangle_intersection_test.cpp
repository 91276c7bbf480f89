// Ray-triangle tests: analytic hits and barycentrics, interval limits, degenerate and NaN
// triangles, and watertightness: rays from inside a closed mesh aimed exactly at its
// shared edges and vertices never miss with the watertight test (the number of
// Moller-Trumbore misses is reported). Accuracy and extremes: triangle_accuracy_test.cpp.
#include "bvh_meshes.h"
#include "triangle_tests.h"

#include <cglib/methods/bvh_sah_builder.h>
#include <cglib/methods/bvh_traversal.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/triangle_intersection.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <random>
#include <string>

using namespace cglib_test;

TEST(TriangleIntersection, HitGivesDistanceAndBarycentrics)
{
    // From (0.25, 0.5, 2) straight down: t = 2 with direction (0, 0, -1), u = 0.25, v = 0.5;
    // both windings (the tests are two-sided).
    Ray ray;
    ray.origin = glm::vec3(0.25f, 0.5f, 2.0f);
    ray.direction = glm::vec3(0.0f, 0.0f, -1.0f);
    for (bool flipped : { false, true }) {
        const BothHits h = flipped ? both(ray, v0, v2, v1) : both(ray, v0, v1, v2);
        ASSERT_TRUE(h.mt) << "flipped " << flipped;
        ASSERT_TRUE(h.watertight) << "flipped " << flipped;
        for (const cglib::TriangleHit& hit : { h.mt_hit, h.watertight_hit }) {
            EXPECT_FLOAT_EQ(hit.t, 2.0f);
            EXPECT_FLOAT_EQ(flipped ? hit.v : hit.u, 0.25f);
            EXPECT_FLOAT_EQ(flipped ? hit.u : hit.v, 0.5f);
        }
    }
    // Not normalised: t counts multiples of the direction.
    ray.direction = glm::vec3(0.0f, 0.0f, -4.0f);
    const BothHits h = both(ray, v0, v1, v2);
    EXPECT_FLOAT_EQ(h.mt_hit.t, 0.5f);
    EXPECT_FLOAT_EQ(h.watertight_hit.t, 0.5f);
}

TEST(TriangleIntersection, RespectsTheInterval)
{
    Ray ray;
    ray.origin = glm::vec3(0.25f, 0.25f, 2.0f);
    ray.direction = glm::vec3(0.0f, 0.0f, -1.0f);
    ray.tmax = 1.5f;
    EXPECT_FALSE(both(ray, v0, v1, v2).mt);
    EXPECT_FALSE(both(ray, v0, v1, v2).watertight);
    ray.tmax = 2.0f; // closed interval
    EXPECT_TRUE(both(ray, v0, v1, v2).mt);
    EXPECT_TRUE(both(ray, v0, v1, v2).watertight);
    ray.tmin = 2.5f;
    ray.tmax = 10.0f;
    EXPECT_FALSE(both(ray, v0, v1, v2).mt);
    EXPECT_FALSE(both(ray, v0, v1, v2).watertight);
    ray.tmin = 0.0f;
    ray.direction = -ray.direction; // the triangle is behind
    EXPECT_FALSE(both(ray, v0, v1, v2).mt);
    EXPECT_FALSE(both(ray, v0, v1, v2).watertight);
}

TEST(TriangleIntersection, MissesOutsideTheTriangle)
{
    for (const glm::vec3 target : { glm::vec3(0.6f, 0.6f, 0.0f), glm::vec3(-0.01f, 0.5f, 0.0f),
             glm::vec3(0.5f, -0.01f, 0.0f), glm::vec3(2.0f, 0.0f, 0.0f) }) {
        const BothHits h = both(ray_to(glm::vec3(0.1f, 0.2f, 3.0f), target), v0, v1, v2);
        EXPECT_FALSE(h.mt) << target.x << ", " << target.y;
        EXPECT_FALSE(h.watertight) << target.x << ", " << target.y;
    }
}

TEST(TriangleIntersection, DegenerateAndNonFiniteTrianglesNeverHit)
{
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    Ray ray;
    ray.origin = glm::vec3(0.25f, 0.25f, 2.0f);
    ray.direction = glm::vec3(0.0f, 0.0f, -1.0f);
    const glm::vec3 p(0.25f, 0.25f, 0.0f);
    struct Case {
        const char* name;
        glm::vec3 a, b, c;
    };
    const Case cases[] = {
        { "point", p, p, p },
        { "segment through the ray", glm::vec3(0, 0, 0), glm::vec3(0.5f, 0.5f, 0), glm::vec3(1, 1, 0) },
        { "NaN vertex", v0, glm::vec3(nan, 0, 0), v2 },
        { "infinite vertex", v0, glm::vec3(inf, 0, 0), v2 },
        { "all NaN", glm::vec3(nan), glm::vec3(nan), glm::vec3(nan) },
    };
    for (const Case& c : cases) {
        const BothHits h = both(ray, c.a, c.b, c.c);
        EXPECT_FALSE(h.mt) << c.name;
        EXPECT_FALSE(h.watertight) << c.name;
    }
    // A ray in the triangle's plane.
    Ray in_plane;
    in_plane.origin = glm::vec3(-1.0f, 0.25f, 0.0f);
    in_plane.direction = glm::vec3(1.0f, 0.0f, 0.0f);
    EXPECT_FALSE(both(in_plane, v0, v1, v2).mt);
    EXPECT_FALSE(both(in_plane, v0, v1, v2).watertight);
}

namespace {

using cglib::TriangleIntersector;

// A BVH of the framework's own builder, so that these tests need no exercise file.
BVH sah_bvh(const TriangleSoup& soup, TriangleIntersector intersector)
{
    return BVH(std::make_shared<const TriangleSoup>(soup), cglib::sah_builder(BVH::MAX_TRIANGLES_IN_LEAF), intersector);
}

} // namespace

TEST(TriangleIntersection, WatertightNeverMissesSharedEdgesAndVerticesFromInside)
{
    // A closed sphere. Rays start at random points well inside and aim exactly at a mesh
    // vertex (shared by up to 64 triangles at the poles) or at a point of a shared edge;
    // every such ray must hit the surface. Checked for the watertight test alone (brute
    // force over all triangles) and through the BVH; the Moller-Trumbore misses of the
    // same rays are counted and reported.
    const TriangleSoup soup = sphere(24, 64, glm::vec3(0.3f, -0.2f, 0.1f), 3.0f);
    const BVH watertight_bvh = sah_bvh(soup, TriangleIntersector::Watertight);
    const BVH mt_bvh = sah_bvh(soup, TriangleIntersector::MollerTrumbore);
    std::mt19937 rng(31);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    int rays = 0, mt_misses = 0, mt_bvh_misses = 0;
    for (int i = 0; i < 20000; ++i) {
        const size_t corner = rng() % soup.vertices.size();
        const size_t next = corner - corner % 3 + (corner + 1) % 3;
        const glm::vec3 a = soup.vertices[corner], b = soup.vertices[next];
        const float s = i % 3 == 0 ? 0.0f : (unit(rng) + 1.0f) * 0.5f;
        const glm::vec3 target = a + s * (b - a);
        const glm::vec3 origin = glm::vec3(0.3f, -0.2f, 0.1f) + 1.5f * draw_vec3([&] { return unit(rng); });
        const Ray ray = ray_to(origin, target);
        const cglib::WatertightRay prepared(ray);
        bool watertight_hit = false, mt_hit = false;
        for (size_t t = 0; t < soup.num_triangles(); ++t) {
            const glm::vec3* v = &soup.vertices[3 * t];
            cglib::TriangleHit hit;
            watertight_hit |= cglib::intersect_watertight(prepared, v[0], v[1], v[2], ray.tmin, ray.tmax, &hit);
            mt_hit |= cglib::intersect_moller_trumbore(ray, v[0], v[1], v[2], ray.tmin, ray.tmax, &hit);
        }
        const std::string where = std::string(s == 0.0f ? "vertex" : "edge") + " ray " + std::to_string(i);
        ASSERT_TRUE(watertight_hit) << where << ": the watertight test let a ray out of the closed mesh";
        Intersection isect;
        ASSERT_TRUE(cglib::intersect_nearest(watertight_bvh, ray, &isect))
            << where << ": the BVH lost the watertight hit";
        ASSERT_TRUE(cglib::intersect_any(watertight_bvh, ray)) << where;
        ++rays;
        mt_misses += !mt_hit;
        mt_bvh_misses += !cglib::intersect_nearest(mt_bvh, ray, &isect);
    }
    std::cout << "[ report   ] " << rays << " rays at shared edges and vertices: watertight 0 misses, "
              << "Moller-Trumbore " << mt_misses << " misses (" << mt_bvh_misses << " through the BVH)\n";
    ::testing::Test::RecordProperty("moller_trumbore_misses", mt_misses);
}

TEST(TriangleIntersection, WatertightNeverMissesAGridOfSharedEdges)
{
    // A 16 x 16 grid of quads at z = 0 with exact integer vertices; rays from random
    // points above aim exactly at interior grid vertices and at edge midpoints (exact in
    // float), where two to six triangles meet. Also from the far side (rays going up).
    const TriangleSoup soup = grid(16);
    const BVH watertight_bvh = sah_bvh(soup, TriangleIntersector::Watertight);
    const BVH mt_bvh = sah_bvh(soup, TriangleIntersector::MollerTrumbore);
    std::mt19937 rng(37);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int rays = 0, mt_misses = 0;
    for (int i = 0; i < 50000; ++i) {
        glm::vec3 target(float(1 + rng() % 15), float(1 + rng() % 15), 0.0f);
        if (i % 3 == 1)
            target.x += 0.5f; // midpoint of a horizontal edge
        else if (i % 3 == 2)
            target += glm::vec3(0.5f, 0.5f, 0.0f); // midpoint of a diagonal edge
        const float side = i % 2 ? 1.0f : -1.0f;
        // One draw a statement (argument order is unspecified): z, y, x as g++ drew them.
        const float oz = side * (0.5f + 10.0f * unit(rng));
        const float oy = 16.0f * unit(rng);
        const glm::vec3 origin(16.0f * unit(rng), oy, oz);
        const Ray ray = ray_to(origin, target);
        Intersection isect;
        ASSERT_TRUE(cglib::intersect_nearest(watertight_bvh, ray, &isect))
            << "ray " << i << " at (" << target.x << ", " << target.y << ") from (" << origin.x << ", " << origin.y
            << ", " << origin.z << ") slipped through the grid";
        ++rays;
        mt_misses += !cglib::intersect_nearest(mt_bvh, ray, &isect);
    }
    std::cout << "[ report   ] " << rays << " rays at grid edges and vertices: watertight 0 misses, Moller-Trumbore "
              << mt_misses << " misses\n";
    ::testing::Test::RecordProperty("moller_trumbore_misses", mt_misses);
}
