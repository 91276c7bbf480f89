// The renderer's pictures: exact against brute-force references for the AABB count and the
// shaded image, shadows without acne or leaks, watertight in a closed room, and what the
// debug views show.
#include "bvh_build.h"
#include "render_test_scenes.h"
#include "renderer_test_support.h"
#include "test_support.h"

#include <cglib/core/heatmap.h>
#include <cglib/methods/bvh_traversal.h>
#include <cglib/oracles/srgb.h>
#include <cglib/rt/brute_force.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/renderer.h>
#include <cglib/rt/scene_file.h>
#include <cglib/rt/triangle_intersection.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

using namespace cglib_test;
using cglib::Camera;
using cglib::Frame;
using cglib::RenderControl;
using cglib::Renderer;
using cglib::RenderMode;
using cglib::RenderSettings;

TEST(Renderer, CameraInsideAClosedMeshSeesNoBackground)
{
    // 6 * 48 * 48 * 2 = 27648 triangles meeting at edges in every direction.
    const TriangleSoup soup = cglib_test::cube_sphere(48, 3.0f, { 0.3f, -0.2f, 0.1f });
    BvhConfig config;
    config.intersector = TriangleIntersector::Watertight;
    const BVH bvh = make_bvh(soup, config);
    RenderSettings settings;
    settings.mode = RenderMode::Normals;
    settings.background = { 1.0f, 0.0f, 1.0f }; // no normal maps to magenta: (n + 1) / 2 = (1, 0, 1) is no unit n
    const glm::vec3 eye(0.9f, 0.4f, -0.5f);
    const glm::vec3 targets[] = { { 5, 0.4f, -0.5f }, { -5, 0.1f, 0 }, { 0.9f, 5, -0.4f }, { 1, -5, -0.5f },
        { 0.9f, 0.4f, 5 }, { 0.8f, 0.4f, -5 }, { 3, 2, 1 }, { -2, -3, -4 } };
    for (const glm::vec3& target : targets) {
        const Camera camera(
            eye, target, std::abs(target.y) > 4 ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0), 90.0f, 128, 128);
        const Frame frame = render(bvh, settings, camera);
        for (int y = 0; y < 128; ++y)
            for (int x = 0; x < 128; ++x)
                ASSERT_NE(glm::vec3(frame.color.pixel(x, y)), settings.background)
                    << "pixel (" << x << ", " << y << ") looking at (" << target.x << ", " << target.y << ", "
                    << target.z << ") sees the background through the closed mesh";
    }
}

namespace {

// Entry distance of the ray o + t d (t >= 0) into the box [lo, hi] in double, or -1.
double box_entry(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi)
{
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        const double inv = 1.0 / d[a];
        double near = (lo[a] - o[a]) * inv, far = (hi[a] - o[a]) * inv;
        if (near > far)
            std::swap(near, far);
        t0 = std::max(t0, near);
        t1 = std::min(t1, far);
    }
    return t0 <= t1 ? t0 : -1.0;
}

} // namespace

