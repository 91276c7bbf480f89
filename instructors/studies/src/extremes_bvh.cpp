// The BVH extremes (see jobs/extremes.h): scenes scaled by 1e-6 and 1e6, axis-parallel
// rays, rays starting on a surface, degenerate triangles, equal centres, each traversal
// against testing every triangle; and, reported only, the error of t on slivers.
#include "extremes_cases.h"
#include "tradeoffs_mesh.h"

#include <cglib/jobs/batch.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/rt/brute_force.h>
#include <cglib/rt/triangle_intersection.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace cglib::jobs {
namespace {

using namespace tradeoffs;

// One random number a statement, so that every compiler makes the same meshes and rays.
template <class Draw> glm::vec3 draw_vec3(Draw&& draw)
{
    const float x = draw();
    const float y = draw();
    const float z = draw();
    return { x, y, z };
}

TriangleSoup random_triangles(int count, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    TriangleSoup soup;
    for (int i = 0; i < count; ++i) {
        const glm::vec3 centre = draw_vec3([&] { return unit(random); });
        const float size = 0.005f * std::pow(100.0f, unit(random));
        const glm::vec3 a = centre + size * draw_vec3([&] { return unit(random) - 0.5f; });
        const glm::vec3 b = centre + size * draw_vec3([&] { return unit(random) - 0.5f; });
        const glm::vec3 c = centre + size * draw_vec3([&] { return unit(random) - 0.5f; });
        add_triangle(soup, a, b, c);
    }
    return soup;
}

TriangleSoup joined(TriangleSoup a, const TriangleSoup& b)
{
    for (size_t t = 0; t < b.num_triangles(); ++t)
        add_triangle(a, b.vertices[3 * t], b.vertices[3 * t + 1], b.vertices[3 * t + 2]);
    return a;
}

TriangleSoup scaled(TriangleSoup soup, float scale)
{
    for (glm::vec3& v : soup.vertices)
        v *= scale;
    return soup;
}

// A flat n x n grid of unit quads in z = 0: boxes flat but for the padding.
TriangleSoup grid(int n)
{
    TriangleSoup soup;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const glm::vec3 a(float(x), float(y), 0.0f), b(float(x + 1), float(y), 0.0f),
                c(float(x + 1), float(y + 1), 0.0f), d(float(x), float(y + 1), 0.0f);
            add_triangle(soup, a, b, c);
            add_triangle(soup, a, c, d);
        }
    return soup;
}

// Triangles p, -p, q with q inside the box of p and -p: every box centre is the origin.
TriangleSoup same_centre(int count, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    TriangleSoup soup;
    for (int i = 0; i < count; ++i) {
        const glm::vec3 p = draw_vec3([&] { return unit(random); });
        const glm::vec3 q = glm::abs(p) * draw_vec3([&] { return unit(random); });
        add_triangle(soup, p, -p, q);
    }
    return soup;
}

// Exactly degenerate triangles: collinear (a, midpoint, b), two equal vertices (a, a, b)
// and points (a, a, a). The coordinates are multiples of 1/1024 in [0, 1], so that the
// midpoints are exact and nothing rounds them into slivers.
TriangleSoup degenerate(int count, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> step(0, 512);
    auto point = [&] { return draw_vec3([&] { return 2.0f * float(step(random)) / 1024.0f; }); };
    TriangleSoup soup;
    for (int i = 0; i < count; ++i) {
        const glm::vec3 a = point(), b = point();
        if (i % 3 == 0)
            add_triangle(soup, a, 0.5f * (a + b), b);
        else if (i % 3 == 1)
            add_triangle(soup, a, a, b);
        else
            add_triangle(soup, a, a, a);
    }
    return soup;
}

glm::vec3 random_direction(std::mt19937& random)
{
    std::normal_distribution<float> normal(0.0f, 1.0f);
    glm::vec3 d;
    do
        d = draw_vec3([&] { return normal(random); });
    while (glm::length(d) < 1e-3f);
    return glm::normalize(d);
}

void bounds(const TriangleSoup& soup, glm::vec3* lo, glm::vec3* hi)
{
    soup_bounds(soup, lo, hi);
}

