// load_scene on the shipped scenes, against two references measured in the same run:
// tinygltf's parse alone (what any loader built on tinygltf pays before it has a single
// triangle) and filling a TriangleSoup of the hall's size with constants (what writing
// the result costs at least: 24 MB of fresh memory).
//
//   build/bench/scene_loader_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <cglib/rt/scene_file.h>

#include <benchmark/benchmark.h>

#include <tiny_gltf.h>

#include <stdexcept>
#include <string>

namespace {

std::string scene_path(const std::string& name)
{
    return std::string(CGLIB_ASSETS_DIR) + "/scenes/" + name;
}

bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*)
{
    return true;
}

void BM_LoadScene(benchmark::State& state, const std::string& name)
{
    const std::string path = scene_path(name);
    std::size_t triangles = 0;
    for (auto _ : state) {
        const cglib::SceneFile scene = cglib::load_scene(path);
        triangles = scene.soup.num_triangles();
        benchmark::DoNotOptimize(scene.soup.vertices.data());
    }
    state.counters["triangles"] = static_cast<double>(triangles);
    state.counters["Mtriangles/s"]
        = benchmark::Counter(static_cast<double>(triangles) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_TinygltfParseOnly(benchmark::State& state, const std::string& name)
{
    const std::string path = scene_path(name);
    for (auto _ : state) {
        tinygltf::TinyGLTF gltf;
        gltf.SetImageLoader(&skip_image, nullptr);
        tinygltf::Model model;
        std::string err, warn;
        if (!gltf.LoadBinaryFromFile(&model, &err, &warn, path)) {
            state.SkipWithError(err.c_str());
            break;
        }
        benchmark::DoNotOptimize(model.buffers.data());
    }
}

void BM_FillSoupOnly(benchmark::State& state)
{
    const std::size_t triangles = static_cast<std::size_t>(state.range(0));
    for (auto _ : state) {
        TriangleSoup soup;
        soup.vertices.reserve(3 * triangles);
        soup.normals.reserve(3 * triangles);
        soup.material_ids.reserve(triangles);
        for (std::size_t i = 0; i < 3 * triangles; ++i) {
            soup.vertices.push_back(glm::vec3(static_cast<float>(i)));
            soup.normals.push_back(glm::vec3(0.0f, 0.0f, 1.0f));
        }
        soup.material_ids.assign(triangles, 0);
        benchmark::DoNotOptimize(soup.vertices.data());
    }
}

BENCHMARK_CAPTURE(BM_LoadScene, hall, std::string("hall.glb"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TinygltfParseOnly, hall, std::string("hall.glb"))->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FillSoupOnly)->Arg(262020)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadScene, small_room, std::string("small_room.glb"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TinygltfParseOnly, small_room, std::string("small_room.glb"))->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
