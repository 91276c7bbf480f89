// The batch job `cg --fourier`: its outputs, its report, and its answers to bad input.
#include "test_support.h"

#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/oracles/srgb.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace {

using cglib_test::files_in;
using cglib_test::run_cg;
using cglib_test::scratch_dir;

std::string quoted(const std::filesystem::path& path)
{
    return "'" + path.string() + "'";
}

// The 8-bit grey level a PNG holds for a linear value (the sRGB encoding of Image::save).
double grey_level(float linear)
{
    const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);
    return 255.0 * cglib::oracles::srgb_encode(c);
}

int count_lines(const std::string& text)
{
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

void write_truncated_spectrum(const std::filesystem::path& path)
{
    std::ofstream file(path, std::ios::binary);
    file << "PF\n4 3\n-1\n" << std::string(20, '\0');
}

const std::vector<std::string> fourier_outputs = { "amplitude.png", "phase.png", "reconstruction.png" };

} // namespace

TEST(CliFourier, WritesReconstructionAmplitudeAndPhase)
{
    const auto dir = scratch_dir();
    const auto result = run_cg("--fourier --output-dir " + quoted(dir));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_EQ(files_in(dir), fourier_outputs);
    EXPECT_NE(result.output.find("dft"), std::string::npos) << "names the method: " << result.output;
    EXPECT_NE(result.output.find(" ms"), std::string::npos) << "prints the time: " << result.output;

    // reconstruction.png is the inverse transform of the shipped spectrum, to 8-bit rounding.
    const Image spectrum = Image::load(std::string(CGLIB_ASSETS_DIR) + "/mystery.pfm");
    const ComplexImage expected = DiscreteFourier2D::transform(Image::image_to_complex(spectrum, Image::SPECTRUM));
    const Image written = Image::load((dir / "reconstruction.png").string());
    ASSERT_EQ(written.width(), expected.width);
    ASSERT_EQ(written.height(), expected.height);
    for (int y = 0; y < written.height(); ++y)
        for (int x = 0; x < written.width(); ++x) {
            const double level = grey_level(written.pixel(x, y).r);
            ASSERT_LE(std::abs(level - grey_level(expected.at(x, y).real())), 0.5 + 1e-3)
                << "pixel (" << x << ", " << y << ")";
            ASSERT_EQ(written.pixel(x, y).r, written.pixel(x, y).g) << "grey at (" << x << ", " << y << ")";
        }
    EXPECT_EQ(Image::load((dir / "amplitude.png").string()).width(), expected.width);
    EXPECT_EQ(Image::load((dir / "phase.png").string()).height(), expected.height);
}

TEST(CliFourier, FastMethodGivesTheSameReconstruction)
{
    const auto dft_dir = scratch_dir() / "dft";
    const auto fft_dir = scratch_dir() / "fft";
    ASSERT_EQ(run_cg("--fourier --method dft --output-dir " + quoted(dft_dir)).exit_code, 0);
    const auto result = run_cg("--fourier --method=fft --output-dir " + quoted(fft_dir));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("fft"), std::string::npos) << result.output;
    const Image a = Image::load((dft_dir / "reconstruction.png").string());
    const Image b = Image::load((fft_dir / "reconstruction.png").string());
    ASSERT_EQ(a.pixels().size(), b.pixels().size());
    // Both are within float rounding of each other; 8-bit rounding may split them by one step.
    for (size_t i = 0; i < a.pixels().size(); ++i)
        ASSERT_LE(std::abs(grey_level(a.pixels()[i].r) - grey_level(b.pixels()[i].r)), 1.0 + 1e-3) << "pixel " << i;
}

TEST(CliFourier, BadSpectrumExitsOneWithOneLineAndNoOutputs)
{
    const auto dir = scratch_dir();
    const auto bad = dir / "truncated.pfm";
    write_truncated_spectrum(bad);
    const auto out = dir / "out";
    const auto result = run_cg("--fourier --spectrum " + quoted(bad) + " --output-dir " + quoted(out));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(count_lines(result.output), 1) << result.output;
    EXPECT_NE(result.output.find(bad.string()), std::string::npos) << "names the file: " << result.output;
    EXPECT_NE(result.output.find("truncated"), std::string::npos) << "says what is wrong: " << result.output;
    EXPECT_TRUE(files_in(out).empty());
}

TEST(CliFourier, MissingSpectrumExitsOne)
{
    const auto dir = scratch_dir();
    const auto result
        = run_cg("--fourier --spectrum " + quoted(dir / "none.pfm") + " --output-dir " + quoted(dir / "out"));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(count_lines(result.output), 1) << result.output;
    EXPECT_TRUE(files_in(dir / "out").empty());
}

TEST(CliFourier, FailingFourierJobLeavesNoOutputOfOtherJobs)
{
    const auto dir = scratch_dir();
    const auto bad = dir / "truncated.pfm";
    write_truncated_spectrum(bad);
    const auto result
        = run_cg("--gauss --sigma 1 --fourier --spectrum " + quoted(bad) + " --output-dir " + quoted(dir / "out"));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_TRUE(files_in(dir / "out").empty());
}

TEST(CliFourier, UnknownMethodIsAUsageError)
{
    const auto result = run_cg("--fourier --method fast");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("--method"), std::string::npos) << result.output;
}

TEST(CliFourier, HelpListsTheFourierFlags)
{
    const auto result = run_cg("--help");
    EXPECT_EQ(result.exit_code, 0);
    for (const char* flag : { "--fourier", "--spectrum", "--method" })
        EXPECT_NE(result.output.find(flag), std::string::npos) << flag;
}
