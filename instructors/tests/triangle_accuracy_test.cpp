// Ray-triangle tests, accuracy and extremes: the watertight test's t and barycentrics
// against a long double reference on 1000:1 slivers at grazing angles, tiny and huge
// triangles, axis-parallel rays with signed zeros, rays that start on the surface.
#include "bvh_meshes.h"
#include "triangle_tests.h"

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

namespace {

using LongVec = std::array<long double, 3>;

LongVec long_vec(glm::vec3 p)
{
    return { p.x, p.y, p.z };
}
LongVec operator-(const LongVec& a, const LongVec& b)
{
    return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
long double dot(const LongVec& a, const LongVec& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
LongVec cross(const LongVec& a, const LongVec& b)
{
    return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

// The reference hit: the ray's parameter at the triangle's plane, t = n.(v0 - o) / n.d with
// n = (v1 - v0) x (v2 - v0), and the barycentrics of o + t d, all in long double from the
// float inputs. Differences and products of floats are exact in long double, so the only
// roundings are long double ones, some 2^11 times finer than double's.
struct ReferenceHit {
    long double t = 0, u = 0, v = 0;
};

ReferenceHit reference_hit(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    const LongVec o = long_vec(ray.origin), d = long_vec(ray.direction), p0 = long_vec(a);
    const LongVec e1 = long_vec(b) - p0, e2 = long_vec(c) - p0;
    const LongVec n = cross(e1, e2);
    ReferenceHit r;
    r.t = dot(n, p0 - o) / dot(n, d);
    // The hit point relative to v0 is q = u e1 + v e2; q x e2 = u n and e1 x q = v n.
    const LongVec q = { o[0] + r.t * d[0] - p0[0], o[1] + r.t * d[1] - p0[1], o[2] + r.t * d[2] - p0[2] };
    r.u = dot(cross(q, e2), n) / dot(n, n);
    r.v = dot(cross(e1, q), n) / dot(n, n);
    return r;
}

// The barycentrics clamped to the triangle as intersect_watertight documents it: negative
// ones to 0, then both divided by their sum if that exceeds 1.
ReferenceHit clamped_to_triangle(ReferenceHit r)
{
    r.u = std::max(r.u, 0.0L);
    r.v = std::max(r.v, 0.0L);
    if (r.u + r.v > 1.0L) {
        const long double sum = r.u + r.v;
        r.u /= sum;
        r.v /= sum;
    }
    return r;
}

std::string describe(const Ray& ray)
{
    char text[200];
    std::snprintf(text, sizeof text, "ray (%.9g, %.9g, %.9g) + t (%.9g, %.9g, %.9g), t in [%.9g, %.9g]", ray.origin.x,
        ray.origin.y, ray.origin.z, ray.direction.x, ray.direction.y, ray.direction.z, ray.tmin, ray.tmax);
    return text;
}

std::string describe(glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    char text[240];
    std::snprintf(text, sizeof text, "triangle (%.9g, %.9g, %.9g) (%.9g, %.9g, %.9g) (%.9g, %.9g, %.9g)", a.x, a.y, a.z,
        b.x, b.y, b.z, c.x, c.y, c.z);
    return text;
}

std::string describe(const cglib::TriangleHit& hit, const ReferenceHit& want)
{
    char text[200];
    std::snprintf(text, sizeof text,
        "got t = %.9g, (u, v) = (%.9g, %.9g); reference t = %.12Lg, (u, v) = (%.12Lg, %.12Lg)", hit.t, hit.u, hit.v,
        want.t, want.u, want.v);
    return text;
}

// How far a hit is from the reference: t relative, (u, v) absolute (they are at most 1).
struct HitError {
    long double t = 0, barycentric = 0;
};

HitError hit_error(const cglib::TriangleHit& hit, const ReferenceHit& want)
{
    HitError e;
    e.t = std::fabs(static_cast<long double>(hit.t) - want.t) / std::fabs(want.t);
    e.barycentric = std::max(std::fabs(hit.u - want.u), std::fabs(hit.v - want.v));
    return e;
}

// t and (u, v) are double results rounded once to float: within an ulp (2^-23 relative for
// t, 2^-23 absolute for barycentrics of at most 1). The issue that brought the double
// computation in asked for 1e-6; this is 8 times tighter.
constexpr long double float_ulp = std::numeric_limits<float>::epsilon();

struct Triangle {
    glm::vec3 a, b, c;
};

// Long thin triangles, 1000:1, in random orientations and of sizes 0.5 to 2: fans of
// needles that meet at a sharp tip, strips of right triangles with legs L and L / 1000, and
// caps (one angle near 180 degrees). The vertex order is rotated from triangle to triangle,
// so that the sharp corner is sometimes v0 and sometimes not. Vertices are computed in
// double and rounded once.
std::vector<Triangle> sliver_mesh(unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    using DVec = glm::dvec3;
    std::vector<Triangle> mesh;
    auto add = [&](DVec p, DVec q, DVec r) {
        const glm::vec3 v[3] = { glm::vec3(p), glm::vec3(q), glm::vec3(r) };
        const size_t k = mesh.size() % 3;
        mesh.push_back({ v[k], v[(k + 1) % 3], v[(k + 2) % 3] });
    };
    for (int group = 0; group < 30; ++group) {
        // A random orthonormal frame (x, y) of the group's plane.
        const DVec x = glm::normalize(draw_vec3([&] { return normal(rng); }));
        const DVec y = glm::normalize(glm::cross(x, draw_vec3([&] { return normal(rng); })));
        const DVec centre = draw_vec3([&] { return unit(rng); });
        const double length = std::pow(2.0, unit(rng)), width = length / 1000.0;
        switch (group % 3) {
        case 0: // a fan of 16 needles around `centre`, each 1 mrad wide
            for (int k = 0; k < 16; ++k) {
                auto rim = [&](int i) { return centre + length * (std::cos(1e-3 * i) * x + std::sin(1e-3 * i) * y); };
                add(centre, rim(k), rim(k + 1));
            }
            break;
        case 1: // a strip of 8 quads, L long and L / 1000 wide, two right triangles each
            for (int k = 0; k < 8; ++k) {
                const DVec p = centre + k * length * x, q = p + length * x;
                add(p, q, p + width * y);
                add(q, q + width * y, p + width * y);
            }
            break;
        default: // caps: a long base and the third vertex L / 1000 off its midpoint
            for (int k = 0; k < 8; ++k) {
                const DVec p = centre + k * length * x, q = p + length * x;
                add(p, q, 0.5 * (p + q) + width * y);
            }
            break;
        }
    }
    return mesh;
}

// The largest error seen so far and where it was.
struct Worst {
    long double error = 0;
    std::string where;
    void update(long double e, const std::string& description)
    {
        if (!(e <= error)) { // NaN counts as worst
            error = e;
            where = description;
        }
    }
};

} // namespace

TEST(TriangleIntersection, WatertightDistanceIsAccurateOnSliverTriangles)
{
    // Rays aimed at random points of random slivers, half of them from random directions,
    // half at grazing angles of 0.0001 to 0.1 radians to the triangle's plane, from 0.5 to 20
    // units away. Every watertight hit on every triangle (brute force) must have t and
    // (u, v) within an ulp of the reference. Some hits are rays that the float edge test
    // lets through although they pass just outside the triangle (seen along such a ray, a
    // sliver is thinner than the rounding of its coordinates): their reference barycentrics
    // are clamped to the triangle, as the test documents; they are counted and reported.
    const std::vector<Triangle> mesh = sliver_mesh(41);
    std::mt19937 rng(43);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    Worst worst_t, worst_barycentric;
    long double worst_mt_t = 0;
    int hits = 0, outside = 0;
    for (int i = 0; i < 10000; ++i) {
        const Triangle& aim = mesh[rng() % mesh.size()];
        const glm::dvec3 a(aim.a), b(aim.b), c(aim.c);
        double s = unit(rng), r = unit(rng);
        if (s + r > 1.0) {
            s = 1.0 - s;
            r = 1.0 - r;
        }
        const glm::dvec3 target = a + s * (b - a) + r * (c - a);
        glm::dvec3 towards_origin;
        if (i % 2 == 0) {
            towards_origin = glm::normalize(draw_vec3([&] { return normal(rng); }));
        } else {
            const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
            const glm::dvec3 in_plane = glm::normalize(glm::cross(n, draw_vec3([&] { return normal(rng); })));
            const double angle = std::pow(10.0, -4.0 + 3.0 * unit(rng));
            towards_origin = std::cos(angle) * in_plane + (rng() % 2 ? 1.0 : -1.0) * std::sin(angle) * n;
        }
        Ray ray;
        ray.origin = glm::vec3(target + (0.5 + 19.5 * unit(rng)) * towards_origin);
        ray.direction = glm::vec3(target) - ray.origin;
        const cglib::WatertightRay prepared(ray);
        for (size_t k = 0; k < mesh.size(); ++k) {
            const Triangle& tri = mesh[k];
            cglib::TriangleHit hit;
            if (cglib::intersect_moller_trumbore(ray, tri.a, tri.b, tri.c, ray.tmin, ray.tmax, &hit))
                worst_mt_t = std::max(worst_mt_t, hit_error(hit, reference_hit(ray, tri.a, tri.b, tri.c)).t);
            if (!cglib::intersect_watertight(prepared, tri.a, tri.b, tri.c, ray.tmin, ray.tmax, &hit))
                continue;
            ++hits;
            const ReferenceHit exact = reference_hit(ray, tri.a, tri.b, tri.c);
            const ReferenceHit want = clamped_to_triangle(exact);
            outside += want.u != exact.u || want.v != exact.v;
            const HitError e = hit_error(hit, want);
            const std::string where = "ray " + std::to_string(i) + ", " + describe(ray) + ", triangle "
                + std::to_string(k) + " " + describe(tri.a, tri.b, tri.c) + ": " + describe(hit, want);
            worst_t.update(e.t, where);
            worst_barycentric.update(e.barycentric, where);
        }
    }
    std::cout << "[ report   ] " << hits << " watertight hits on " << mesh.size() << " slivers (" << outside
              << " just outside the triangle): worst relative t error " << double(worst_t.error)
              << ", worst barycentric error " << double(worst_barycentric.error) << "; Moller-Trumbore's worst t error "
              << double(worst_mt_t) << "\n";
    EXPECT_GT(hits, 9000) << "most rays should hit the sliver they aim at";
    EXPECT_LE(worst_t.error, float_ulp) << "worst relative t error at " << worst_t.where;
    EXPECT_LE(worst_barycentric.error, float_ulp) << "worst barycentric error at " << worst_barycentric.where;
}

namespace {

// A needle 1.4 long and 0.001 wide in the plane x = z, and a ray 16 units away that meets
// it at 0.00046 radians, at (u, v) = (0.4, 0.35). The paper's t = (u az + v bz + w cz) /
// (u + v + w) comes out 4.8e-5 too small here, and v as 0.3505.
const Triangle needle = { glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(1.0f, 0.001f, 1.0f), glm::vec3(1.0f, 0.0f, 1.0f) };

Ray needle_ray()
{
    Ray ray;
    ray.origin = glm::vec3(11.5f, 0.00015f, 11.51f);
    ray.direction = glm::vec3(0.75f, 0.0004f, 0.75f) - ray.origin;
    return ray;
}

} // namespace

TEST(TriangleIntersection, WatertightDistanceIsAccurateOnAGrazingNeedle)
{
    const Ray ray = needle_ray();
    cglib::TriangleHit hit;
    ASSERT_TRUE(
        cglib::intersect_watertight(cglib::WatertightRay(ray), needle.a, needle.b, needle.c, ray.tmin, ray.tmax, &hit))
        << describe(ray) << " missed the " << describe(needle.a, needle.b, needle.c);
    const ReferenceHit want = reference_hit(ray, needle.a, needle.b, needle.c);
    // The reference itself, against the construction: target - origin is exact in float,
    // so the ray passes through the aim point at t = 1.
    ASSERT_EQ(want.t, 1.0L);
    ASSERT_NEAR(double(want.u), 0.4, 1e-6);
    ASSERT_NEAR(double(want.v), 0.35, 1e-6);
    const HitError e = hit_error(hit, want);
    EXPECT_LE(e.t, float_ulp) << describe(ray) << ", " << describe(needle.a, needle.b, needle.c) << ": "
                              << describe(hit, want);
    EXPECT_LE(e.barycentric, float_ulp) << describe(ray) << ", " << describe(needle.a, needle.b, needle.c) << ": "
                                        << describe(hit, want);
}

namespace {

// One ray and one triangle, for the extreme-input tests.
struct Case {
    std::string name;
    Ray ray;
    Triangle tri;
    bool check_moller_trumbore; // not on the grazing needle, where its t is off by 1e-5
};

std::string describe(const Case& c)
{
    return c.name + ": " + describe(c.ray) + ", " + describe(c.tri.a, c.tri.b, c.tri.c);
}

const Triangle tilted = { glm::vec3(0.3f, -0.2f, 0.9f), glm::vec3(1.7f, 0.4f, -0.3f), glm::vec3(-0.6f, 1.3f, 0.2f) };

// Rays that hit well inside the triangle: the unit triangle from straight above, a tilted
// triangle from an oblique direction, and the grazing needle.
std::vector<Case> inside_cases()
{
    std::vector<Case> cases;
    Ray down;
    down.origin = glm::vec3(0.25f, 0.5f, 2.0f);
    down.direction = glm::vec3(0.0f, 0.0f, -1.0f);
    cases.push_back({ "unit triangle from above", down, { v0, v1, v2 }, true });
    cases.push_back({ "tilted triangle, oblique ray",
        ray_to(glm::vec3(2.5f, 3.1f, 4.2f), 0.2f * tilted.a + 0.3f * tilted.b + 0.5f * tilted.c), tilted, true });
    cases.push_back({ "grazing needle", needle_ray(), needle, false });
    return cases;
}

// The case with every coordinate (origin, direction, vertices) multiplied by `scale`: the
// same t, the same barycentrics, up to the rounding of the products.
Case scaled(const Case& c, float scale)
{
    Case s = c;
    char factor[32];
    std::snprintf(factor, sizeof factor, " scaled by %g", scale);
    s.name = c.name + factor;
    s.ray.origin *= scale;
    s.ray.direction *= scale;
    s.tri = { c.tri.a * scale, c.tri.b * scale, c.tri.c * scale };
    return s;
}

// The watertight test must hit within an ulp of the reference; Moller-Trumbore, where
// checked, within 1e-6.
void expect_accurate_hits(const Case& c)
{
    const ReferenceHit want = clamped_to_triangle(reference_hit(c.ray, c.tri.a, c.tri.b, c.tri.c));
    cglib::TriangleHit hit;
    if (cglib::intersect_watertight(
            cglib::WatertightRay(c.ray), c.tri.a, c.tri.b, c.tri.c, c.ray.tmin, c.ray.tmax, &hit)) {
        const HitError e = hit_error(hit, want);
        EXPECT_LE(e.t, float_ulp) << "watertight t, " << describe(c) << ": " << describe(hit, want);
        EXPECT_LE(e.barycentric, float_ulp) << "watertight (u, v), " << describe(c) << ": " << describe(hit, want);
    } else {
        ADD_FAILURE() << "the watertight test missed, " << describe(c);
    }
    if (!c.check_moller_trumbore)
        return;
    if (cglib::intersect_moller_trumbore(c.ray, c.tri.a, c.tri.b, c.tri.c, c.ray.tmin, c.ray.tmax, &hit)) {
        const HitError e = hit_error(hit, want);
        EXPECT_LE(e.t, 1e-6L) << "Moller-Trumbore t, " << describe(c) << ": " << describe(hit, want);
        EXPECT_LE(e.barycentric, 1e-6L) << "Moller-Trumbore (u, v), " << describe(c) << ": " << describe(hit, want);
    } else {
        ADD_FAILURE() << "Moller-Trumbore missed, " << describe(c);
    }
}

} // namespace

TEST(TriangleIntersection, TinyAndHugeTrianglesHitAccurately)
{
    // The inside cases with all coordinates multiplied by 1e-6 and 1e6 (rounded, so each is
    // compared with its own reference).
    for (const Case& c : inside_cases())
        for (float scale : { 1e-6f, 1e6f })
            expect_accurate_hits(scaled(c, scale));
}

TEST(TriangleIntersection, ScalingByAPowerOfTwoChangesNothing)
{
    // Multiplying every coordinate by 2^k is exact in float, and both tests compute with
    // ratios of products of the same degree in numerator and denominator: the results
    // are the same bits.
    for (const Case& c : inside_cases())
        for (float scale : { 0x1p-20f, 0x1p20f }) {
            const Case s = scaled(c, scale);
            cglib::TriangleHit want, got;
            ASSERT_TRUE(cglib::intersect_watertight(
                cglib::WatertightRay(c.ray), c.tri.a, c.tri.b, c.tri.c, 0.0f, c.ray.tmax, &want))
                << describe(c);
            ASSERT_TRUE(cglib::intersect_watertight(
                cglib::WatertightRay(s.ray), s.tri.a, s.tri.b, s.tri.c, 0.0f, s.ray.tmax, &got))
                << describe(s);
            EXPECT_EQ(got.t, want.t) << "watertight, " << describe(s);
            EXPECT_EQ(got.u, want.u) << "watertight, " << describe(s);
            EXPECT_EQ(got.v, want.v) << "watertight, " << describe(s);
            ASSERT_TRUE(cglib::intersect_moller_trumbore(c.ray, c.tri.a, c.tri.b, c.tri.c, 0.0f, c.ray.tmax, &want))
                << describe(c);
            ASSERT_TRUE(cglib::intersect_moller_trumbore(s.ray, s.tri.a, s.tri.b, s.tri.c, 0.0f, s.ray.tmax, &got))
                << describe(s);
            EXPECT_EQ(got.t, want.t) << "Moller-Trumbore, " << describe(s);
            EXPECT_EQ(got.u, want.u) << "Moller-Trumbore, " << describe(s);
            EXPECT_EQ(got.v, want.v) << "Moller-Trumbore, " << describe(s);
        }
}

namespace {

// The point with coordinate `h` along `axis` and (p, q) along the next two axes in cyclic
// order, so that the unit triangle embedded(0, 0, 0), (1, 0, 0), (0, 1, 0) faces `axis`.
glm::vec3 embedded(int axis, float p, float q, float h)
{
    glm::vec3 point;
    point[axis] = h;
    point[(axis + 1) % 3] = p;
    point[(axis + 2) % 3] = q;
    return point;
}

// A direction along +-axis whose other two components are +0 or -0 (the bits of `zeros`).
glm::vec3 axis_direction(int axis, float sign, int zeros)
{
    return embedded(axis, zeros & 1 ? -0.0f : 0.0f, zeros & 2 ? -0.0f : 0.0f, sign);
}

} // namespace

TEST(TriangleIntersection, AxisParallelRaysWithSignedZeros)
{
    // Rays along each axis, both ways, with the two zero components +0 or -0 in all four
    // combinations. The unit triangle facing the axis, hit at (u, v) = (0.25, 0.5) from a
    // distance of 2: every number involved is exact, so both tests must give t = 2 and the
    // barycentrics exactly. On its edges (u = 0, and u + v = 1) the watertight test hits;
    // outside, both miss. The tilted triangle at its point (0.3, 0.5) against the reference.
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : { 1.0f, -1.0f })
            for (int zeros = 0; zeros < 4; ++zeros) {
                const glm::vec3 a = embedded(axis, 0, 0, 0), b = embedded(axis, 1, 0, 0), c = embedded(axis, 0, 1, 0);
                Ray ray;
                ray.direction = axis_direction(axis, sign, zeros);
                ray.origin = embedded(axis, 0.25f, 0.5f, -2.0f * sign);
                const std::string where = describe(ray) + ", " + describe(a, b, c);
                const BothHits h = both(ray, a, b, c);
                ASSERT_TRUE(h.mt) << where;
                ASSERT_TRUE(h.watertight) << where;
                for (const cglib::TriangleHit& hit : { h.mt_hit, h.watertight_hit }) {
                    EXPECT_EQ(hit.t, 2.0f) << where;
                    EXPECT_EQ(hit.u, 0.25f) << where;
                    EXPECT_EQ(hit.v, 0.5f) << where;
                }
                for (const glm::vec2 edge : { glm::vec2(0.0f, 0.5f), glm::vec2(0.5f, 0.5f) }) {
                    ray.origin = embedded(axis, edge.x, edge.y, -2.0f * sign);
                    const BothHits e = both(ray, a, b, c);
                    ASSERT_TRUE(e.watertight) << "on the edge, " << describe(ray) << ", " << describe(a, b, c);
                    EXPECT_EQ(e.watertight_hit.t, 2.0f) << describe(ray);
                    EXPECT_EQ(e.watertight_hit.u, edge.x) << describe(ray);
                    EXPECT_EQ(e.watertight_hit.v, edge.y) << describe(ray);
                }
                ray.origin = embedded(axis, 0.75f, 0.5f, -2.0f * sign);
                const BothHits outside = both(ray, a, b, c);
                EXPECT_FALSE(outside.mt) << describe(ray) << ", " << describe(a, b, c);
                EXPECT_FALSE(outside.watertight) << describe(ray) << ", " << describe(a, b, c);

                Case oblique;
                oblique.name = "axis-parallel ray at the tilted triangle";
                oblique.tri = tilted;
                oblique.ray.direction = ray.direction;
                oblique.ray.origin = 0.2f * tilted.a + 0.3f * tilted.b + 0.5f * tilted.c - 3.0f * ray.direction;
                oblique.check_moller_trumbore = true;
                expect_accurate_hits(oblique);
            }
}

TEST(TriangleIntersection, RayStartingOnTheSurfaceHitsItAtZeroUnlessTminIsPositive)
{
    // What happens, as documented: a ray whose origin lies exactly on the triangle's plane
    // (exactly in the float coordinates) hits the triangle at t = 0 when tmin = 0, whichever
    // side it leaves to, and misses it with any tmin > 0. Two such planes: z = 0 and
    // x + y + z = 1 (the origin (0.25, 0.25, 0.5) is exactly on it).
    const Triangle flat = { v0, v1, v2 }, slanted = { glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1) };
    const std::pair<Triangle, glm::vec3> on_plane[]
        = { { flat, glm::vec3(0.25f, 0.25f, 0.0f) }, { slanted, glm::vec3(0.25f, 0.25f, 0.5f) } };
    const glm::vec3 directions[]
        = { glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(1, 2, 3), glm::vec3(-1, 2, -3) };
    for (const auto& [tri, origin] : on_plane)
        for (const glm::vec3& direction : directions) {
            Ray ray;
            ray.origin = origin;
            ray.direction = direction;
            const std::string where = describe(ray) + ", " + describe(tri.a, tri.b, tri.c);
            const BothHits h = both(ray, tri.a, tri.b, tri.c);
            ASSERT_TRUE(h.watertight) << where;
            EXPECT_EQ(h.watertight_hit.t, 0.0f) << where;
            ASSERT_TRUE(h.mt) << where;
            EXPECT_EQ(h.mt_hit.t, 0.0f) << where;
            ray.tmin = std::numeric_limits<float>::denorm_min();
            const BothHits later = both(ray, tri.a, tri.b, tri.c);
            EXPECT_FALSE(later.watertight) << where << ", tmin " << ray.tmin;
            EXPECT_FALSE(later.mt) << where << ", tmin " << ray.tmin;
        }

    // A hit point computed in float is off the plane by its rounding, to either side: a ray
    // leaving it with tmin = 0 misses its own triangle or hits it again, at a t whose step
    // along the normal, t * |d.n|, is within that rounding; for a grazing ray this t can be
    // large, so no fixed tmin keeps every ray off. An origin pushed off the plane along the
    // normal, to the side the ray leaves to, by more than the rounding does.
    const glm::dvec3 tilted_a(tilted.a), tilted_b(tilted.b), tilted_c(tilted.c);
    const glm::dvec3 normal = glm::normalize(glm::cross(tilted_b - tilted_a, tilted_c - tilted_a));
    // Rounding of (1 - s - r) a + s b + r c in float, per coordinate: a few ulps of the
    // largest coordinate (1.7); 8 ulps of 2 bound it generously.
    const double rounding = 8.0 * 2.0 * std::numeric_limits<float>::epsilon();
    const float push = 1e-5f; // > rounding (about 1.9e-6) and still tiny for a triangle of size 1
    std::mt19937 rng(47);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int again = 0;
    const int rays = 1000;
    for (int i = 0; i < rays; ++i) {
        float s = unit(rng), r = unit(rng);
        if (s + r > 1.0f) {
            s = 1.0f - s;
            r = 1.0f - r;
        }
        Ray ray;
        ray.origin = (1.0f - s - r) * tilted.a + s * tilted.b + r * tilted.c;
        ray.direction = draw_vec3([&] { return unit(rng); }) - 0.5f;
        const std::string where = describe(ray) + ", " + describe(tilted.a, tilted.b, tilted.c);
        const double off_plane = glm::dot(glm::dvec3(ray.origin) - tilted_a, normal);
        ASSERT_LE(std::abs(off_plane), rounding) << where << ": the origin is off the plane by " << off_plane;
        const double along_normal = glm::dot(glm::dvec3(ray.direction), normal);
        cglib::TriangleHit hit;
        if (cglib::intersect_watertight(
                cglib::WatertightRay(ray), tilted.a, tilted.b, tilted.c, 0.0f, ray.tmax, &hit)) {
            ++again;
            EXPECT_LE(hit.t * std::abs(along_normal), rounding)
                << where << ": hit again at t " << hit.t << ", a step along the normal of "
                << hit.t * std::abs(along_normal) << ", more than the origin's rounding";
        }
        Ray pushed = ray;
        pushed.origin += float(along_normal > 0 ? push : -push) * glm::vec3(normal);
        EXPECT_FALSE(cglib::intersect_watertight(
            cglib::WatertightRay(pushed), tilted.a, tilted.b, tilted.c, 0.0f, pushed.tmax, &hit))
            << where << ": an origin pushed off by " << push << " along the normal still hits, at t " << hit.t;
    }
    std::cout << "[ report   ] " << again << " of " << rays
              << " rays leaving a float hit point hit their own triangle again with tmin = 0\n";
}

TEST(TriangleIntersection, WatertightHitsTrianglesWithHugeAndTinyCoordinates)
{
    // Coordinates of 1e30, where the products in the edge functions overflow float, and of
    // 1e-30, where they fall below it: the watertight test decides in double and still
    // hits, with t and (u, v) within an ulp of the reference (before, it missed). Moller-
    // Trumbore's determinant overflows or underflows likewise; its hits are only reported.
    int mt_hits = 0, cases = 0;
    for (const Case& c : inside_cases())
        for (float scale : { 1e30f, 1e-30f }) {
            Case s = scaled(c, scale);
            s.check_moller_trumbore = false;
            expect_accurate_hits(s);
            cglib::TriangleHit hit;
            mt_hits += cglib::intersect_moller_trumbore(s.ray, s.tri.a, s.tri.b, s.tri.c, 0.0f, s.ray.tmax, &hit);
            ++cases;
        }
    std::cout << "[ report   ] Moller-Trumbore hits " << mt_hits << " of " << cases
              << " rays at triangles scaled by 1e30 and 1e-30\n";

    // And the grid of shared edges at both scales: no ray slips through.
    for (float scale : { 1e30f, 1e-30f }) {
        const TriangleSoup soup = transformed(grid(8), scale, glm::vec3(0.0f));
        std::mt19937 rng(53);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        for (int i = 0; i < 3000; ++i) {
            // One draw per statement, y before x: the order g++ gave the test's rays.
            const float target_y = float(1 + rng() % 7);
            const float target_x = float(1 + rng() % 7);
            glm::vec3 target(target_x, target_y, 0.0f);
            if (i % 3 == 1)
                target.x += 0.5f;
            else if (i % 3 == 2)
                target += glm::vec3(0.5f, 0.5f, 0.0f);
            const float side = i % 2 ? 1.0f : -1.0f;
            const float origin_z = side * (0.5f + 10.0f * unit(rng));
            const float origin_y = 8.0f * unit(rng);
            const float origin_x = 8.0f * unit(rng);
            const glm::vec3 origin(origin_x, origin_y, origin_z);
            const Ray ray = ray_to(origin * scale, target * scale);
            const cglib::WatertightRay prepared(ray);
            bool hit_any = false;
            for (size_t t = 0; t < soup.num_triangles() && !hit_any; ++t) {
                const glm::vec3* v = &soup.vertices[3 * t];
                cglib::TriangleHit hit;
                hit_any = cglib::intersect_watertight(prepared, v[0], v[1], v[2], ray.tmin, ray.tmax, &hit);
            }
            ASSERT_TRUE(hit_any) << "ray " << i << ", " << describe(ray) << " slipped through the grid scaled by "
                                 << scale;
        }
    }
}