// Rays from around the scene in random directions, and rays aimed at edges and vertices.
std::vector<Ray> mixed_rays(const TriangleSoup& soup, int count, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_int_distribution<size_t> pick(0, soup.vertices.size() - 1);
    glm::vec3 lo, hi;
    bounds(soup, &lo, &hi);
    const glm::vec3 size = hi - lo;
    std::vector<Ray> rays;
    for (int i = 0; i < count; ++i) {
        Ray ray;
        if (i % 2 == 0) {
            ray.origin = lo - 0.5f * size + 2.0f * size * draw_vec3([&] { return unit(random); });
            ray.direction = random_direction(random);
        } else {
            const size_t corner = pick(random);
            const size_t next = corner - corner % 3 + (corner + 1) % 3;
            const float s = i % 8 == 1 ? 0.0f : unit(random);
            const glm::vec3 target = soup.vertices[corner] + s * (soup.vertices[next] - soup.vertices[corner]);
            ray.direction = random_direction(random);
            ray.origin = target - (0.5f + unit(random)) * glm::length(size) * ray.direction;
        }
        rays.push_back(ray);
    }
    return rays;
}

// Directions +-X, +-Y, +-Z with the other components +0 or -0; half the origins on a
// vertex's coordinates, the slab planes of some box.
std::vector<Ray> axis_parallel_rays(const TriangleSoup& soup, int count, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_int_distribution<size_t> pick(0, soup.vertices.size() - 1);
    glm::vec3 lo, hi;
    bounds(soup, &lo, &hi);
    const glm::vec3 size = glm::max(hi - lo, glm::vec3(1.0f));
    std::vector<Ray> rays;
    for (int i = 0; i < count; ++i) {
        Ray ray;
        ray.origin = lo - 0.25f * size + 1.5f * size * draw_vec3([&] { return unit(random); });
        const int axis = int(random() % 3);
        for (int a = 0; a < 3; ++a)
            ray.direction[a] = random() % 2 ? 0.0f : -0.0f;
        ray.direction[axis] = random() % 2 ? 1.0f : -1.0f;
        if (random() % 2)
            for (int a = 0; a < 3; ++a)
                if (a != axis)
                    ray.origin[a] = soup.vertices[pick(random)][a];
        rays.push_back(ray);
    }
    return rays;
}

// Origins on a triangle (a point inside it, in float), directions random, tmin 0.
std::vector<Ray> rays_from_surfaces(const TriangleSoup& soup, int count, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_int_distribution<size_t> pick(0, soup.num_triangles() - 1);
    std::vector<Ray> rays;
    for (int i = 0; i < count; ++i) {
        const size_t t = pick(random);
        const float u = unit(random);
        const float v = (1.0f - u) * unit(random);
        const glm::vec3* p = &soup.vertices[3 * t];
        Ray ray;
        ray.origin = p[0] + u * (p[1] - p[0]) + v * (p[2] - p[0]);
        ray.direction = random_direction(random);
        rays.push_back(ray);
    }
    return rays;
}

// Every configuration: the sheet's builder and traversal, and the framework's.
std::vector<BvhConfig> configs()
{
    std::vector<BvhConfig> list(1);
    BvhConfig sah;
    sah.builder = "sah";
    sah.max_triangles_in_leaf = 4;
    sah.traversal = "iterative";
    list.push_back(sah);
    BvhConfig median_iterative;
    median_iterative.traversal = "iterative";
    list.push_back(median_iterative);
    return list;
}

std::string config_name(const BvhConfig& c)
{
    return format("%s (leaf %d), %s", c.builder.c_str(), c.max_triangles_in_leaf, c.traversal.c_str());
}

