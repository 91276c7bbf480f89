// Renderer: independent of threads and tiles, stoppable, its settings checked. Its pictures
// against brute-force references: renderer_pictures_test.cpp.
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

TEST(Renderer, ImageDoesNotDependOnThreadCountOrTileSize)
{
    const TriangleSoup soup = clutter_scene();
    const BVH bvh = make_bvh(soup);
    const Camera camera = clutter_camera(97, 61); // sizes that leave partial tiles
    for (RenderMode mode : { RenderMode::Shaded, RenderMode::Normals, RenderMode::AabbIntersectionCount }) {
        RenderSettings settings;
        settings.mode = mode;
        settings.threads = 1;
        const Frame reference = render(bvh, settings, camera);
        for (int threads : { 2, 3, 8 })
            for (int tile_size : { 1, 7, 32, 500 }) {
                settings.threads = threads;
                settings.tile_size = tile_size;
                EXPECT_TRUE(same_bits(render(bvh, settings, camera), reference))
                    << cglib::render_mode_name(mode) << " differs with " << threads << " threads, tile size "
                    << tile_size;
            }
    }
}

TEST(Renderer, StopsBetweenTilesAndKeepsTheRest)
{
    const TriangleSoup soup = clutter_scene();
    const BVH bvh = make_bvh(soup);
    const Camera camera = clutter_camera(64, 64);
    RenderSettings settings;
    settings.threads = 2;
    settings.tile_size = 8; // 64 tiles
    Frame frame;
    frame.width = 64;
    frame.height = 64;
    frame.color = Image(64, 64);
    const glm::vec4 marker(-1.0f);
    for (glm::vec4& p : frame.color.pixels())
        p = marker;
    RenderControl control;
    std::atomic<int> tiles_done { 0 };
    control.on_tile_done = [&](const cglib::Tile&) {
        ++tiles_done;
        control.stop = true;
    };
    const cglib::RenderStatistics statistics
        = Renderer(bvh, iterative_queries(), settings).render(camera, frame, &control);
    EXPECT_FALSE(statistics.completed);
    EXPECT_LE(tiles_done.load(), 2) << "each of the 2 workers may finish the tile it was on";
    EXPECT_EQ(control.progress.done(), tiles_done.load());
    EXPECT_EQ(control.progress.total(), 64);
    int kept = 0;
    for (const glm::vec4& p : frame.color.pixels())
        kept += (p == marker);
    EXPECT_EQ(kept, 64 * 64 - 64 * tiles_done.load()) << "pixels of tiles never started keep their values";
}

TEST(Renderer, CountsItsTestsTheSameWithAnyThreadsOrTiles)
{
    const TriangleSoup soup = clutter_scene();
    const BVH bvh = make_bvh(soup);
    const Camera camera = clutter_camera(97, 61);
    RenderSettings settings;
    settings.threads = 1;
    Frame first;
    const std::uint64_t reference = Renderer(bvh, iterative_queries(), settings).render(camera, first).tests;
    EXPECT_GT(reference, 97u * 61u) << "at least a box test per ray";
    for (int threads : { 2, 3 })
        for (int tile_size : { 1, 7, 500 }) {
            settings.threads = threads;
            settings.tile_size = tile_size;
            Frame frame;
            EXPECT_EQ(Renderer(bvh, iterative_queries(), settings).render(camera, frame).tests, reference)
                << threads << " threads, tile size " << tile_size;
        }
}

TEST(Renderer, StopsOnceItsTestsPassTheBound)
{
    // Squares stacked at one place: every ray that meets them visits every leaf.
    TriangleSoup soup;
    soup.materials = { { "grey", { 0.5f, 0.5f, 0.5f } } };
    for (int i = 0; i < 400; ++i)
        cglib_test::add_quad(soup, { -1, -1, 0 }, { 1, -1, 0 }, { 1, 1, 0 }, { -1, 1, 0 });
    const BVH bvh = make_bvh(soup);
    const Camera camera({ 0.0f, 0.0f, 3.0f }, { 0.0f, 0.0f, 0.0f }, { 0.0f, 1.0f, 0.0f }, 50.0f, 64, 64);
    RenderSettings settings;
    settings.mode = RenderMode::Normals;
    for (int threads : { 1, 2 }) {
        settings.threads = threads;
        settings.tile_size = 8;
        Frame whole;
        const cglib::RenderStatistics full = Renderer(bvh, iterative_queries(), settings).render(camera, whole);
        ASSERT_TRUE(full.completed);
        ASSERT_GT(full.tests, 8 * cglib::test_count_step) << "the scene is too small for the test";

        RenderControl control;
        control.max_tests = full.tests / 4;
        Frame frame;
        const cglib::RenderStatistics stopped
            = Renderer(bvh, iterative_queries(), settings).render(camera, frame, &control);
        EXPECT_FALSE(stopped.completed) << threads << " threads";
        EXPECT_TRUE(stopped.over_test_limit) << threads << " threads";
        EXPECT_GT(stopped.tests, control.max_tests) << threads << " threads";
        // Each thread looks at the common count after every ray, adding what it made since it
        // last did once that is a step or more: it passes the bound by at most a step and a ray.
        const std::uint64_t most_per_ray = 2 * bvh.nodes.size() + soup.num_triangles();
        EXPECT_LE(stopped.tests, control.max_tests + std::uint64_t(threads) * (cglib::test_count_step + most_per_ray))
            << threads << " threads";
        // The tiles done lie all over the picture, so the fraction done tells what the whole needs.
        const double projected = static_cast<double>(stopped.tests) / stopped.fraction_done;
        EXPECT_GT(stopped.fraction_done, 0.0) << threads << " threads";
        EXPECT_NEAR(projected / static_cast<double>(full.tests), 1.0, 0.5) << threads << " threads";
    }
}

