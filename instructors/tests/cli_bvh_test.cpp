// cg --bvh: the four images, the options, and how bad input is reported.
#include "test_support.h"

#include <cglib/core/heatmap.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace {

const std::string small_room = std::string("'") + CGLIB_ASSETS_DIR + "/scenes/small_room.glb'";

std::string in(const std::filesystem::path& dir)
{
    return " --output-dir '" + dir.string() + "'";
}

int lines(const std::string& text)
{
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

} // namespace

TEST(CliBvh, WritesTheFourModeImages)
{
    const auto dir = cglib_test::scratch_dir();
    const auto result = cglib_test::run_cg("--bvh --scene-file " + small_room + " --resolution 64x48" + in(dir));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_EQ(cglib_test::files_in(dir),
        (std::vector<std::string> {
            "bvh_aabb_intersection_count.png", "bvh_intersection_time.png", "bvh_normals.png", "bvh_shaded.png" }));
    for (const char* name : { "bvh_shaded.png", "bvh_normals.png" }) {
        const Image image = Image::load((dir / name).string());
        EXPECT_EQ(image.width(), 64) << name;
        EXPECT_EQ(image.height(), 48) << name;
    }
    for (const char* name : { "bvh_intersection_time.png", "bvh_aabb_intersection_count.png" }) {
        const Image image = Image::load((dir / name).string());
        EXPECT_EQ(image.width(), 64) << name;
        EXPECT_EQ(image.height(), 48 + cglib::heatmap_legend_height(64)) << name << " has its legend below";
    }
    for (const char* expected : { "364 triangles", "nodes", "leaves", "SAH cost", "loaded in", "built", "Mrays/s" })
        EXPECT_NE(result.output.find(expected), std::string::npos) << "no '" << expected << "' in\n" << result.output;
}

TEST(CliBvh, SummaryLineInsteadOfABarWhenNotATerminal)
{
    const auto dir = cglib_test::scratch_dir();
    const auto result
        = cglib_test::run_cg("--bvh --mode normals --scene-file " + small_room + " --resolution 64x48" + in(dir));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("Normals: 4 of 4 tiles"), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find('\r'), std::string::npos) << "no bar redrawing into a pipe";
}

TEST(CliBvh, ModeRendersOnlyThatMode)
{
    const auto dir = cglib_test::scratch_dir();
    const auto result = cglib_test::run_cg(
        "--bvh --mode aabb_intersection_count --scene-file " + small_room + " --resolution 32x24" + in(dir));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_EQ(cglib_test::files_in(dir), std::vector<std::string> { "bvh_aabb_intersection_count.png" });
}

TEST(CliBvh, DefaultSceneIsTheHall)
{
    const auto dir = cglib_test::scratch_dir();
    const auto result = cglib_test::run_cg("--bvh --mode shaded --builder sah --resolution 32x24" + in(dir));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("hall.glb"), std::string::npos) << result.output;
    EXPECT_EQ(cglib_test::files_in(dir), std::vector<std::string> { "bvh_shaded.png" });
}

TEST(CliBvh, CameraOptionIsUsed)
{
    // Far above the room, looking further up: nothing but background.
    const auto dir = cglib_test::scratch_dir();
    const auto result = cglib_test::run_cg("--bvh --mode shaded --scene-file " + small_room
        + " --resolution 16x12 --camera 0,1000,0,0,2000,0.5,60" + in(dir));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const Image image = Image::load((dir / "bvh_shaded.png").string());
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            ASSERT_EQ(image.pixel(x, y), image.pixel(0, 0)) << "pixel (" << x << ", " << y << ") is not background";
}

TEST(CliBvh, ValuesAfterAnEqualsSignOrStartingWithAMinusAreRead)
{
    const auto dir = cglib_test::scratch_dir();
    const auto result = cglib_test::run_cg("--bvh --mode=normals --scene-file=" + small_room
        + " --resolution=16x12 --camera -0.5,1000,0,-0.5,2000,0.5,60" + in(dir));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_EQ(cglib_test::files_in(dir), std::vector<std::string> { "bvh_normals.png" });
    const Image image = Image::load((dir / "bvh_normals.png").string());
    EXPECT_EQ(image.width(), 16);
    EXPECT_EQ(image.height(), 12);
}

TEST(CliBvh, MissingSceneExitsOneWithOneLineAndNoFiles)
{
    const auto dir = cglib_test::scratch_dir();
    const std::string missing = (dir / "no_such_scene.glb").string();
    const auto result = cglib_test::run_cg("--bvh --scene-file '" + missing + "'" + in(dir / "out"));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(lines(result.output), 1) << result.output;
    EXPECT_NE(result.output.find(missing), std::string::npos) << "the message must name the file: " << result.output;
    EXPECT_TRUE(cglib_test::files_in(dir / "out").empty());
}

