// The viewer in a real window (Xvfb with Mesa): `cg --screenshot` shows exactly the pixels
// of the batch job's PNG for the same settings, at 100%, beside a drawn panel. Equality is
// exact: the viewer uploads the bytes of the PNG encoding (cglib/core/srgb8.h), samples them
// without filtering, and the framebuffer holds 8 bits per channel.
#include "test_support.h"

#include <cglib/core/complex_image.h>
#include <cglib/core/image.h>
#include <cglib/core/spectrum_images.h>
#include <cglib/core/srgb8.h>
#include <cglib/gui/fourier_scene.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <random>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;

// The screen Xvfb gives; the viewer's default window (1400 x 920) fits on it.
const char* const xvfb_screen = "-screen 0 1600x1000x24";

cglib_test::CommandResult run_in_window(const std::string& cg_arguments)
{
    // An authority file of our own: without one, xvfb-run makes a temporary folder and,
    // when a command ends quickly, sometimes fails to remove it (exit status 5).
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string auth_file
        = std::string(CGLIB_TEST_SCRATCH_DIR) + "/xvfb." + test->test_suite_name() + "." + test->name() + ".auth";
    const std::string command = std::string("'") + CGLIB_XVFB_RUN + "' -a -f '" + auth_file + "' -s '" + xvfb_screen
        + "' '" + CGLIB_CG_PATH + "' " + cg_arguments;
    return cglib_test::run_command(command);
}

std::string quoted(const fs::path& path)
{
    return "'" + path.string() + "'";
}

// The PNG's bytes as the viewer would put them on screen.
cglib::Srgb8Image png_bytes(const fs::path& path)
{
    return cglib::to_srgb8(Image::load(path.string()));
}

bool rgb_equal(const std::uint8_t* a, const std::uint8_t* b)
{
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

// Where `picture` appears in `shot` pixel for pixel (red, green, blue), if anywhere.
std::optional<std::pair<int, int>> find_picture(const cglib::Srgb8Image& shot, const cglib::Srgb8Image& picture)
{
    const auto at = [](const cglib::Srgb8Image& image, int x, int y) {
        return &image.rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
    };
    for (int y = 0; y + picture.height <= shot.height; ++y)
        for (int x = 0; x + picture.width <= shot.width; ++x) {
            bool same = true;
            for (int py = 0; same && py < picture.height; ++py)
                for (int px = 0; same && px < picture.width; ++px)
                    same = rgb_equal(at(shot, x + px, y + py), at(picture, px, py));
            if (same)
                return std::make_pair(x, y);
        }
    return std::nullopt;
}

// The panel is drawn: the right part of the window holds text (many distinct colours from
// anti-aliased glyphs, and light pixels) rather than the flat background.
void expect_panel_drawn(const cglib::Srgb8Image& shot, int picture_right)
{
    std::set<std::uint32_t> colours;
    int light = 0;
    for (int y = 0; y < shot.height; ++y)
        for (int x = std::max(picture_right, shot.width * 3 / 4); x < shot.width; ++x) {
            const std::uint8_t* p = &shot.rgba[(size_t(y) * size_t(shot.width) + size_t(x)) * 4];
            colours.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
            light += (p[0] > 180 && p[1] > 180 && p[2] > 180);
        }
    EXPECT_GE(colours.size(), 16u) << "the panel area has only " << colours.size() << " colours: is it drawn?";
    EXPECT_GE(light, 500) << "the panel area has only " << light << " light (text) pixels";
}

// Screenshot of `viewer_arguments` into `dir`; the pixels of `reference` must appear in it
// unchanged, and the panel beside them.
void expect_shows(const fs::path& dir, const std::string& viewer_arguments, const fs::path& reference)
{
    ASSERT_TRUE(fs::exists(reference)) << reference;
    const fs::path shot_path = dir / "shot.png";
    const cglib_test::CommandResult result = run_in_window(viewer_arguments + " --screenshot " + quoted(shot_path));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const cglib::Srgb8Image shot = png_bytes(shot_path);
    // The whole framebuffer: the default window.
    EXPECT_EQ(shot.width, 1400);
    EXPECT_EQ(shot.height, 920);
    const cglib::Srgb8Image picture = png_bytes(reference);
    const auto where = find_picture(shot, picture);
    ASSERT_TRUE(where) << "the " << picture.width << "x" << picture.height << " pixels of " << reference
                       << " appear nowhere in the screenshot " << shot_path;
    expect_panel_drawn(shot, where->first + picture.width);
}

// The batch job for one filter setting, and the viewer showing `image` for it.
void expect_gauss_shows_batch(
    const std::string& image, const std::string& setting_arguments, const std::string& reference_name)
{
    const fs::path dir = cglib_test::scratch_dir();
    const cglib_test::CommandResult batch
        = cglib_test::run_cg("--gauss " + setting_arguments + " --output-dir " + quoted(dir / "batch"));
    ASSERT_EQ(batch.exit_code, 0) << batch.output;
    expect_shows(
        dir, "--viewer-scene Gauss --viewer-image " + image + " " + setting_arguments, dir / "batch" / reference_name);
}

} // namespace