TEST(Renderer, ReportsEveryTileOnceAndCoversEveryPixel)
{
    const TriangleSoup soup = clutter_scene();
    const BVH bvh = make_bvh(soup);
    RenderSettings settings;
    settings.threads = 3;
    settings.tile_size = 10;
    Frame frame;
    RenderControl control;
    std::vector<std::atomic<int>> covered(45 * 23);
    control.on_tile_done = [&](const cglib::Tile& tile) {
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x)
                ++covered[static_cast<size_t>(y * 45 + x)];
    };
    const cglib::RenderStatistics statistics
        = Renderer(bvh, iterative_queries(), settings).render(clutter_camera(45, 23), frame, &control);
    EXPECT_TRUE(statistics.completed);
    EXPECT_TRUE(control.progress.finished());
    EXPECT_EQ(control.progress.total(), 5 * 3);
    for (size_t i = 0; i < covered.size(); ++i)
        ASSERT_EQ(covered[i].load(), 1) << "pixel (" << i % 45 << ", " << i / 45 << ")";
    EXPECT_GE(statistics.rays, 45 * 23) << "at least one primary ray per pixel";
}

TEST(Renderer, CoarseBlocksRepeatTheFinePixelAtTheirCorner)
{
    const TriangleSoup soup = clutter_scene();
    const BVH bvh = make_bvh(soup);
    const Camera camera = clutter_camera(50, 30);
    RenderSettings settings;
    const Frame fine = render(bvh, settings, camera);
    settings.pixel_block = 4;
    settings.tile_size = 6; // blocks straddle tiles
    const Frame coarse = render(bvh, settings, camera);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 50; ++x)
            ASSERT_EQ(coarse.color.pixel(x, y), fine.color.pixel(x / 4 * 4, y / 4 * 4))
                << "pixel (" << x << ", " << y << ")";
}

TEST(Renderer, WorkerExceptionIsRethrownAfterAllStop)
{
    const TriangleSoup soup = clutter_scene();
    const BVH bvh = make_bvh(soup);
    RenderSettings settings;
    settings.threads = 2;
    settings.tile_size = 4;
    Frame frame;
    RenderControl control;
    control.on_tile_done = [](const cglib::Tile& tile) {
        if (tile.x0 == 8 && tile.y0 == 4)
            throw std::runtime_error("tile failed");
    };
    EXPECT_THROW(Renderer(bvh, iterative_queries(), settings).render(clutter_camera(16, 16), frame, &control),
        std::runtime_error);
}

TEST(Renderer, BadSettingsAreRejected)
{
    const TriangleSoup soup = clutter_scene();
    const BVH bvh = make_bvh(soup);
    auto with = [](auto change) {
        RenderSettings settings;
        change(settings);
        return settings;
    };
    EXPECT_THROW(
        Renderer(bvh, iterative_queries(), with([](RenderSettings& s) { s.threads = -1; })), std::invalid_argument);
    EXPECT_THROW(
        Renderer(bvh, iterative_queries(), with([](RenderSettings& s) { s.tile_size = 0; })), std::invalid_argument);
    EXPECT_THROW(
        Renderer(bvh, iterative_queries(), with([](RenderSettings& s) { s.pixel_block = 0; })), std::invalid_argument);
    EXPECT_THROW(
        Renderer(bvh, iterative_queries(), with([](RenderSettings& s) { s.light_direction = glm::vec3(0.0f); })),
        std::invalid_argument);
    EXPECT_THROW(
        Renderer(bvh, iterative_queries(), with([](RenderSettings& s) { s.exposure = 0.0f; })), std::invalid_argument);
    EXPECT_THROW(
        Renderer(bvh, iterative_queries(), with([](RenderSettings& s) { s.ambient = 1.5f; })), std::invalid_argument);
}

TEST(RenderMode, NamesRoundTrip)
{
    std::set<std::string> files;
    for (RenderMode mode : cglib::all_render_modes) {
        EXPECT_EQ(cglib::parse_render_mode(cglib::render_mode_file_name(mode)), mode);
        EXPECT_EQ(cglib::parse_render_mode(cglib::render_mode_name(mode)), mode);
        files.insert(cglib::render_mode_file_name(mode));
    }
    EXPECT_EQ(files.size(), 4u);
    EXPECT_STREQ(cglib::render_mode_name(RenderMode::BvhIntersectionTime), "BVH Intersection Time");
    EXPECT_STREQ(cglib::render_mode_name(RenderMode::AabbIntersectionCount), "AABB Intersection Count");
    EXPECT_FALSE(cglib::parse_render_mode("fancy"));
}
