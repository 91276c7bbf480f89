// AABB: the empty box, extend by points and boxes with the relative epsilon at every
// magnitude of float, and the ray-slab test against a double-precision reference,
// including axis-parallel rays with +0 and -0 and origins exactly on a slab plane.
#include "bvh_meshes.h"

#include <cglib/rt/aabb.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace {

constexpr float flt_max = std::numeric_limits<float>::max();
constexpr float inf = std::numeric_limits<float>::infinity();

const float magnitudes[] = { 0.0f, std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min(), 1e-30f,
    1e-4f, 1.0f, 3.0f, 1e4f, 1e6f,
    16777216.0f, // 2^24: float spacing 2
    1e30f, 1e38f, flt_max };

AABB unit_box()
{
    AABB box;
    box.min = glm::vec3(0.0f);
    box.max = glm::vec3(1.0f);
    return box;
}

std::string vec(const glm::vec3& v)
{
    return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

} // namespace

TEST(AABB, DefaultBoxIsEmpty)
{
    const AABB box;
    EXPECT_TRUE(box.empty());
    EXPECT_FALSE(box.contains(glm::vec3(0.0f)));
    EXPECT_EQ(box.surface_area(), 0.0);
    Ray ray;
    ray.origin = glm::vec3(0.0f, 0.0f, 1.0f);
    float t = 0.0f;
    EXPECT_FALSE(box.intersect(ray, ray.tmin, ray.tmax, &t));
}

TEST(AABB, PointBoxHasVolumeOnEveryAxisAtEveryMagnitude)
{
    for (float m : magnitudes)
        for (float sign : { 1.0f, -1.0f }) {
            const float x = sign * m;
            AABB box;
            box.extend(glm::vec3(x, x, x));
            for (int a = 0; a < 3; ++a) {
                EXPECT_LT(box.min[a], box.max[a]) << "point " << x << " axis " << a;
                EXPECT_TRUE(std::isfinite(box.min[a]) && std::isfinite(box.max[a])) << "point " << x;
                // Strictly around the point, except where +-FLT_MAX leaves no room.
                if (x != flt_max) {
                    EXPECT_LT(x, box.max[a]) << "point " << x;
                }
                if (x != -flt_max) {
                    EXPECT_GT(x, box.min[a]) << "point " << x;
                }
                EXPECT_TRUE(box.contains(glm::vec3(x))) << "point " << x;
            }
        }
}

TEST(AABB, EpsilonIsRelativeToTheCoordinate)
{
    // About 1e-6 |x| on each side (and at least FLT_MIN): not lost in rounding at 1e6 or
    // 1e30, and not a huge absolute margin at 1e-30.
    for (float m : magnitudes) {
        AABB box;
        box.extend(glm::vec3(m));
        const double pad_low = double(m) - box.min.x;
        const double pad_high = double(box.max.x) - m;
        const double bound = 2e-6 * m + 2.0 * std::numeric_limits<float>::min();
        EXPECT_GT(pad_low, 0.0) << "at " << m;
        EXPECT_LE(pad_low, bound) << "at " << m;
        if (m != flt_max) {
            EXPECT_GT(pad_high, 0.0) << "at " << m;
            EXPECT_LE(pad_high, bound) << "at " << m;
        }
        if (m >= 1.0f) {
            EXPECT_GE(pad_low, 0.5e-6 * m) << "at " << m << ": the padding must grow with the coordinate";
        }
    }
}