// With --sigma the batch job computes only that setting: the sheet's first one here, so the
// file names are those of the sheet's run.
TEST(GaussScreenshot, OriginalEqualsBatchOriginal)
{
    expect_gauss_shows_batch("original", "--sigma 0 --kernel-size 1", "gauss_original.png");
}

TEST(GaussScreenshot, SheetSigma5SeparableEqualsBatch)
{
    expect_gauss_shows_batch("sigma5_9x9_separable", "--sigma 5 --kernel-size 9", "gauss_sigma5_9x9_separable.png");
}

TEST(GaussScreenshot, CustomSettingWithZeroWrapEqualsBatch)
{
    expect_gauss_shows_batch("custom_2d", "--sigma 1.5 --kernel-size 7 --wrap zero", "gauss_sigma1.5_7x7_2d.png");
}

TEST(GaussScreenshot, OddWidthImageIsShownWithoutSkew)
{
    // 411 pixels wide: rows of 1233 RGB or 1644 RGBA bytes, which no 8-byte alignment
    // divides; random pixels make any skew or flip show.
    Image image(411, 157);
    std::mt19937 random(7);
    for (glm::vec4& p : image.pixels())
        p = glm::vec4(cglib::srgb8_to_linear(std::uint8_t(random())), cglib::srgb8_to_linear(std::uint8_t(random())),
            cglib::srgb8_to_linear(std::uint8_t(random())), 1.0f);
    const fs::path dir = cglib_test::scratch_dir();
    const fs::path input = dir / "odd.png";
    image.save(input.string());
    expect_shows(dir, "--viewer-scene Gauss --viewer-image original --image-file " + quoted(input), input);
}

TEST(ViewerWindow, BadInputFileExitsOneAndWritesNoScreenshot)
{
    const fs::path dir = cglib_test::scratch_dir();
    const cglib_test::CommandResult result
        = run_in_window("--viewer-scene Gauss --viewer-image original --image-file /nonexistent/photo.png --screenshot "
            + quoted(dir / "shot.png"));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_NE(result.output.find("/nonexistent/photo.png"), std::string::npos) << result.output;
    EXPECT_TRUE(cglib_test::files_in(dir).empty());
}

// The Fourier scene: reconstruction and amplitude are the batch job's files; the phase in
// the viewer's cyclic colours is cyclic_phase_image of the same spectrum.
TEST(FourierScreenshot, ReconstructionAndAmplitudeEqualBatch)
{
    const fs::path dir = cglib_test::scratch_dir();
    const cglib_test::CommandResult batch = cglib_test::run_cg("--fourier --output-dir " + quoted(dir / "batch"));
    ASSERT_EQ(batch.exit_code, 0) << batch.output;
    expect_shows(dir, "--viewer-scene Fourier --viewer-image reconstruction", dir / "batch" / "reconstruction.png");
    expect_shows(dir, "--viewer-scene Fourier --viewer-image amplitude --method fft", dir / "batch" / "amplitude.png");
}

TEST(FourierScreenshot, AmplitudeWithOtherDecadesAndPhaseInColour)
{
    const fs::path dir = cglib_test::scratch_dir();
    const ComplexImage spectrum
        = Image::image_to_complex(Image::load((fs::path(CGLIB_ASSETS_DIR) / "mystery.pfm").string()), Image::SPECTRUM);
    cglib::amplitude_image(spectrum, 2.5).save((dir / "amplitude.png").string());
    cglib::gui::cyclic_phase_image(spectrum).save((dir / "phase.png").string());
    expect_shows(dir, "--viewer-scene Fourier --viewer-image amplitude --decades 2.5", dir / "amplitude.png");
    expect_shows(dir, "--viewer-scene Fourier --viewer-image phase", dir / "phase.png");
}

