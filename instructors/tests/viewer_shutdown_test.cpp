// Closing the viewer while a scene still works in the background returns cleanly: no hang
// (ctest's timeout would catch one), no crash, no leak (ASan). Runs in a window, under
// xvfb-run; the viewer closes itself after a few frames, as a user's click on close would.
#include <cglib/core/asset_paths.h>
#include <cglib/gui/viewer.h>

#include <gtest/gtest.h>

#include <string>

namespace {

cglib::gui::ViewerReport close_after(const cglib::gui::ViewerOptions& options_in, long frames)
{
    cglib::gui::ViewerOptions options = options_in;
    options.frame_limit = frames;
    return cglib::gui::run_viewer(options);
}

} // namespace

TEST(ViewerShutdown, ClosingWhileGaussFiltersReturns)
{
    cglib::gui::ViewerOptions options;
    options.scene = "Gauss";
    options.image = "sigma10_49x49_2d"; // a filter that cannot be interrupted midway
    const cglib::gui::ViewerReport report = close_after(options, 5);
    EXPECT_EQ(report.frames, 5);
    EXPECT_GT(report.busy_frames, 0) << "the scene was idle: nothing was tested";
}

TEST(ViewerShutdown, ClosingWhileBvhWorksReturns)
{
    cglib::gui::ViewerOptions options;
    options.scene = "BVH";
    options.image = "shaded";
    const cglib::gui::ViewerReport report = close_after(options, 20);
    EXPECT_EQ(report.frames, 20);
    EXPECT_GT(report.busy_frames, 0) << "the scene was idle: nothing was tested";
}

TEST(ViewerShutdown, ClosingWhileRenderingSmallRoomReturns)
{
    cglib::gui::ViewerOptions options;
    options.scene = "BVH";
    options.image = "normals";
    options.bvh.scene_file = cglib::asset_path("scenes/small_room.glb");
    options.bvh.width = 1200;
    options.bvh.height = 900;
    const cglib::gui::ViewerReport report = close_after(options, 10);
    EXPECT_EQ(report.frames, 10);
    EXPECT_GT(report.busy_frames, 0) << "the scene was idle: nothing was tested";
}

TEST(ViewerShutdown, ClosingWithoutASceneReturns)
{
    const cglib::gui::ViewerReport report = close_after({}, 3);
    EXPECT_EQ(report.frames, 3);
    EXPECT_EQ(report.busy_frames, 0);
    EXPECT_TRUE(report.scene_memory.empty()) << "a scene was made before one was chosen";
}
