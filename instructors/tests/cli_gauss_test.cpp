// The command line of cg for task 1: cg --gauss and its options and errors.
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace {

using cglib_test::files_in;
using cglib_test::run_cg;

std::string quoted(const std::filesystem::path& path)
{
    return "'" + path.string() + "'";
}

std::string file_bytes(const std::filesystem::path& path)
{
    std::ifstream file(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

int line_count(const std::string& text)
{
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// A small test image, so that the runs below stay fast.
std::filesystem::path write_small_image(const std::filesystem::path& dir)
{
    Image image(41, 23);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            image.setPixel(x, y, glm::vec4((x % 7) / 6.0f, (y % 5) / 4.0f, ((x + y) % 3) / 2.0f, 1.0f));
    const auto path = dir / "small.png";
    image.save(path.string());
    return path;
}

} // namespace

TEST(CliGauss, WritesTheOriginalAndBothFiltersForTheSheetsSettings)
{
    const auto out = cglib_test::scratch_dir() / "out";
    const auto result = run_cg("--gauss --output-dir " + quoted(out));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_EQ(files_in(out),
        (std::vector<std::string> { "gauss_original.png", "gauss_sigma10_49x49_2d.png",
            "gauss_sigma10_49x49_separable.png", "gauss_sigma5_9x9_2d.png", "gauss_sigma5_9x9_separable.png" }));
    for (const auto& name : files_in(out)) {
        const Image image = Image::load((out / name).string());
        EXPECT_EQ(image.width(), 512) << name;
        EXPECT_EQ(image.height(), 512) << name;
    }
    EXPECT_NE(result.output.find("max |2D - sep|"), std::string::npos) << result.output;
}

TEST(CliGauss, OutputIsByteIdenticalAcrossRunsAndThreadCounts)
{
    const auto dir = cglib_test::scratch_dir();
    const auto image = write_small_image(dir);
    std::vector<std::filesystem::path> outs;
    for (const char* threads : { "1", "2", "3", "2" }) {
        outs.push_back(dir / ("threads" + std::to_string(outs.size())));
        const auto result = run_cg("--gauss --image-file " + quoted(image) + " --sigma 2.5 --wrap repeat --threads "
            + threads + " --output-dir " + quoted(outs.back()));
        ASSERT_EQ(result.exit_code, 0) << result.output;
    }
    const auto names = files_in(outs[0]);
    ASSERT_EQ(names.size(), 3u);
    for (size_t run = 1; run < outs.size(); ++run)
        for (const auto& name : names)
            ASSERT_EQ(file_bytes(outs[run] / name), file_bytes(outs[0] / name)) << name << " differs in run " << run;
}

TEST(CliGauss, CustomSettingNamesItsFiles)
{
    const auto dir = cglib_test::scratch_dir();
    const auto result = run_cg("--gauss --image-file " + quoted(write_small_image(dir))
        + " --sigma 1.5 --kernel-size 5 --wrap zero --output-dir " + quoted(dir / "out"));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_EQ(files_in(dir / "out"),
        (std::vector<std::string> {
            "gauss_original.png", "gauss_sigma1.5_5x5_2d.png", "gauss_sigma1.5_5x5_separable.png" }));
}

TEST(CliGauss, MissingImageExitsOneWithOneLineAndWritesNothing)
{
    const auto dir = cglib_test::scratch_dir();
    const auto missing = dir / "missing.png";
    const auto result = run_cg("--gauss --image-file " + quoted(missing) + " --output-dir " + quoted(dir / "out"));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(line_count(result.output), 1) << result.output;
    EXPECT_NE(result.output.find(missing.string()), std::string::npos) << result.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(CliGauss, BrokenImageExitsOneWithOneLineAndWritesNothing)
{
    const auto dir = cglib_test::scratch_dir();
    const auto broken = dir / "broken.png";
    std::ofstream(broken) << "\x89PNG\r\n\x1a\n but then nothing sensible";
    const auto result = run_cg("--gauss --image-file " + quoted(broken) + " --output-dir " + quoted(dir / "out"));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(line_count(result.output), 1) << result.output;
    EXPECT_NE(result.output.find(broken.string()), std::string::npos) << result.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(CliGauss, UnknownFlagExitsTwoWithUsage)
{
    const auto result = run_cg("--gauss --frobnicate");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("--frobnicate"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("usage: cg"), std::string::npos) << result.output;
}

TEST(CliGauss, BadValuesAreUsageErrors)
{
    for (const char* arguments : { "--gauss --sigma -1", "--gauss --sigma nan", "--gauss --sigma 2 --kernel-size 4",
             "--gauss --sigma 2 --kernel-size x", "--gauss --wrap mirror", "--gauss --threads 0",
             "--gauss --kernel-size 5", "--gauss --image-file" }) {
        const auto result = run_cg(arguments);
        EXPECT_EQ(result.exit_code, 2) << arguments << "\n" << result.output;
    }
}

TEST(CliGauss, HelpListsEveryOption)
{
    const auto result = run_cg("--help");
    EXPECT_EQ(result.exit_code, 0);
    for (const char* flag :
        { "--gauss", "--output-dir", "--threads", "--image-file", "--sigma", "--kernel-size", "--wrap", "--help" })
        EXPECT_NE(result.output.find(flag), std::string::npos) << flag;
}

TEST(CliGauss, FailedWriteLeavesNoOutputFile)
{
    // A folder where one of the images should go: that write fails, and none of the other
    // images may be left behind.
    const auto dir = cglib_test::scratch_dir();
    const auto out = dir / "out";
    std::filesystem::create_directories(out / "gauss_sigma2.5_17x17_2d.png");
    const auto result
        = run_cg("--gauss --image-file " + quoted(write_small_image(dir)) + " --sigma 2.5 --output-dir " + quoted(out));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(files_in(out), std::vector<std::string> { "gauss_sigma2.5_17x17_2d.png" }) << result.output;
}

TEST(CliGauss, KernelTooLargeForBatchIsUsageError)
{
    for (const char* arguments : { "--gauss --sigma 1 --kernel-size 99999", "--gauss --sigma 300" }) {
        const auto result = run_cg(arguments);
        EXPECT_EQ(result.exit_code, 2) << arguments << "\n" << result.output;
        EXPECT_NE(result.output.find("limit"), std::string::npos) << result.output;
    }
}
