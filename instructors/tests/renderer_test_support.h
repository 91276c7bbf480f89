// What the renderer's tests share: a cluttered scene and its camera, a bitwise comparison of
// frames, a render by the iterative traversal.
#pragma once

#include "bvh_build.h"
#include "render_test_scenes.h"

#include <cglib/rt/renderer.h>

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace cglib_test {

// A small scene with overlapping boxes on a floor: occlusion, shadows and a deep-enough BVH.
inline TriangleSoup clutter_scene()
{
    TriangleSoup soup;
    soup.materials
        = { { "floor", { 0.6f, 0.6f, 0.6f } }, { "red", { 0.8f, 0.2f, 0.1f } }, { "blue", { 0.1f, 0.3f, 0.8f } } };
    cglib_test::add_quad(soup, { -5, 0, -5 }, { -5, 0, 5 }, { 5, 0, 5 }, { 5, 0, -5 }, 0);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> position(-4.0f, 4.0f), size(0.2f, 1.2f);
    for (int i = 0; i < 40; ++i) {
        const glm::vec3 lo(position(random), 0.0f, position(random));
        cglib_test::add_box(soup, lo, lo + glm::vec3(size(random), 2.0f * size(random), size(random)), 1 + i % 2);
    }
    return soup;
}

inline cglib::Camera clutter_camera(int width, int height)
{
    return cglib::Camera({ 6.0f, 5.0f, 8.0f }, { 0.0f, 0.5f, 0.0f }, { 0.0f, 1.0f, 0.0f }, 50.0f, width, height);
}

inline bool same_bits(const cglib::Frame& a, const cglib::Frame& b)
{
    if (a.width != b.width || a.height != b.height || a.heat.size() != b.heat.size()
        || a.color.pixels().size() != b.color.pixels().size())
        return false;
    // memcmp must not see the null data() of an empty vector.
    auto same = [](const void* x, const void* y, size_t bytes) { return bytes == 0 || std::memcmp(x, y, bytes) == 0; };
    return same(a.heat.data(), b.heat.data(), a.heat.size() * sizeof(float))
        && same(a.color.pixels().data(), b.color.pixels().data(), a.color.pixels().size() * sizeof(glm::vec4));
}

inline cglib::Frame render(const BVH& bvh, cglib::RenderSettings settings, const cglib::Camera& camera)
{
    cglib::Frame frame;
    const cglib::RenderStatistics statistics
        = cglib::Renderer(bvh, iterative_queries(), settings).render(camera, frame);
    EXPECT_TRUE(statistics.completed);
    return frame;
}

} // namespace cglib_test