TEST(CliBvh, CorruptSceneExitsOneWithOneLineAndNoFiles)
{
    const auto dir = cglib_test::scratch_dir();
    const std::string corrupt = (dir / "corrupt.glb").string();
    std::ofstream(corrupt, std::ios::binary) << "glTF\x02\0\0\0 this is no scene";
    const auto result = cglib_test::run_cg("--bvh --scene-file '" + corrupt + "'" + in(dir / "out"));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(lines(result.output), 1) << result.output;
    EXPECT_NE(result.output.find(corrupt), std::string::npos) << "the message must name the file: " << result.output;
    EXPECT_TRUE(cglib_test::files_in(dir / "out").empty());
}

TEST(CliBvh, UsageErrorsExitTwoAndWriteNothing)
{
    const auto dir = cglib_test::scratch_dir();
    const std::pair<const char*, const char*> cases[] = {
        { "--mode fancy", "--mode" },
        { "--camera 1,2,3", "--camera" },
        { "--camera 1,2,3,4,5,6,x", "--camera" },
        { "--camera 1,2,3,1,2,3,45", "--camera" },
        { "--camera 0,0,0,0,1,0,45", "--camera" },
        { "--resolution 0x5", "--resolution" },
        { "--resolution 0x0", "--resolution" },
        { "--resolution 640", "--resolution" },
        { "--builder quick", "--builder" },
        { "--intersector fast", "--intersector" },
        { "--leaf-size 0 --builder sah", "--leaf-size" },
        { "--leaf-size 4", "--leaf-size" },
        { "--exposure 0", "--exposure" },
        { "--inspect 5", "--inspect" },
        { "--inspect a,b", "--inspect" },
    };
    for (const auto& [arguments, flag] : cases) {
        const auto result
            = cglib_test::run_cg(std::string("--bvh --scene-file ") + small_room + " " + arguments + in(dir));
        EXPECT_EQ(result.exit_code, 2) << arguments << ":\n" << result.output;
        EXPECT_NE(result.output.find(flag), std::string::npos) << arguments << ": the message must name " << flag;
        EXPECT_TRUE(cglib_test::files_in(dir).empty()) << arguments;
    }
}

TEST(CliBvh, HelpListsTheBvhOptions)
{
    const auto result = cglib_test::run_cg("--help");
    ASSERT_EQ(result.exit_code, 0);
    for (const char* flag : { "--bvh", "--scene-file", "--builder", "--leaf-size", "--intersector", "--resolution",
             "--camera", "--mode", "--exposure", "--threads", "--inspect" })
        EXPECT_NE(result.output.find(flag), std::string::npos) << flag;
}

TEST(CliBvh, InspectWritesThePictureAndTheStepsOnly)
{
    const auto dir = cglib_test::scratch_dir();
    const auto result
        = cglib_test::run_cg("--bvh --scene-file " + small_room + " --resolution 64x48 --inspect 30,20" + in(dir));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_EQ(cglib_test::files_in(dir), (std::vector<std::string> { "inspect_30_20.png", "inspect_30_20.txt" }));
    const Image image = Image::load((dir / "inspect_30_20.png").string());
    EXPECT_EQ(image.width(), 64);
    EXPECT_EQ(image.height(), 48);
    std::ifstream file(dir / "inspect_30_20.txt");
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    for (const char* expected : { "pixel (30, 20) of the 64x48 Shaded render", "recursive traversal", "hit: triangle",
             "AABB Intersection Count:", "steps:", "    1  enter node 0 (depth 0)", "leaf " })
        EXPECT_NE(text.find(expected), std::string::npos) << "no '" << expected << "' in\n" << text;
    EXPECT_NE(result.output.find("inspected pixel (30, 20)"), std::string::npos) << result.output;
}

TEST(CliBvh, InspectOutsideThePictureExitsOneAndWritesNothing)
{
    const auto dir = cglib_test::scratch_dir();
    const auto result
        = cglib_test::run_cg("--bvh --scene-file " + small_room + " --resolution 64x48 --inspect 64,10" + in(dir));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_NE(result.output.find("--inspect: pixel (64, 10) is outside the 64x48 picture"), std::string::npos)
        << result.output;
    EXPECT_TRUE(cglib_test::files_in(dir).empty());
}

TEST(CliBvh, InspectWithoutTheBvhJobIsAUsageError)
{
    const auto dir = cglib_test::scratch_dir();
    const auto result = cglib_test::run_cg("--gauss --inspect 1,2" + in(dir));
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("--inspect is for --bvh or the viewer"), std::string::npos) << result.output;
    EXPECT_TRUE(cglib_test::files_in(dir).empty());
}
