// The viewer's numbers: time from launching cg to its first frame, frames per second of the
// UI while the BVH scene renders and while its ray inspector steps, and the memory each
// scene holds once its picture is shown.
// Needs a display: run it under  xvfb-run -a -s "-screen 0 1600x1000x24" build/bench/viewer_bench
// Times are manual (one viewer run per iteration); the counters carry the other numbers.
#include <cglib/gui/viewer.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace {

std::string scratch_png(const char* name)
{
    return (std::filesystem::temp_directory_path() / (std::string("cglib_viewer_bench_") + name + ".png")).string();
}

// `cg` as a user starts it, from the launch of the process (loading its shared libraries
// included) until it has closed again after its first frame: a bound from above, as it
// also holds closing the window, some 15 ms.
void BM_LaunchToFirstFrame(benchmark::State& state)
{
    for (auto _ : state) {
        char program[] = CGLIB_CG_PROGRAM;
        char frames[] = "--frames";
        char one[] = "1";
        char* argv[] = { program, frames, one, nullptr };
        const auto start = std::chrono::steady_clock::now();
        pid_t child = 0;
        int status = 0;
        if (posix_spawn(&child, program, nullptr, nullptr, argv, environ) != 0 || waitpid(child, &status, 0) != child
            || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
            state.SkipWithError("cg --frames 1 failed");
            break;
        }
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
}
BENCHMARK(BM_LaunchToFirstFrame)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

// Inside the process: from run_viewer's start, no scene chosen, one frame.
void BM_TimeToFirstFrame(benchmark::State& state)
{
    for (auto _ : state) {
        cglib::gui::ViewerOptions options;
        options.frame_limit = 1;
        const cglib::gui::ViewerReport report = cglib::gui::run_viewer(options);
        state.SetIterationTime(report.seconds_to_first_frame);
    }
}
BENCHMARK(BM_TimeToFirstFrame)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

// A scene shown until its picture is complete (screenshot mode); the time is the whole
// run, the counters the UI's frame rate while work ran and the scene's memory.
void show_scene(
    benchmark::State& state, const char* scene, const char* image, std::optional<glm::ivec2> inspect = std::nullopt)
{
    for (auto _ : state) {
        cglib::gui::ViewerOptions options;
        options.scene = scene;
        options.image = image;
        options.bvh.inspect = inspect;
        options.screenshot = scratch_png(scene);
        const auto start = std::chrono::steady_clock::now();
        const cglib::gui::ViewerReport report = cglib::gui::run_viewer(options);
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        state.counters["ui_fps_while_busy"]
            = report.busy_seconds > 0.0 ? report.busy_frames / report.busy_seconds : 0.0;
        state.counters["busy_frames"] = double(report.busy_frames);
        // While a render reports its progress: the number the viewer's issue sets a target for.
        state.counters["ui_fps_while_rendering"]
            = report.progress_seconds > 0.0 ? report.progress_frames / report.progress_seconds : 0.0;
        state.counters["scene_MB"] = double(report.scene_memory.at(scene)) / 1e6;
        std::filesystem::remove(options.screenshot);
    }
}

void BM_GaussSheetSetting(benchmark::State& state)
{
    show_scene(state, "Gauss", "sigma10_49x49_separable");
}
BENCHMARK(BM_GaussSheetSetting)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_FourierReconstruction(benchmark::State& state)
{
    show_scene(state, "Fourier", "reconstruction");
}
BENCHMARK(BM_FourierReconstruction)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

// The hall (261,636 triangles): load, median build, coarse and fine render of the window.
void BM_BvhHallShaded(benchmark::State& state)
{
    show_scene(state, "BVH", "shaded");
}
BENCHMARK(BM_BvhHallShaded)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

// The same with the ray inspector open on a pixel: the trace is drawn over every frame of
// the progressive render (each frame composes the rows that the finished tiles changed).
void BM_BvhHallInspectedShaded(benchmark::State& state)
{
    show_scene(state, "BVH", "shaded", glm::ivec2(500, 400));
}
BENCHMARK(BM_BvhHallInspectedShaded)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

// The ray inspector stepping on the hall, at the default window (a 1000 x 920 render): once
// the picture is complete, the trace's steps play in a loop, one per frame, each frame
// drawing the overlay and composing, converting and uploading the rows that changed (the
// costliest way of stepping through). ui_fps_while_stepping is the frame rate (the viewer
// paces frames to 60 per second at most), cpu_ms_per_step the processor time a frame took:
// its cost, which other work on the machine does not change (nothing runs in the
// background then).
void BM_BvhHallInspectorStepping(benchmark::State& state)
{
    for (auto _ : state) {
        cglib::gui::ViewerOptions options;
        options.scene = "BVH";
        options.image = "shaded";
        options.bvh.inspect = glm::ivec2(500, 400);
        options.play_inspection = true;
        options.frame_limit = 1500;
        const auto start = std::chrono::steady_clock::now();
        const cglib::gui::ViewerReport report = cglib::gui::run_viewer(options);
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        state.counters["ui_fps_while_stepping"]
            = report.animation_seconds > 0.0 ? report.animation_frames / report.animation_seconds : 0.0;
        state.counters["cpu_ms_per_step"]
            = report.animation_frames > 0 ? 1e3 * report.animation_cpu_seconds / report.animation_frames : 0.0;
        state.counters["stepping_frames"] = double(report.animation_frames);
        state.counters["scene_MB"] = double(report.scene_memory.at("BVH")) / 1e6;
    }
}
BENCHMARK(BM_BvhHallInspectorStepping)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