TEST(Renderer, ShadowsHaveNoAcneAndNoLeaksAtAnyScale)
{
    // A floor with a box floating above it, scaled by s and moved by `shift`: every floor
    // pixel must be lit or shadowed exactly as the double-precision answer says, which fails
    // for any fixed epsilon at one end of these scales (acne when too small, light leaking
    // under the box when too large).
    const glm::dvec3 light = glm::normalize(glm::dvec3(0.3, 1.0, 0.2));
    const glm::dvec3 box_lo(-1, 1, -1), box_hi(1, 2, 1);
    for (TriangleIntersector intersector : { TriangleIntersector::MollerTrumbore, TriangleIntersector::Watertight })
        for (double s : { 1e-4, 1.0, 1e5 })
            for (double shift : { 0.0, 3000.0 }) {
                auto place = [&](glm::dvec3 p) { return glm::vec3(s * (p + glm::dvec3(shift, 0.0, -shift))); };
                TriangleSoup soup;
                soup.materials = { { "grey", glm::vec3(0.5f) } };
                for (int i = 0; i < 8; ++i)
                    for (int j = 0; j < 8; ++j) {
                        const double x0 = -10 + 2.5 * i, z0 = -10 + 2.5 * j;
                        cglib_test::add_quad(soup, place({ x0, 0, z0 }), place({ x0, 0, z0 + 2.5 }),
                            place({ x0 + 2.5, 0, z0 + 2.5 }), place({ x0 + 2.5, 0, z0 }));
                    }
                cglib_test::add_box(soup, place(box_lo), place(box_hi));
                BvhConfig config;
                config.intersector = intersector;
                const BVH bvh = make_bvh(soup, config);
                RenderSettings settings;
                settings.light_direction = glm::vec3(light);
                const Camera camera(place({ 0, 9, 11 }), place({ 0, 0, 0 }), { 0, 1, 0 }, 60.0f, 96, 72);
                const Frame frame = render(bvh, settings, camera);

                const float lit = 0.5f * (settings.ambient + (1.0f - settings.ambient) * static_cast<float>(light.y));
                const float dark = 0.5f * settings.ambient;
                int checked = 0;
                for (int y = 0; y < 72; ++y)
                    for (int x = 0; x < 96; ++x) {
                        const Ray ray = camera.ray(x + 0.5f, y + 0.5f);
                        // Back to the unscaled scene in double.
                        const glm::dvec3 o = glm::dvec3(ray.origin) / s - glm::dvec3(shift, 0.0, -shift);
                        const glm::dvec3 d = glm::normalize(glm::dvec3(ray.direction));
                        const double t = -o.y / d.y;
                        const glm::dvec3 p = o + t * d;
                        if (!(t > 0) || std::abs(p.x) > 9.5 || std::abs(p.z) > 9.5)
                            continue;
                        const double to_box = box_entry(o, d, box_lo, box_hi);
                        if (to_box >= 0.0 && to_box < t + 0.1)
                            continue; // the box or its edge is in front
                        // Skip the penumbra-free but rounding-sensitive border of the shadow.
                        int shadowed = 0;
                        for (glm::dvec3 q : { p, p + glm::dvec3(0.05, 0, 0), p - glm::dvec3(0.05, 0, 0),
                                 p + glm::dvec3(0, 0, 0.05), p - glm::dvec3(0, 0, 0.05) })
                            shadowed += box_entry(q, light, box_lo, box_hi) >= 0.0;
                        if (shadowed != 0 && shadowed != 5)
                            continue;
                        const float expected = shadowed ? dark : lit;
                        ++checked;
                        ASSERT_NEAR(frame.color.pixel(x, y).g, expected, 1e-4f)
                            << "floor pixel (" << x << ", " << y << ") should be " << (shadowed ? "shadowed" : "lit")
                            << " at scale " << s << ", shift " << shift << ", "
                            << (intersector == TriangleIntersector::Watertight ? "watertight" : "moller");
                    }
                EXPECT_GT(checked, 96 * 72 / 3) << "most pixels must see the floor";
            }
}

namespace {

// The slab test in double: 1 if the ray meets the box within [tmin, tmax], 0 if it misses
// by more than rounding, -1 if it misses by less (a grazing ray), where the float test,
// conservative by design so that it never loses a hit (see AABB::intersect), may say hit.
int double_slab_test(const Ray& ray, const AABB& box)
{
    double t0 = ray.tmin, t1 = ray.tmax;
    for (int a = 0; a < 3; ++a) {
        const double o = ray.origin[a], d = ray.direction[a];
        if (d == 0.0) {
            if (o < box.min[a] || o > box.max[a])
                return 0;
            continue;
        }
        double near = (box.min[a] - o) / d, far = (box.max[a] - o) / d;
        if (near > far)
            std::swap(near, far);
        t0 = std::max(t0, near);
        t1 = std::min(t1, far);
    }
    if (t0 <= t1)
        return 1;
    // AABB::intersect widens the interval by about 2^-20 of t; 1e-5 covers that.
    const double scale = std::max({ std::abs(t0), std::abs(t1), 1e-30 });
    return t0 - t1 <= 1e-5 * scale ? -1 : 0;
}

} // namespace

TEST(Renderer, AabbIntersectionCountEqualsBruteForceOverAllNodes)
{
    const cglib::SceneFile scene = cglib::load_scene(std::string(CGLIB_ASSETS_DIR) + "/scenes/small_room.glb");
    for (std::string builder : { "median", "sah" }) {
        BvhConfig config;
        config.builder = builder;
        const BVH bvh = make_bvh(scene.soup, config);
        const cglib::CameraView& c = scene.camera.value();
        const Camera camera(c.eye, c.target, c.up, c.vertical_fov_degrees, 80, 60);
        RenderSettings settings;
        settings.mode = RenderMode::AabbIntersectionCount;
        const Frame frame = render(bvh, settings, camera);
        int grazing = 0;
        for (int y = 0; y < 60; y += 3)
            for (int x = 0; x < 80; x += 3) {
                const Ray ray = camera.ray(x + 0.5f, y + 0.5f);
                int at_least = 0, at_most = 0;
                for (const BVH::Node& node : bvh.nodes) {
                    const int answer = double_slab_test(ray, node.aabb);
                    at_least += answer == 1;
                    at_most += answer != 0;
                }
                grazing += at_most != at_least;
                const float count = frame.heat[static_cast<size_t>(y * 80 + x)];
                ASSERT_TRUE(count >= at_least && count <= at_most)
                    << "pixel (" << x << ", " << y << "): the renderer counts " << count << " boxes, the brute force "
                    << at_least << (at_most != at_least ? " to " + std::to_string(at_most) : std::string()) << " of "
                    << bvh.nodes.size() << (builder == "sah" ? " (SAH)" : " (median)");
            }
        EXPECT_LT(grazing, 10) << "too many grazing rays for the comparison to mean much";
    }
}

