// The viewer's ray inspector and BVH explorer without a window: a click inspects a pixel
// and shows the very picture of `cg --bvh --inspect`, a drag orbits instead, a click in
// the explorer selects the node of the surface under it, and the arrow keys walk the tree.
#include "test_support.h"

#include <cglib/gui/bvh_inspector.h>
#include <cglib/jobs/inspect_job.h>
#include <cglib/rt/bvh_overlay.h>
#include <cglib/rt/bvh_topology.h>
#include <cglib/rt/renderer.h>
#include <cglib/rt/scene_file.h>
#include <cglib/rt/triangle_intersection.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <thread>

using cglib::gui::BvhInspector;

namespace {

const int width = 160, height = 120;

cglib::jobs::BvhOptions small_room()
{
    cglib::jobs::BvhOptions options;
    options.scene_file = (std::filesystem::path(CGLIB_ASSETS_DIR) / "scenes" / "small_room.glb").string();
    options.width = width;
    options.height = height;
    return options;
}

// Updates the scene as the viewer does each frame until its picture is complete. The small
// renders take well under a second; a minute only ends a test whose render never finishes.
void settle(BvhInspector& scene)
{
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
        scene.update();
        if (scene.picture_complete())
            return;
        ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60)) << scene.status().error;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

// One frame of input over the picture: the cursor on `pixel`, moved by `delta`, the left
// button as given, and `key` held.
bool input(BvhInspector& scene, glm::ivec2 pixel, bool left, glm::vec2 delta = glm::vec2(0.0f), int key = -1)
{
    cglib::gui::PictureInput in;
    in.cursor = glm::vec2(pixel) + 0.5f;
    in.cursor_delta = delta;
    in.pixel = pixel;
    in.left_down = left;
    in.key_down = [key](int k) { return k == key; };
    in.frame_seconds = 1.0 / 60.0;
    return scene.handle_picture_input(in);
}

void click(BvhInspector& scene, glm::ivec2 pixel)
{
    input(scene, pixel, true);
    input(scene, pixel, false);
}

void press_key(BvhInspector& scene, int key)
{
    input(scene, { 0, 0 }, false, glm::vec2(0.0f), key);
    input(scene, { 0, 0 }, false);
}

// The render of the scene's camera that the batch job makes, and the scene's tree.
struct Batch {
    std::shared_ptr<const BVH> bvh;
    cglib::Camera camera;
    Image render;
};

Batch batch_render(const cglib::jobs::BvhOptions& options)
{
    cglib::SceneFile scene = cglib::jobs::load_bvh_scene(options.scene_file);
    const cglib::Camera camera(
        cglib::jobs::choose_camera(options.camera, scene, options.scene_file, width, height), width, height);
    auto bvh = cglib::jobs::build_bvh(std::make_shared<const TriangleSoup>(std::move(scene.soup)), options.config);
    cglib::RenderSettings settings;
    const cglib::Renderer renderer(*bvh, cglib::jobs::bvh_queries(options.config), settings);
    cglib::Frame frame;
    renderer.render(camera, frame);
    return { bvh, camera, renderer.display_image(frame) };
}

size_t pixels_differing(const Image& a, const Image& b)
{
    size_t count = 0;
    for (size_t i = 0; i < a.pixels().size(); ++i)
        count += a.pixels()[i] != b.pixels()[i];
    return count;
}

} // namespace

TEST(BvhInspector, ClickInspectsThePixelAsTheBatchJobDoes)
{
    const cglib::jobs::BvhOptions options = small_room();
    BvhInspector scene(options, { [] {} });
    settle(scene);
    ASSERT_EQ(scene.trace(), nullptr) << "nothing is inspected before a click";
    const glm::ivec2 pixel(70, 65);
    click(scene, pixel);
    settle(scene);
    ASSERT_EQ(scene.inspected_pixel(), pixel);
    ASSERT_NE(scene.trace(), nullptr);
    EXPECT_EQ(scene.step(), int(scene.trace()->steps.size()) - 1) << "all steps, as batch mode shows them";

    cglib::jobs::BvhOptions batch_options = options;
    batch_options.inspect = pixel;
    cglib::jobs::SilentReport report;
    const Batch batch = batch_render(options);
    const std::vector<cglib::jobs::Output> outputs
        = cglib::jobs::run_inspection(*batch.bvh, batch_options, batch.camera, cglib::RenderMode::Shaded, "", report);
    ASSERT_EQ(outputs.size(), 2u);
    ASSERT_NE(scene.picture(), nullptr);
    const Image& shown = *scene.picture();
    ASSERT_EQ(shown.width(), width);
    ASSERT_EQ(shown.height(), height);
    EXPECT_EQ(pixels_differing(shown, outputs[0].image), 0u) << "the viewer shows the batch job's pixels";
    EXPECT_GT(pixels_differing(shown, batch.render), 200u) << "the trace is drawn over the render";

    // Stepping back draws less; the first step draws only the root's box.
    scene.show_step(0);
    settle(scene);
    EXPECT_EQ(scene.step(), 0);
    const size_t first = pixels_differing(*scene.picture(), batch.render);
    EXPECT_GT(first, 0u);
    EXPECT_LT(first, pixels_differing(outputs[0].image, batch.render));
    press_key(scene, GLFW_KEY_RIGHT);
    EXPECT_EQ(scene.step(), 1) << "the right arrow steps forward";
}