// The rays on which a traversal and brute force disagree: one hits and the other not, or
// their t differ by more than 1e-6 relative (equal t on two triangles are the same hit).
// The detail also counts the rays that hit at all.
ExtremeResult compare(const Extreme& extreme, const TriangleSoup& soup, const std::vector<Ray>& rays)
{
    ExtremeResult result { extreme, 0.0, "" };
    const auto shared = std::make_shared<const TriangleSoup>(soup);
    std::string first;
    int total = 0, hits = 0;
    for (const BvhConfig& config : configs()) {
        const std::shared_ptr<const BVH> bvh = build_bvh(shared, config);
        const BvhQueries queries = bvh_queries(config);
        for (size_t i = 0; i < rays.size(); ++i) {
            Intersection nearest;
            const bool b = brute_force(soup, rays[i], config.intersector, &nearest);
            const float t_brute = b ? nearest.t : rays[i].tmax;
            Intersection isect;
            const bool h = queries.nearest(*bvh, rays[i], &isect);
            hits += h ? 1 : 0;
            const bool wrong = b != h || (b && std::abs(isect.t - t_brute) > 1e-6f * std::abs(t_brute));
            if (wrong) {
                ++total;
                if (first.empty())
                    first = format("first: ray %zu, %s: BVH %s t %.9g, brute force %s t %.9g", i,
                        config_name(config).c_str(), h ? "hit" : "no hit", double(isect.t), b ? "hit" : "no hit",
                        double(t_brute));
            }
        }
    }
    result.error = total;
    result.detail
        = format("%d of %zu rays x %zu configurations disagree (%d hits)", total, rays.size(), configs().size(), hits)
        + (first.empty() ? "" : "; " + first);
    return result;
}

// Slivers: triangles of length 1 and widths from 1e-2 down to 1e-6, turned at random,
// hit at an interior point from 1 to 10 lengths away.
ExtremeResult sliver_t_error(const Extreme& extreme, TriangleIntersector intersector)
{
    std::mt19937 random(13);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<double> errors;
    int misses = 0, rays = 0;
    for (int i = 0; i < 20000; ++i) {
        const float width = std::pow(10.0f, -2.0f - 4.0f * unit(random));
        const glm::vec3 along = random_direction(random);
        glm::vec3 across = glm::normalize(glm::cross(along, random_direction(random)));
        const glm::vec3 centre = draw_vec3([&] { return unit(random) - 0.5f; });
        const glm::vec3 v0 = centre, v1 = centre + along, v2 = centre + 0.5f * along + width * across;
        const float u = 0.2f + 0.3f * unit(random); // u, v >= 0.2 and u + v <= 0.8
        const float v = 0.2f + 0.3f * unit(random);
        const glm::vec3 target = v0 + u * (v1 - v0) + v * (v2 - v0);
        Ray ray;
        ray.direction = random_direction(random);
        ray.origin = target - (1.0f + 9.0f * unit(random)) * ray.direction;
        TriangleHit hit;
        const bool h = intersector == TriangleIntersector::Watertight
            ? intersect_watertight(WatertightRay(ray), v0, v1, v2, 0.0f, 1e30f, &hit)
            : intersect_moller_trumbore(ray, v0, v1, v2, 0.0f, 1e30f, &hit);
        ++rays;
        if (!h) {
            ++misses;
            continue;
        }
        errors.push_back(relative_t_error(ray, v0, v1, v2, hit.t));
    }
    const ErrorQuantiles q = quantiles(errors);
    return { extreme, q.max,
        format("relative t error median %.2g, 99th percentile %.2g, largest %.2g; %d of %d aimed rays missed", q.median,
            q.p99, q.max, misses, rays) };
}

// Exactly collinear triangles, hit where the segment is: by the header's promise never.
ExtremeResult collinear_hits(const Extreme& extreme)
{
    std::mt19937 random(17);
    std::uniform_int_distribution<int> step(0, 512);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    auto point = [&] { return draw_vec3([&] { return 2.0f * float(step(random)) / 1024.0f; }); };
    int moller = 0, watertight = 0;
    const int rays = 30000;
    for (int i = 0; i < rays; ++i) {
        const glm::vec3 a = point(), b = point(), m = 0.5f * (a + b);
        Ray ray;
        ray.direction = random_direction(random);
        ray.origin = a + unit(random) * (b - a) - 2.0f * ray.direction;
        TriangleHit hit;
        moller += intersect_moller_trumbore(ray, a, m, b, 0.0f, 1e30f, &hit) ? 1 : 0;
        watertight += intersect_watertight(WatertightRay(ray), a, m, b, 0.0f, 1e30f, &hit) ? 1 : 0;
    }
    return { extreme, double(std::max(moller, watertight)),
        format("Moller-Trumbore hits %d, watertight %d of %d: rounding makes the segment a sliver", moller, watertight,
            rays) };
}

} // namespace