namespace {

struct LightCounts {
    int lit = 0, shadowed = 0;
};

// Renders Shaded through the BVH and compares every pixel with a brute-force render that
// uses the same shading functions but no BVH at all.
LightCounts expect_shaded_equals_brute_force(
    const TriangleSoup& soup, const Camera& camera, const RenderSettings& settings = {})
{
    const BVH bvh = make_bvh(soup); // watertight, as the brute force
    const Frame frame = render(bvh, settings, camera);
    const glm::vec3 light = glm::normalize(settings.light_direction);
    LightCounts counts;
    for (int y = 0; y < camera.height(); ++y)
        for (int x = 0; x < camera.width(); ++x) {
            const Ray ray = camera.ray(x + 0.5f, y + 0.5f);
            Intersection isect;
            glm::vec3 expected = settings.background;
            if (cglib::brute_force(soup, ray, cglib::TriangleIntersector::Watertight, &isect)) {
                const cglib::SurfacePoint surface = cglib::surface_point(soup, ray, isect);
                Ray shadow;
                Intersection blocker;
                const bool lit = cglib::shadow_ray(surface, light, &shadow)
                    && !cglib::brute_force(soup, shadow, cglib::TriangleIntersector::Watertight, &blocker);
                (lit ? counts.lit : counts.shadowed) += 1;
                expected = cglib::shade_diffuse(surface, light, settings.ambient, lit);
            }
            const glm::vec3 actual(frame.color.pixel(x, y));
            if (actual == expected)
                continue;
            // The one allowed difference: two triangles hit at exactly the same t (a shared
            // edge), where the BVH may meet the other one first.
            Intersection via_bvh;
            EXPECT_TRUE(cglib::intersect_nearest(bvh, ray, &via_bvh) && via_bvh.t == isect.t
                && via_bvh.triangle != isect.triangle)
                << "pixel (" << x << ", " << y << "): rendered (" << actual.r << ", " << actual.g << ", " << actual.b
                << "), brute force (" << expected.r << ", " << expected.g << ", " << expected.b << "), triangle "
                << isect.triangle << " at t = " << isect.t;
            if (::testing::Test::HasFailure())
                return counts;
        }
    return counts;
}

} // namespace

TEST(Renderer, ShadedEqualsBruteForceRenderOfTheSmallRoom)
{
    // The room is closed, so the sun reaches no pixel: every shadow ray must be occluded.
    const cglib::SceneFile scene = cglib::load_scene(std::string(CGLIB_ASSETS_DIR) + "/scenes/small_room.glb");
    const cglib::CameraView& c = scene.camera.value();
    const LightCounts counts
        = expect_shaded_equals_brute_force(scene.soup, Camera(c.eye, c.target, c.up, c.vertical_fov_degrees, 160, 120));
    EXPECT_EQ(counts.lit + counts.shadowed, 160 * 120) << "inside the room every pixel sees a wall";
}

TEST(Renderer, ShadedEqualsBruteForceRenderWithCastShadows)
{
    RenderSettings low_sun;
    low_sun.light_direction = { 1.0f, 0.6f, 0.4f }; // long shadows
    const LightCounts counts = expect_shaded_equals_brute_force(clutter_scene(), clutter_camera(120, 90), low_sun);
    EXPECT_GT(counts.lit, 120 * 90 / 10) << "the comparison needs lit pixels";
    EXPECT_GT(counts.shadowed, 120 * 90 / 50) << "the comparison needs shadowed pixels";
}

TEST(Renderer, IntersectionTimeIsPositiveAndShownWithALegend)
{
    const TriangleSoup soup = clutter_scene();
    const BVH bvh = make_bvh(soup);
    RenderSettings settings;
    settings.mode = RenderMode::BvhIntersectionTime;
    const Renderer renderer(bvh, iterative_queries(), settings);
    Frame frame;
    renderer.render(clutter_camera(40, 30), frame);
    ASSERT_EQ(frame.heat.size(), 40u * 30u);
    for (size_t i = 0; i < frame.heat.size(); ++i)
        ASSERT_TRUE(std::isfinite(frame.heat[i]) && frame.heat[i] >= 0.0f)
            << "pixel " << i << ": " << frame.heat[i] << " us";
    const Image image = renderer.display_image(frame);
    EXPECT_EQ(image.width(), 40);
    EXPECT_EQ(image.height(), 30 + cglib::heatmap_legend_height(40));
}

