// The viewer's ray inspector and BVH explorer on the students' skeleton (this program links
// it instead of the solution): without a build they say so, and with the framework's SAH
// builder but the sheet's traversal not implemented, the trace says that task 2b is
// missing while the explorer still shows the tree.
#include <cglib/gui/bvh_inspector.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

using cglib::gui::BvhInspector;

namespace {

cglib::jobs::BvhOptions small_room()
{
    cglib::jobs::BvhOptions options;
    options.scene_file = (std::filesystem::path(CGLIB_ASSETS_DIR) / "scenes" / "small_room.glb").string();
    options.width = 120;
    options.height = 90;
    return options;
}

// Updates the scene as the viewer does each frame until `done` holds: at most a minute, which
// only ends a test whose scene never gets there (it takes well under a second).
void update_until(BvhInspector& scene, const std::function<bool()>& done)
{
    const auto start = std::chrono::steady_clock::now();
    while (!done()) {
        scene.update();
        ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60))
            << "status: " << scene.status().error;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

} // namespace

TEST(BvhInspectorOnSkeleton, WithoutABuildTheSceneSaysTask2aIsMissing)
{
    BvhInspector scene(small_room(), { [] {} });
    scene.inspect(glm::ivec2(60, 45));
    update_until(scene, [&] { return !scene.status().error.empty(); });
    EXPECT_NE(scene.status().error.find("task 2a"), std::string::npos) << scene.status().error;
    for (int i = 0; i < 10; ++i)
        scene.update();
    EXPECT_EQ(scene.trace(), nullptr) << "no tree, no trace";
}

TEST(BvhInspectorOnSkeleton, UnimplementedTraversalIsReportedAndTheExplorerStillDraws)
{
    cglib::jobs::BvhOptions options = small_room();
    options.config.builder = "sah";
    options.config.max_triangles_in_leaf = 4;
    BvhInspector scene(options, { [] {} });
    scene.inspect(glm::ivec2(60, 45));
    update_until(scene, [&] { return scene.trace() != nullptr && !scene.status().busy; });
    EXPECT_EQ(scene.trace()->error, "task 2b: BVH::intersect_recursive is not implemented yet");
    EXPECT_NE(scene.status().error.find("task 2b"), std::string::npos)
        << "the render fails too: " << scene.status().error;
    scene.set_explorer(BvhInspector::ExplorerShows::NodesAtDepth, 2, BvhInspector::ExplorerColours::Depth);
    update_until(scene, [&] { return scene.picture() != nullptr; });
    size_t drawn = 0;
    for (const glm::vec4& p : scene.picture()->pixels())
        drawn += p != glm::vec4(0.02f, 0.02f, 0.02f, 1.0f);
    EXPECT_GT(drawn, 100u) << "the boxes at depth 2, on a dark ground as there is no render";
}