std::vector<ExtremeCase> bvh_extreme_cases()
{
    std::vector<ExtremeCase> cases;
    const std::string traversals
        = "rays on which a traversal (median/recursive, SAH/iterative, median/iterative) and testing every triangle "
          "disagree";
    auto scene = [] { return joined(random_triangles(1500, 1), sphere_mesh(16, 32)); };
    {
        const Extreme e { "BvhExtremes.SceneScaledBy1eMinus6HitsEqualBruteForce", "BVH",
            "1500 random triangles and a sphere, scaled by 1e-6; 2000 random and edge-aimed rays", traversals, 0.0 };
        cases.push_back({ e, [e, scene] {
                             const TriangleSoup soup = scaled(scene(), 1e-6f);
                             return compare(e, soup, mixed_rays(soup, 2000, 2));
                         } });
    }
    {
        const Extreme e { "BvhExtremes.SceneScaledBy1e6HitsEqualBruteForce", "BVH",
            "1500 random triangles and a sphere, scaled by 1e6; 2000 random and edge-aimed rays", traversals, 0.0 };
        cases.push_back({ e, [e, scene] {
                             const TriangleSoup soup = scaled(scene(), 1e6f);
                             return compare(e, soup, mixed_rays(soup, 2000, 3));
                         } });
    }
    {
        const Extreme e { "BvhExtremes.AxisParallelRaysHitEqualBruteForce", "BVH",
            "a flat 32x32 grid and 500 random triangles; 2000 rays along +-X, +-Y, +-Z with +-0 "
            "components, half from vertex coordinates",
            traversals, 0.0 };
        cases.push_back({ e, [e] {
                             const TriangleSoup soup = joined(grid(32), scaled(random_triangles(500, 4), 32.0f));
                             return compare(e, soup, axis_parallel_rays(soup, 2000, 5));
                         } });
    }
    {
        const Extreme e { "BvhExtremes.RaysStartingOnASurfaceHitEqualBruteForce", "BVH",
            "1500 random triangles; 2000 rays from points on them, tmin 0", traversals, 0.0 };
        cases.push_back({ e, [e] {
                             const TriangleSoup soup = random_triangles(1500, 6);
                             return compare(e, soup, rays_from_surfaces(soup, 2000, 7));
                         } });
    }
    {
        const Extreme e { "BvhExtremes.AllTrianglesDegenerateHitEqualBruteForce", "BVH",
            "500 exactly degenerate triangles (collinear, two equal vertices, points); 2000 random and "
            "edge-aimed rays",
            traversals, 0.0 };
        cases.push_back({ e, [e] {
                             const TriangleSoup soup = degenerate(500, 8);
                             return compare(e, soup, mixed_rays(soup, 2000, 9));
                         } });
    }
    {
        const Extreme e { "BvhExtremes.AllCentresEqualHitsEqualBruteForce", "BVH",
            "500 different triangles whose boxes share one centre; 2000 random and edge-aimed rays", traversals, 0.0 };
        cases.push_back({ e, [e] {
                             const TriangleSoup soup = same_centre(500, 10);
                             return compare(e, soup, mixed_rays(soup, 2000, 11));
                         } });
    }
    {
        const Extreme e { "", "Intersection",
            "exactly collinear triangles (a, midpoint, b) on a 1/512 grid, 30000 rays aimed at the segment "
            "(reported only)",
            "rays that hit, of 30000; the header promises none", std::numeric_limits<double>::quiet_NaN() };
        cases.push_back({ e, [e] { return collinear_hits(e); } });
    }
    for (TriangleIntersector intersector : { TriangleIntersector::MollerTrumbore, TriangleIntersector::Watertight }) {
        const Extreme e { "", "Intersection",
            std::string("slivers of length 1 and width 1e-2 to 1e-6, ") + intersector_name(intersector)
                + " (reported only)",
            "largest |t - t in double| / t over 20000 rays at interior points",
            std::numeric_limits<double>::quiet_NaN() };
        cases.push_back({ e, [e, intersector] { return sliver_t_error(e, intersector); } });
    }
    return cases;
}

} // namespace cglib::jobs
