// cg's batch outputs against files recorded before the program was rebuilt on the job layer
// (tests/data/golden/README.md): the BVH pictures and the spectrum pictures are identical,
// the filtered images and the reconstruction within one 8-bit level. And the staging
// folders that killed runs leave behind, which the next run removes.
#include "test_support.h"

#include <cglib/core/image.h>
#include <cglib/core/srgb8.h>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path golden = fs::path(CGLIB_TEST_DATA_DIR) / "golden";
const fs::path scenes = fs::path(CGLIB_ASSETS_DIR) / "scenes";

std::string quoted(const fs::path& path)
{
    return "'" + path.string() + "'";
}

// Runs cg with `arguments` into a scratch folder and compares every file recorded in
// golden/`folder` with the one cg wrote, allowing `levels` of difference per 8-bit value.
void expect_matches_recording(const std::string& folder, const std::string& arguments, int levels)
{
    const fs::path out = cglib_test::scratch_dir() / folder;
    const cglib_test::CommandResult result = cglib_test::run_cg(arguments + " --output-dir " + quoted(out));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    int files = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(golden / folder)) {
        ++files;
        const std::string name = entry.path().filename().string();
        const cglib::Srgb8Image want = cglib::to_srgb8(Image::load(entry.path().string()));
        ASSERT_TRUE(fs::exists(out / name)) << folder << ": cg wrote no " << name;
        const cglib::Srgb8Image got = cglib::to_srgb8(Image::load((out / name).string()));
        ASSERT_EQ(got.width, want.width) << folder << "/" << name;
        ASSERT_EQ(got.height, want.height) << folder << "/" << name;
        int worst = 0, moved = 0;
        size_t worst_at = 0;
        for (size_t i = 0; i < want.rgba.size(); ++i) {
            const int d = std::abs(int(got.rgba[i]) - int(want.rgba[i]));
            moved += d > 0;
            if (d > worst) {
                worst = d;
                worst_at = i;
            }
        }
        const size_t pixel = worst_at / 4;
        EXPECT_LE(worst, levels) << folder << "/" << name << ": pixel (" << pixel % size_t(want.width) << ", "
                                 << pixel / size_t(want.width) << ") channel " << worst_at % 4 << " is "
                                 << int(got.rgba[worst_at]) << ", recorded " << int(want.rgba[worst_at]) << "; "
                                 << moved << " values differ";
    }
    EXPECT_GT(files, 0) << "nothing recorded in " << (golden / folder);
}

std::string gauss(const std::string& more)
{
    return "--gauss --image-file " + quoted(golden / "input_astronaut_97x83.png") + " " + more;
}

} // namespace

TEST(BatchOutputs, GaussClampWithinOneLevel)
{
    expect_matches_recording("gauss_clamp", gauss("--wrap clamp"), 1);
}

TEST(BatchOutputs, GaussZeroWithinOneLevel)
{
    expect_matches_recording("gauss_zero", gauss("--wrap zero"), 1);
}

TEST(BatchOutputs, GaussRepeatWithinOneLevel)
{
    expect_matches_recording("gauss_repeat", gauss("--wrap repeat"), 1);
}

TEST(BatchOutputs, GaussCustomSettingsWithinOneLevel)
{
    expect_matches_recording("gauss_sigma0", gauss("--sigma 0 --kernel-size 5 --wrap zero"), 1);
    expect_matches_recording("gauss_sigma1.5", gauss("--sigma 1.5 --wrap repeat"), 1);
}

TEST(BatchOutputs, BvhPicturesAreIdentical)
{
    expect_matches_recording(
        "bvh_small_room", "--bvh --scene-file " + quoted(scenes / "small_room.glb") + " --resolution 160x120", 0);
    expect_matches_recording(
        "bvh_hall", "--bvh --scene-file " + quoted(scenes / "hall.glb") + " --resolution 128x96", 0);
    expect_matches_recording("bvh_hall_sah",
        "--bvh --scene-file " + quoted(scenes / "hall.glb")
            + " --resolution 128x96 --builder sah --leaf-size 4 --intersector moller --traversal iterative",
        0);
    expect_matches_recording("bvh_hall_camera",
        "--bvh --scene-file " + quoted(scenes / "hall.glb")
            + " --resolution 96x64 --camera 10,6,3,0,2,0,70 --exposure 2",
        0);
}

