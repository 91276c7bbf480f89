// BVH benchmark on the shipped hall scene (about 262,000 triangles): build time of the
// median and SAH builders, and single-thread ray throughput (Mrays/s) for 1024 x 768
// primary rays from the scene's camera and 1,000,000 incoherent rays, for every builder,
// intersector and traversal. With libembree-dev installed, Embree 3 (rtcIntersect1, one
// thread) runs on the same triangles and rays in the same process.
//
//   bvh_bench [--scene FILE] [Google Benchmark flags]
#include <cglib/jobs/bvh_job.h>
#include <cglib/methods/bvh_traversal.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/bvh_statistics.h>
#include <cglib/rt/scene_file.h>

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#ifdef CGLIB_HAVE_EMBREE
#include "embree_scene.h"
#endif

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using cglib::TriangleIntersector;
using cglib::jobs::BvhConfig;

std::string scene_path = CGLIB_ASSETS_DIR "/scenes/hall.glb";

struct Workload {
    std::shared_ptr<const TriangleSoup> soup;
    std::optional<cglib::CameraView> camera;
    std::vector<Ray> primary;
    std::vector<Ray> incoherent;
};

// 1024 x 768 pinhole rays through pixel centres from the scene's camera (or, for a file
// without one, from outside the bounds looking at their centre).
std::vector<Ray> primary_rays(const std::optional<cglib::CameraView>& scene_camera, glm::vec3 lo, glm::vec3 hi)
{
    cglib::CameraView camera;
    if (scene_camera) {
        camera = *scene_camera;
    } else {
        camera.target = 0.5f * (lo + hi);
        camera.eye = camera.target + glm::vec3(0.0f, 0.25f, 1.0f) * glm::length(hi - lo);
        camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
        camera.vertical_fov_degrees = 60.0f;
    }
    const int width = 1024, height = 768;
    const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float half_height = std::tan(glm::radians(camera.vertical_fov_degrees) * 0.5f);
    const float half_width = half_height * float(width) / float(height);
    std::vector<Ray> rays;
    rays.reserve(size_t(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float sx = (2.0f * (float(x) + 0.5f) / float(width) - 1.0f) * half_width;
            const float sy = (1.0f - 2.0f * (float(y) + 0.5f) / float(height)) * half_height;
            Ray ray;
            ray.origin = camera.eye;
            ray.direction = glm::normalize(forward + sx * right + sy * up);
            rays.push_back(ray);
        }
    return rays;
}

// 1,000,000 rays from uniform points in the scene's box in uniform directions (seeded).
std::vector<Ray> incoherent_rays(glm::vec3 lo, glm::vec3 hi)
{
    std::mt19937 rng(2017);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    std::vector<Ray> rays(1000000);
    for (Ray& ray : rays) {
        // One draw a statement, z first: the order of a call's arguments is unspecified, and
        // g++ took them right to left when these rays were first measured.
        const float z = unit(rng), y = unit(rng), x = unit(rng);
        ray.origin = lo + (hi - lo) * glm::vec3(x, y, z);
        glm::vec3 d;
        do {
            const float dz = normal(rng), dy = normal(rng), dx = normal(rng);
            d = glm::vec3(dx, dy, dz);
        } while (glm::length(d) < 1e-3f);
        ray.direction = glm::normalize(d);
    }
    return rays;
}

const Workload& workload()
{
    static const Workload w = [] {
        Workload result;
        cglib::SceneFile scene = cglib::load_scene(scene_path);
        glm::vec3 lo, hi;
        cglib::jobs::soup_bounds(scene.soup, &lo, &hi);
        result.camera = scene.camera;
        result.soup = std::make_shared<const TriangleSoup>(std::move(scene.soup));
        result.primary = primary_rays(result.camera, lo, hi);
        result.incoherent = incoherent_rays(lo, hi);
        return result;
    }();
    return w;
}

BvhConfig make_config(std::string builder, TriangleIntersector intersector, std::string traversal)
{
    BvhConfig config;
    config.builder = builder;
    config.intersector = intersector;
    config.traversal = traversal;
    return config;
}

// One BVH per builder and intersector, built once.
const BVH& bvh_for(const BvhConfig& config)
{
    static std::vector<std::pair<BvhConfig, std::shared_ptr<const BVH>>> cache;
    for (const auto& [built, bvh] : cache)
        if (built.builder == config.builder && built.intersector == config.intersector)
            return *bvh;
    cache.emplace_back(config, cglib::jobs::build_bvh(workload().soup, config));
    return *cache.back().second;
}

void set_ray_counters(benchmark::State& state, size_t rays, size_t hits)
{
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(rays));
    state.counters["Mrays/s"] = benchmark::Counter(double(rays) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["hit%"] = 100.0 * double(hits) / double(rays);
}

void BM_Build(benchmark::State& state, std::string builder)
{
    const BvhConfig config = make_config(builder, TriangleIntersector::Watertight, "iterative");
    std::shared_ptr<const BVH> bvh;
    for (auto _ : state) {
        bvh.reset(); // the last tree's memory goes first, as in the viewer
        bvh = cglib::jobs::build_bvh(workload().soup, config);
        benchmark::DoNotOptimize(bvh->nodes.data());
    }
    const cglib::BvhStatistics statistics = cglib::bvh_statistics(*bvh);
    state.counters["triangles"] = statistics.triangles;
    state.counters["nodes"] = statistics.nodes;
    state.counters["depth"] = statistics.depth;
    state.counters["SAH cost"] = statistics.sah_cost;
    state.counters["bytes/tri"] = statistics.bytes_per_triangle;
}

void BM_Trace(benchmark::State& state, const std::vector<Ray>* rays, BvhConfig config)
{
    const BVH& bvh = bvh_for(config);
    const auto nearest = cglib::jobs::bvh_queries(config).nearest;
    size_t hits = 0;
    for (auto _ : state) {
        hits = 0;
        for (const Ray& ray : *rays) {
            Intersection isect;
            hits += nearest(bvh, ray, &isect);
        }
        benchmark::DoNotOptimize(hits);
    }
    set_ray_counters(state, rays->size(), hits);
}

void BM_Occluded(benchmark::State& state, const std::vector<Ray>* rays, BvhConfig config)
{
    const BVH& bvh = bvh_for(config);
    size_t hits = 0;
    for (auto _ : state) {
        hits = 0;
        for (const Ray& ray : *rays)
            hits += cglib::intersect_any(bvh, ray);
        benchmark::DoNotOptimize(hits);
    }
    set_ray_counters(state, rays->size(), hits);
}

#ifdef CGLIB_HAVE_EMBREE

// Embree with one build thread, as cglib's builders have.
std::unique_ptr<EmbreeScene> build_embree(const TriangleSoup& soup)
{
    return std::make_unique<EmbreeScene>(soup, "threads=1");
}

const EmbreeScene& embree()
{
    static const std::unique_ptr<EmbreeScene> scene = build_embree(*workload().soup);
    return *scene;
}

void BM_EmbreeBuild(benchmark::State& state)
{
    const TriangleSoup& soup = *workload().soup;
    for (auto _ : state) {
        auto scene = build_embree(soup);
        benchmark::DoNotOptimize(scene.get());
    }
}

void BM_EmbreeTrace(benchmark::State& state, const std::vector<Ray>* rays)
{
    const EmbreeScene& scene = embree();
    size_t hits = 0;
    for (auto _ : state) {
        hits = 0;
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        for (const Ray& ray : *rays) {
            RTCRayHit rh = embree_ray_hit(ray);
            rtcIntersect1(scene.scene, &context, &rh);
            hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
        benchmark::DoNotOptimize(hits);
    }
    set_ray_counters(state, rays->size(), hits);
}

void BM_EmbreeOccluded(benchmark::State& state, const std::vector<Ray>* rays)
{
    const EmbreeScene& scene = embree();
    size_t hits = 0;
    for (auto _ : state) {
        hits = 0;
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        for (const Ray& r : *rays) {
            RTCRay ray = embree_ray(r);
            rtcOccluded1(scene.scene, &context, &ray);
            hits += embree_occluded(ray);
        }
        benchmark::DoNotOptimize(hits);
    }
    set_ray_counters(state, rays->size(), hits);
}

#endif

// The builder as the benchmarks' names spell it: "median" or "SAH".
std::string builder_label(const std::string& builder)
{
    return builder == "sah" ? "SAH" : builder;
}
const char* name(TriangleIntersector i)
{
    return i == TriangleIntersector::Watertight ? "watertight" : "MT";
}

void register_benchmarks()
{
    // Every benchmark is a whole pass over its ray set or one build, so few iterations do.
    const Workload& w = workload();
    auto setup = [](benchmark::internal::Benchmark* b) { b->Unit(benchmark::kMillisecond)->MinTime(0.5); };
    for (std::string builder : { "median", "sah" })
        setup(benchmark::RegisterBenchmark(("build/" + builder_label(builder)).c_str(), BM_Build, builder));
#ifdef CGLIB_HAVE_EMBREE
    setup(benchmark::RegisterBenchmark("build/embree", BM_EmbreeBuild));
#endif
    const std::pair<const char*, const std::vector<Ray>*> sets[]
        = { { "primary", &w.primary }, { "incoherent", &w.incoherent } };
    for (const auto& [set, rays] : sets) {
        for (std::string builder : { "median", "sah" })
            for (TriangleIntersector intersector :
                { TriangleIntersector::Watertight, TriangleIntersector::MollerTrumbore })
                for (std::string traversal : { "iterative", "recursive" }) {
                    const std::string label = std::string("intersect/") + set + "/" + builder_label(builder) + "/"
                        + name(intersector) + "/" + traversal;
                    setup(benchmark::RegisterBenchmark(
                        label.c_str(), BM_Trace, rays, make_config(builder, intersector, traversal)));
                }
#ifdef CGLIB_HAVE_EMBREE
        setup(
            benchmark::RegisterBenchmark((std::string("intersect/") + set + "/embree").c_str(), BM_EmbreeTrace, rays));
#endif
        setup(benchmark::RegisterBenchmark((std::string("occluded/") + set + "/SAH/watertight").c_str(), BM_Occluded,
            rays, make_config("sah", TriangleIntersector::Watertight, "iterative")));
#ifdef CGLIB_HAVE_EMBREE
        setup(benchmark::RegisterBenchmark(
            (std::string("occluded/") + set + "/embree").c_str(), BM_EmbreeOccluded, rays));
#endif
    }
}

} // namespace

int main(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--scene" && i + 1 < argc) {
            scene_path = argv[i + 1];
            for (int j = i; j + 2 <= argc; ++j)
                argv[j] = argv[j + 2];
            argc -= 2;
            break;
        }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 2;
    try {
        register_benchmarks();
    } catch (const std::exception& error) {
        std::fprintf(stderr, "bvh_bench: %s\n", error.what());
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