TEST(AABB, BoxOfPointsIsThePaddedExactBounds)
{
    // Padding is monotone in the coordinate, so extending by many points gives the padded
    // box of their exact minimum and maximum.
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    for (float scale : { 1e-30f, 1.0f, 1e6f, 1e30f })
        for (int trial = 0; trial < 200; ++trial) {
            AABB box;
            glm::vec3 lo(inf), hi(-inf);
            for (int i = 0; i < 10; ++i) {
                const glm::vec3 p = cglib_test::draw_vec3([&] { return unit(rng) * scale; });
                box.extend(p);
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            AABB corners;
            corners.extend(lo);
            corners.extend(hi);
            ASSERT_EQ(box.min, corners.min) << "scale " << scale << " trial " << trial;
            ASSERT_EQ(box.max, corners.max) << "scale " << scale << " trial " << trial;
        }
}

TEST(AABB, ExtendByBoxIsTheUnionWithoutMorePadding)
{
    AABB a, b;
    a.extend(glm::vec3(0.0f, 1.0f, 2.0f));
    b.extend(glm::vec3(-5.0f, 7.0f, 2.5f));
    AABB u = a;
    u.extend(b);
    EXPECT_EQ(u.min, glm::min(a.min, b.min));
    EXPECT_EQ(u.max, glm::max(a.max, b.max));
    AABB empty_union = a;
    empty_union.extend(AABB {});
    EXPECT_EQ(empty_union.min, a.min);
    EXPECT_EQ(empty_union.max, a.max);
}

TEST(AABB, AxisParallelRaysWithSignedZerosNeverDecideByNaN)
{
    // The unit box, rays along +-Z with the x and y components +0 or -0, origins inside,
    // outside and exactly on the slab planes x = 0, x = 1, y = 0, y = 1.
    const AABB box = unit_box();
    const float coordinates[] = { -0.5f, 0.0f, 0.5f, 1.0f, 1.5f };
    for (float dx : { 0.0f, -0.0f })
        for (float dy : { 0.0f, -0.0f })
            for (float dz : { 1.0f, -1.0f })
                for (float x : coordinates)
                    for (float y : coordinates) {
                        Ray ray;
                        ray.origin = glm::vec3(x, y, dz > 0 ? -2.0f : 3.0f);
                        ray.direction = glm::vec3(dx, dy, dz);
                        const bool expected = x >= 0.0f && x <= 1.0f && y >= 0.0f && y <= 1.0f;
                        float t = -1.0f;
                        const bool hit = box.intersect(ray, 0.0f, inf, &t);
                        const std::string where = "origin " + vec(ray.origin) + " direction "
                            + (std::signbit(dx) ? "-0 " : "+0 ") + (std::signbit(dy) ? "-0 " : "+0 ")
                            + std::to_string(dz);
                        ASSERT_EQ(hit, expected) << where;
                        ASSERT_FALSE(std::isnan(t)) << where;
                        if (hit) {
                            EXPECT_NEAR(t, 2.0f, 1e-5f) << where;
                            EXPECT_LE(t, 2.0f) << where << ": the entry is rounded down, never up";
                        }
                    }
}

TEST(AABB, OriginInsideEntersAtTmin)
{
    const AABB box = unit_box();
    Ray ray;
    ray.origin = glm::vec3(0.25f, 0.5f, 0.75f);
    for (const glm::vec3 d : { glm::vec3(1, 0, 0), glm::vec3(-1, -1, 0), glm::vec3(0.3f, -0.2f, 0.9f) }) {
        ray.direction = d;
        float t = -1.0f;
        ASSERT_TRUE(box.intersect(ray, 0.0f, inf, &t)) << vec(d);
        EXPECT_EQ(t, 0.0f) << vec(d);
        ASSERT_TRUE(box.intersect(ray, 0.125f, 0.25f, &t)) << vec(d);
        EXPECT_EQ(t, 0.125f) << vec(d);
    }
    // An origin exactly on a face, pointing out of the box, still touches it at t = 0.
    ray.origin = glm::vec3(1.0f, 0.5f, 0.5f);
    ray.direction = glm::vec3(1.0f, 0.0f, 0.0f);
    float t = -1.0f;
    EXPECT_TRUE(box.intersect(ray, 0.0f, inf, &t));
    EXPECT_EQ(t, 0.0f);
}

TEST(AABB, SlabTestHonoursTminAndTmax)
{
    const AABB box = unit_box();
    Ray ray;
    ray.origin = glm::vec3(0.5f, 0.5f, -2.0f);
    ray.direction = glm::vec3(0.0f, 0.0f, 1.0f); // inside for t in [2, 3]
    float t = 0.0f;
    EXPECT_TRUE(box.intersect(ray, 0.0f, inf, &t));
    EXPECT_FALSE(box.intersect(ray, 0.0f, 1.5f, &t)) << "box beyond tmax";
    EXPECT_FALSE(box.intersect(ray, 3.5f, inf, &t)) << "box before tmin";
    EXPECT_TRUE(box.intersect(ray, 2.5f, 10.0f, &t));
    EXPECT_EQ(t, 2.5f);
    ray.direction = -ray.direction;
    EXPECT_FALSE(box.intersect(ray, 0.0f, inf, &t)) << "box behind the origin";
}

TEST(AABB, SlabTestMatchesDoublePrecision)
{
    // Random boxes and rays at several scales; a mismatch is allowed only where the double
    // reference is within rounding of touching (entry within 1e-5 of exit, relative).
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    for (float scale : { 1e-20f, 1.0f, 1e5f, 1e20f })
        for (int trial = 0; trial < 20000; ++trial) {
            AABB box;
            box.extend(scale * cglib_test::draw_vec3([&] { return unit(rng); }));
            box.extend(scale * cglib_test::draw_vec3([&] { return unit(rng); }));
            Ray ray;
            ray.origin = 2.0f * scale * cglib_test::draw_vec3([&] { return unit(rng); });
            ray.direction = cglib_test::draw_vec3([&] { return unit(rng); });
            double t_near = 0.0, t_far = std::numeric_limits<double>::infinity();
            for (int a = 0; a < 3; ++a) {
                double t0 = (double(box.min[a]) - ray.origin[a]) / ray.direction[a];
                double t1 = (double(box.max[a]) - ray.origin[a]) / ray.direction[a];
                if (t0 > t1)
                    std::swap(t0, t1);
                t_near = std::max(t_near, t0);
                t_far = std::min(t_far, t1);
            }
            const bool expected = t_near <= t_far;
            const bool grazing = std::abs(t_far - t_near) <= 1e-5 * std::max(std::abs(t_far), std::abs(t_near));
            float t = 0.0f;
            const bool hit = box.intersect(ray, 0.0f, inf, &t);
            if (grazing)
                continue;
            ASSERT_EQ(hit, expected) << "scale " << scale << " trial " << trial;
            if (hit) {
                ASSERT_LE(t, t_near) << "scale " << scale << " trial " << trial << ": entry rounded up";
                ASSERT_GE(t, t_near * (1.0 - 4e-6) - 1e-30) << "scale " << scale << " trial " << trial;
            }
        }
}
