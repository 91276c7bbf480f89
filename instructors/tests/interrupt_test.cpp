// Ctrl-C (SIGINT) during a batch job: the job stops after its current step, nothing is
// written, and cg exits with status 130 after one line "cg: interrupted".
//
// The tests in this process raise SIGINT once and then share the interrupted state, so
// each of them works whichever runs first.
#include "cg_process.h"
#include "test_support.h"

#include <cglib/jobs/batch.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/jobs/fourier_job.h>
#include <cglib/jobs/gauss_job.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace jobs = cglib::jobs;
using cglib_test::files_in;
using cglib_test::scratch_dir;

std::string quoted(const fs::path& path)
{
    return "'" + path.string() + "'";
}

// SIGINT as Ctrl-C sends it, after the handler cg installs. Once only: the handler makes
// the next SIGINT end the program.
void interrupt_this_process()
{
    if (jobs::interrupted())
        return;
    jobs::stop_on_interrupt();
    std::raise(SIGINT);
}

Image small_image()
{
    Image image(9, 7);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            image.setPixel(x, y, glm::vec4(x / 8.0f, y / 6.0f, 0.5f, 1.0f));
    return image;
}

// Waits for cg to print `started`, then `delay`, sends SIGINT and expects exit status 130,
// "cg: interrupted" as the last line and no file in `out`.
void expect_interrupted_cleanly(const std::string& arguments, const std::string& started,
    std::chrono::milliseconds delay, const fs::path& out, const fs::path& log)
{
    cglib_test::CgProcess cg(arguments + " --output-dir " + quoted(out), log);
    ASSERT_TRUE(cg.started());
    // Up to a minute, both waits: cg starts its job and ends after SIGINT within a second
    // on an idle machine; the bound only ends a run that hangs, with room for a loaded one.
    ASSERT_TRUE(cg.wait_for_output(started, 60.0)) << "cg did not start the job:\n" << cg.output();
    std::this_thread::sleep_for(delay);
    ASSERT_EQ(::kill(cg.pid(), SIGINT), 0);
    const int status = cg.wait(60.0);
    EXPECT_FALSE(cg.timed_out()) << "cg ran on after SIGINT:\n" << cg.output();
    EXPECT_EQ(status, jobs::interrupted_exit_status) << "exit status (-1: ended by the signal itself):\n"
                                                     << cg.output();
    const std::string output = cg.output();
    const std::string last = "cg: interrupted\n";
    EXPECT_TRUE(output.size() >= last.size() && output.compare(output.size() - last.size(), last.size(), last) == 0)
        << "the last line is 'cg: interrupted':\n"
        << output;
    EXPECT_TRUE(files_in(out).empty()) << "left in " << out << ": " << files_in(out).size() << " file(s)";
}

} // namespace

TEST(Interrupt, SigintSetsTheFlagInsteadOfEndingTheProgram)
{
    interrupt_this_process();
    EXPECT_TRUE(jobs::interrupted());
    EXPECT_THROW(jobs::throw_if_interrupted(), jobs::Interrupted);
}

TEST(Interrupt, WriteOutputsWritesNothingOnceInterrupted)
{
    interrupt_this_process();
    const fs::path out = scratch_dir() / "out";
    EXPECT_THROW(jobs::write_outputs(out.string(), { { "a.png", small_image() }, { "b.png", small_image() } }),
        jobs::Interrupted);
    EXPECT_TRUE(files_in(out).empty()) << files_in(out).size() << " file(s) and folders left";
}

TEST(Interrupt, JobsStopBeforeTheirWorkOnceInterrupted)
{
    interrupt_this_process();
    const fs::path dir = scratch_dir();
    const fs::path image = dir / "small.png";
    small_image().save(image.string());
    jobs::SilentReport report;

    jobs::GaussOptions gauss;
    gauss.image_file = image.string();
    EXPECT_THROW(jobs::run_gauss(gauss, report), jobs::Interrupted);

    jobs::BvhOptions bvh;
    bvh.scene_file = (fs::path(CGLIB_ASSETS_DIR) / "scenes" / "small_room.glb").string();
    bvh.width = 16;
    bvh.height = 16;
    EXPECT_THROW(jobs::run_bvh(bvh, std::nullopt, report), jobs::Interrupted);

    jobs::FourierOptions fourier;
    fourier.spectrum_file = (fs::path(CGLIB_ASSETS_DIR) / "mystery.pfm").string();
    fourier.method = "fft";
    EXPECT_THROW(jobs::run_fourier(fourier, report), jobs::Interrupted);
}

TEST(Interrupt, SigintDuringARenderExits130AndWritesNothing)
{
    // The hall at 4096 x 4096 renders for minutes; the limit is lifted so that it may start.
    // SIGINT comes a second after the job says it starts rendering.
    const fs::path dir = scratch_dir();
    expect_interrupted_cleanly("--bvh --resolution 4096x4096 --max-work inf", "  rendering: ", std::chrono::seconds(1),
        dir / "out", dir / "cg.log");
    std::ifstream log(dir / "cg.log");
    const std::string output((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(output.find("Shaded: "), std::string::npos) << "the render had begun:\n" << output;
}

TEST(Interrupt, SigintDuringAFilterExits130AfterItAndWritesNothing)
{
    // The students' filter cannot be stopped from inside: cg stops when it returns. SIGINT
    // comes as the job starts its first filter, the 2D one of 49 x 49 taps on 256 x 256
    // pixels (about a second, against milliseconds for the signal to arrive).
    const fs::path dir = scratch_dir();
    Image image(256, 256);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            image.setPixel(x, y, glm::vec4((x ^ y) % 7 / 6.0f, 0.5f, 0.25f, 1.0f));
    const fs::path file = dir / "input.png";
    image.save(file.string());
    expect_interrupted_cleanly("--gauss --sigma 10 --kernel-size 49 --image-file " + quoted(file),
        "Gauss: ", std::chrono::milliseconds(0), dir / "out", dir / "cg.log");
}