TEST(BvhInspector, DragOrbitsTheCameraInsteadOfInspecting)
{
    BvhInspector scene(small_room(), { [] {} });
    settle(scene);
    const std::uint64_t version = scene.picture_version();
    input(scene, { 50, 50 }, true);
    for (int i = 0; i < 5; ++i)
        input(scene, { 50 + 3 * i, 50 }, true, glm::vec2(3.0f, 0.0f));
    input(scene, { 65, 50 }, false);
    EXPECT_FALSE(scene.inspected_pixel()) << "a drag is not a click";
    settle(scene);
    EXPECT_NE(scene.picture_version(), version) << "the camera moved: a new picture";
}

// In the explorer, a click picks the node at the depth shown whose subtree holds the
// triangle under the pixel (found here by testing every triangle); Up goes to the parent,
// Left and Right to the children.
TEST(BvhInspector, ExplorerClickSelectsTheNodeOfTheSurfaceAndKeysWalkTheTree)
{
    const cglib::jobs::BvhOptions options = small_room();
    BvhInspector scene(options, { [] {} });
    settle(scene);
    scene.set_click_selects_nodes(true);
    scene.set_explorer(BvhInspector::ExplorerShows::NodesAtDepth, 3, BvhInspector::ExplorerColours::TriangleCount);
    const glm::ivec2 pixel(100, 80);
    click(scene, pixel);
    settle(scene);
    const Batch batch = batch_render(options);
    const BVH& bvh = *batch.bvh; // built as the scene builds it: the same nodes
    const cglib::BvhTopology topology(bvh);
    const Ray ray = cglib::jobs::pixel_ray(batch.camera, pixel);
    const cglib::WatertightRay watertight(ray);
    float nearest = ray.tmax;
    int position = -1;
    for (size_t i = 0; i < bvh.leaf_triangles().size(); ++i) {
        cglib::TriangleHit hit;
        const BVH::LeafTriangle& t = bvh.leaf_triangles()[i];
        if (cglib::intersect_watertight(watertight, t.v0, t.v1, t.v2, ray.tmin, nearest, &hit)) {
            nearest = hit.t;
            position = int(i);
        }
    }
    ASSERT_GE(position, 0) << "the pixel should show a surface";
    const int selected = scene.selected_node();
    ASSERT_GE(selected, 0);
    EXPECT_EQ(topology.depth[size_t(selected)], 3);
    EXPECT_TRUE(topology.is_ancestor_or_self(selected, topology.leaf_of_position[size_t(position)]));
    EXPECT_FALSE(scene.inspected_pixel()) << "in the explorer a click does not inspect";

    press_key(scene, GLFW_KEY_UP);
    EXPECT_EQ(scene.selected_node(), topology.parent[size_t(selected)]);
    press_key(scene, GLFW_KEY_RIGHT);
    EXPECT_EQ(scene.selected_node(), bvh.nodes[size_t(topology.parent[size_t(selected)])].right);
    press_key(scene, GLFW_KEY_UP);
    press_key(scene, GLFW_KEY_LEFT);
    EXPECT_EQ(scene.selected_node(), bvh.nodes[size_t(topology.parent[size_t(selected)])].left);

    // The boxes at the depth and the selected node's split, drawn over the render.
    settle(scene);
    cglib::Overlay overlay(width, height);
    const int node = scene.selected_node();
    std::vector<int> nodes = topology.levels[size_t(topology.depth[size_t(node)])];
    int most = 0;
    for (const int n : nodes)
        most = std::max(most, bvh.nodes[size_t(n)].num_triangles);
    cglib::draw_nodes(
        overlay, batch.camera, bvh, nodes,
        [&](int n) { return cglib::scale_colour(float(bvh.nodes[size_t(n)].num_triangles) / float(most)); }, node);
    Image expected = batch.render;
    cglib::composite(overlay, expected);
    EXPECT_EQ(pixels_differing(*scene.picture(), expected), 0u);
}