TEST(Renderer, AabbIntersectionCountEqualsTheBvhsCountOverEveryNode)
{
    // The renderer counts down the tree; BVH::count_aabb_intersections tests every node.
    const TriangleSoup soup = cglib_test::cube_sphere(16, 2.0f, { 0, 0, 0 });
    TriangleSoup scene = clutter_scene();
    for (size_t i = 0; i < soup.vertices.size(); ++i) {
        scene.vertices.push_back(soup.vertices[i] + glm::vec3(0, 4, 0));
        scene.normals.push_back(soup.normals[i]);
    }
    scene.material_ids.resize(scene.vertices.size() / 3, 0);
    for (std::string builder : { "median", "sah" }) {
        BvhConfig config;
        config.builder = builder;
        const BVH bvh = make_bvh(scene, config);
        RenderSettings settings;
        settings.mode = RenderMode::AabbIntersectionCount;
        const Camera camera = clutter_camera(64, 48);
        const Frame frame = render(bvh, settings, camera);
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x)
                ASSERT_EQ(frame.heat[static_cast<size_t>(y * 64 + x)],
                    cglib::count_aabb_intersections(bvh, camera.ray(x + 0.5f, y + 0.5f)))
                    << "pixel (" << x << ", " << y << ")" << (builder == "sah" ? " (SAH)" : " (median)");
    }
}

TEST(Renderer, CameraInsideTheSmallRoomSeesNoBackground)
{
    const cglib::SceneFile scene = cglib::load_scene(std::string(CGLIB_ASSETS_DIR) + "/scenes/small_room.glb");
    const BVH bvh = make_bvh(scene.soup); // watertight by default
    RenderSettings settings;
    settings.mode = RenderMode::Normals;
    settings.background = { 1.0f, 0.0f, 1.0f }; // no unit normal maps to magenta
    const cglib::CameraView& c = scene.camera.value();
    const glm::vec3 forward = c.target - c.eye;
    // The scene's view, the view behind it, and straight up and down.
    const std::pair<glm::vec3, glm::vec3> views[]
        = { { forward, c.up }, { -forward, c.up }, { c.up, forward }, { -c.up, forward } };
    for (const auto& [direction, up] : views) {
        const Camera camera(c.eye, c.eye + direction, up, 100.0f, 96, 72);
        const Frame frame = render(bvh, settings, camera);
        for (int y = 0; y < 72; ++y)
            for (int x = 0; x < 96; ++x)
                ASSERT_NE(glm::vec3(frame.color.pixel(x, y)), settings.background)
                    << "pixel (" << x << ", " << y << ") sees out of the closed room, looking along (" << direction.x
                    << ", " << direction.y << ", " << direction.z << ")";
    }
}

TEST(Renderer, NormalsShowTheShadingNormalAsHalfPlusHalf)
{
    // A quad facing +z whose vertex normals all point to (0.6, 0, 0.8): a saved PNG holds
    // ((0.6, 0, 0.8) + 1) / 2 * 255 = (204, 128, 230) wherever the quad is seen.
    TriangleSoup soup;
    soup.materials = { { "grey", glm::vec3(0.5f) } };
    cglib_test::add_quad(soup, { -1, -1, 0 }, { 1, -1, 0 }, { 1, 1, 0 }, { -1, 1, 0 });
    for (glm::vec3& n : soup.normals)
        n = { 0.6f, 0.0f, 0.8f };
    const BVH bvh = make_bvh(soup);
    RenderSettings settings;
    settings.mode = RenderMode::Normals;
    const Frame frame = render(bvh, settings, Camera({ 0, 0, 3 }, { 0, 0, 0 }, { 0, 1, 0 }, 30.0f, 32, 32));
    const auto dir = cglib_test::scratch_dir();
    frame.color.save((dir / "normals.png").string());
    const Image saved = Image::load((dir / "normals.png").string());
    // Reading back decodes sRGB; encode again to compare the file's 8-bit values.
    auto byte = [](float linear) {
        const double c = cglib::oracles::srgb_encode(linear);
        return static_cast<int>(std::lround(c * 255.0));
    };
    const glm::vec4 centre = saved.pixel(16, 16);
    EXPECT_EQ(byte(centre.r), 204);
    EXPECT_EQ(byte(centre.g), 128);
    EXPECT_EQ(byte(centre.b), 230);
}