// The BVH scene: the render of the batch job, for the same scene, camera and resolution.
namespace {

void expect_bvh_shows_batch(const std::string& mode, const std::string& arguments)
{
    const fs::path dir = cglib_test::scratch_dir();
    const std::string scene = quoted(fs::path(CGLIB_ASSETS_DIR) / "scenes" / "small_room.glb");
    const cglib_test::CommandResult batch = cglib_test::run_cg(
        "--bvh --scene-file " + scene + " --mode " + mode + " " + arguments + " --output-dir " + quoted(dir / "batch"));
    ASSERT_EQ(batch.exit_code, 0) << batch.output;
    expect_shows(dir, "--viewer-scene BVH --scene-file " + scene + " --viewer-image " + mode + " " + arguments,
        dir / "batch" / ("bvh_" + mode + ".png"));
}

} // namespace

TEST(BvhScreenshot, ShadedEqualsBatch)
{
    expect_bvh_shows_batch("shaded", "--resolution 400x300");
}

TEST(BvhScreenshot, NormalsWithSahAndOddSizeEqualBatch)
{
    expect_bvh_shows_batch("normals", "--resolution 333x217 --builder sah --leaf-size 3 --intersector moller");
}

TEST(BvhScreenshot, AabbIntersectionCountWithLegendEqualsBatch)
{
    expect_bvh_shows_batch("aabb_intersection_count", "--resolution 400x300 --exposure 2");
}

TEST(BvhScreenshot, GivenCameraEqualsBatch)
{
    expect_bvh_shows_batch("shaded", "--resolution 320x240 --camera 2,1.5,2,0,1,0,60");
}

TEST(ViewerWindow, BadSceneFileExitsOneAndWritesNoScreenshot)
{
    const fs::path dir = cglib_test::scratch_dir();
    const cglib_test::CommandResult result
        = run_in_window("--viewer-scene BVH --viewer-image shaded --scene-file /nonexistent/hall.glb --screenshot "
            + quoted(dir / "shot.png"));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_NE(result.output.find("/nonexistent/hall.glb"), std::string::npos) << result.output;
    EXPECT_TRUE(cglib_test::files_in(dir).empty());
}

// The ray inspector: the viewer started on a pixel shows, at 100%, exactly the pixels of
// the batch job's inspect_X_Y.png for the same settings (the trace's boxes, triangles and
// hit drawn over the render), and those differ from the plain render.
namespace {

void expect_inspection_shows_batch(const std::string& mode, const std::string& arguments, const std::string& pixel)
{
    const fs::path dir = cglib_test::scratch_dir();
    const std::string scene = "--scene-file " + quoted(fs::path(CGLIB_ASSETS_DIR) / "scenes" / "small_room.glb");
    const std::string name = "inspect_" + pixel.substr(0, pixel.find(',')) + "_" + pixel.substr(pixel.find(',') + 1);
    const cglib_test::CommandResult batch = cglib_test::run_cg("--bvh " + scene + " --mode " + mode + " " + arguments
        + " --inspect " + pixel + " --output-dir " + quoted(dir / "batch"));
    ASSERT_EQ(batch.exit_code, 0) << batch.output;
    EXPECT_EQ(cglib_test::files_in(dir / "batch"), (std::vector<std::string> { name + ".png", name + ".txt" }));
    const cglib_test::CommandResult plain = cglib_test::run_cg(
        "--bvh " + scene + " --mode " + mode + " " + arguments + " --output-dir " + quoted(dir / "plain"));
    ASSERT_EQ(plain.exit_code, 0) << plain.output;
    const cglib::Srgb8Image inspected = png_bytes(dir / "batch" / (name + ".png"));
    const cglib::Srgb8Image render = png_bytes(dir / "plain" / ("bvh_" + mode + ".png"));
    ASSERT_EQ(inspected.rgba.size(), render.rgba.size());
    size_t drawn = 0;
    for (size_t i = 0; i < inspected.rgba.size(); i += 4)
        drawn += !rgb_equal(&inspected.rgba[i], &render.rgba[i]);
    EXPECT_GT(drawn, 1000u) << "the inspection draws over the render";
    expect_shows(dir,
        "--viewer-scene BVH " + scene + " --viewer-image " + mode + " " + arguments + " --inspect " + pixel,
        dir / "batch" / (name + ".png"));
}

} // namespace

TEST(InspectorScreenshot, ShadedInspectionEqualsBatch)
{
    expect_inspection_shows_batch("shaded", "--resolution 400x300", "123,171");
}

TEST(InspectorScreenshot, IterativeTraversalOverHeatmapEqualsBatch)
{
    expect_inspection_shows_batch(
        "aabb_intersection_count", "--resolution 360x250 --traversal iterative --builder sah", "300,40");
}
