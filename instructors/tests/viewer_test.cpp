// The viewer's command line where no window is needed: without a display cg says so in one
// line and exits 1; bad scene and image names are usage errors before any window opens.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace {

// The tests run cg as a child, which inherits this environment: no X11, no Wayland.
void forget_display()
{
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
}

int line_count(const std::string& text)
{
    int lines = 0;
    for (const char c : text)
        lines += c == '\n';
    return lines;
}

} // namespace

TEST(ViewerCommandLine, WithoutDisplayOneLineNamesTheBatchFlags)
{
    forget_display();
    const cglib_test::CommandResult result = cglib_test::run_cg("");
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(line_count(result.output), 1) << result.output;
    EXPECT_NE(result.output.find("viewer"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("--gauss"), std::string::npos) << result.output;
}

TEST(ViewerCommandLine, ScreenshotWithoutDisplayWritesNothing)
{
    forget_display();
    const auto dir = cglib_test::scratch_dir();
    const cglib_test::CommandResult result = cglib_test::run_cg(
        "--viewer-scene Gauss --viewer-image original --screenshot '" + (dir / "shot.png").string() + "'");
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(line_count(result.output), 1) << result.output;
    EXPECT_TRUE(cglib_test::files_in(dir).empty());
}

TEST(ViewerCommandLine, UnknownSceneIsAUsageError)
{
    forget_display(); // a usage error comes before any attempt to open a window
    const cglib_test::CommandResult result = cglib_test::run_cg("--viewer-scene Mandelbrot");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("Mandelbrot"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("Gauss"), std::string::npos)
        << "the message should list the scenes: " << result.output;
}

TEST(ViewerCommandLine, SceneAndImageNamesInAnyLetterCaseAreAccepted)
{
    forget_display(); // accepted names get as far as opening a window: exit 1, not 2
    const cglib_test::CommandResult result = cglib_test::run_cg("--viewer-scene bvh --viewer-image Shaded");
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_NE(result.output.find("cannot open the viewer"), std::string::npos) << result.output;
}

TEST(ViewerCommandLine, UnknownImageIsAUsageError)
{
    forget_display();
    const cglib_test::CommandResult result = cglib_test::run_cg("--viewer-scene Gauss --viewer-image sigma7_3x3_2d");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("sigma7_3x3_2d"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("sigma10_49x49_separable"), std::string::npos)
        << "the message should list the images: " << result.output;
}

TEST(ViewerCommandLine, ScreenshotNeedsAScene)
{
    forget_display();
    const auto dir = cglib_test::scratch_dir();
    const cglib_test::CommandResult result = cglib_test::run_cg("--screenshot '" + (dir / "shot.png").string() + "'");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_TRUE(cglib_test::files_in(dir).empty());
}

TEST(ViewerCommandLine, ScreenshotWithABatchJobIsAUsageError)
{
    const auto dir = cglib_test::scratch_dir();
    const cglib_test::CommandResult result = cglib_test::run_cg(
        "--gauss --output-dir '" + dir.string() + "' --screenshot '" + (dir / "shot.png").string() + "'");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_TRUE(cglib_test::files_in(dir).empty());
}