TEST(BatchOutputs, FourierWithinOneLevelAndSpectrumPicturesIdentical)
{
    const std::string spectrum = "--fourier --spectrum " + quoted(golden / "input_spectrum_61x47.pfm");
    expect_matches_recording("fourier", spectrum, 1);
    expect_matches_recording("fourier_fft", spectrum + " --method fft", 0);
}

// =========================================================================================
// Staging folders of killed runs
// =========================================================================================

namespace {

/// The id of a child process that has ended and been reaped: no process has it, until the
/// system has handed out a whole round of ids.
std::string ended_process_id()
{
    const pid_t child = ::fork();
    if (child == 0)
        ::_exit(0);
    ::waitpid(child, nullptr, 0);
    return std::to_string(child);
}

/// `folder` with a partial image inside, as a run killed while writing leaves it.
fs::path partial_staging_folder(const fs::path& folder)
{
    fs::create_directories(folder);
    std::ofstream(folder / "partial.png", std::ios::binary) << "\x89PNG\r\n\x1a\n cut short";
    return folder / "partial.png";
}

/// Runs a small Gauss job into `out`; it must succeed.
void run_batch_into(const fs::path& out)
{
    const cglib_test::CommandResult result = cglib_test::run_cg(gauss("--output-dir " + quoted(out)));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_TRUE(fs::exists(out / "gauss_original.png")) << "the run wrote its results";
}

} // namespace

TEST(BatchOutputs, StagingFolderOfAnEndedRunIsRemoved)
{
    const fs::path out = cglib_test::scratch_dir() / "out";
    const fs::path stale = out / (".cg-staging-" + ended_process_id());
    partial_staging_folder(stale);
    run_batch_into(out);
    EXPECT_FALSE(fs::exists(stale)) << stale;
}

TEST(BatchOutputs, StagingFolderOfARunningProcessIsKept)
{
    // This test's process runs while cg does: as far as cg can tell, another cg writing there.
    const fs::path out = cglib_test::scratch_dir() / "out";
    const fs::path partial = partial_staging_folder(out / (".cg-staging-" + std::to_string(::getpid())));
    run_batch_into(out);
    EXPECT_TRUE(fs::exists(partial)) << partial;
}

TEST(BatchOutputs, OnlyFoldersNamedExactlyAsStagingFoldersAreRemoved)
{
    const fs::path dir = cglib_test::scratch_dir();
    const fs::path out = dir / "out";
    const std::string dead = ended_process_id();
    std::vector<fs::path> kept = {
        partial_staging_folder(out / (".cg-staging-0" + dead)),
        partial_staging_folder(out / (".cg-staging-" + dead + "x")),
        partial_staging_folder(out / ".cg-staging-"),
        partial_staging_folder(out / (".cg-probe-" + dead)),
        partial_staging_folder(out / ("cg-staging-" + dead)),
    };
    // A file of a staging folder's name, and a link of one to a folder elsewhere.
    const fs::path file = out / (".cg-staging-" + ended_process_id());
    std::ofstream(file) << "not a folder";
    kept.push_back(file);
    const fs::path target = partial_staging_folder(dir / "elsewhere");
    const fs::path link = out / (".cg-staging-" + ended_process_id());
    fs::create_directory_symlink(dir / "elsewhere", link);
    kept.push_back(target);
    run_batch_into(out);
    for (const fs::path& path : kept)
        EXPECT_TRUE(fs::exists(path)) << path;
    EXPECT_TRUE(fs::is_symlink(link)) << link;
}
