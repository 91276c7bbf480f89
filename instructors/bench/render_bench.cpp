// Frames per second of the Shaded mode on the hall at 1024x768: cglib's renderer with the
// median and SAH builders on 1 and 2 threads, beside Embree 3 casting the same primary and
// shadow rays with the same shading, tiles and threads (when libembree-dev is installed).
#include <cglib/core/parallel.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/camera.h>
#include <cglib/rt/renderer.h>
#include <cglib/rt/scene_file.h>
#include <cglib/rt/shading.h>

#include <benchmark/benchmark.h>
#include <glm/glm.hpp>

#ifdef CGLIB_HAVE_EMBREE
#include "embree_scene.h"
#endif

#include <atomic>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

namespace {

constexpr int width = 1024, height = 768;

const cglib::SceneFile& hall()
{
    static const cglib::SceneFile scene = cglib::load_scene(CGLIB_ASSETS_DIR "/scenes/hall.glb");
    return scene;
}

cglib::Camera hall_camera()
{
    if (!hall().camera)
        throw std::runtime_error("hall.glb has no camera");
    return cglib::Camera(*hall().camera, width, height);
}

// The framework's iterative traversal, over the tree of `builder`.
cglib::jobs::BvhConfig config_of(std::string builder)
{
    cglib::jobs::BvhConfig config;
    config.builder = builder;
    config.traversal = "iterative";
    return config;
}

const BVH& hall_bvh(std::string builder)
{
    static std::map<std::string, std::shared_ptr<const BVH>> built;
    std::shared_ptr<const BVH>& bvh = built[builder];
    if (!bvh)
        bvh = cglib::jobs::build_bvh(std::make_shared<const TriangleSoup>(hall().soup), config_of(builder));
    return *bvh;
}

void report(benchmark::State& state, std::int64_t rays)
{
    state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["Mrays/s"] = benchmark::Counter(static_cast<double>(rays) * 1e-6, benchmark::Counter::kIsRate);
}

// Arguments: builder (0 median, 1 SAH), threads.
void BM_ShadedHall(benchmark::State& state)
{
    cglib::RenderSettings settings;
    settings.mode = cglib::RenderMode::Shaded;
    settings.threads = static_cast<int>(state.range(1));
    const std::string builder = state.range(0) ? "sah" : "median";
    const cglib::Renderer renderer(hall_bvh(builder), cglib::jobs::bvh_queries(config_of(builder)), settings);
    const cglib::Camera camera = hall_camera();
    cglib::Frame frame;
    std::int64_t rays = 0;
    for (auto _ : state) {
        rays += renderer.render(camera, frame).rays;
        benchmark::DoNotOptimize(frame.color.pixels().data());
    }
    report(state, rays);
}
BENCHMARK(BM_ShadedHall)
    ->ArgNames({ "sah", "threads" })
    ->ArgsProduct({ { 0, 1 }, { 1, 2 } })
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

#ifdef CGLIB_HAVE_EMBREE

// One Shaded frame with Embree's rtcIntersect1 and rtcOccluded1 and cglib's shading, over
// the same tiles and threads as cglib's renderer. Returns the rays cast.
std::int64_t embree_frame(const EmbreeScene& embree, const cglib::Camera& camera, int threads, Image& image)
{
    const cglib::RenderSettings settings;
    const glm::vec3 light = glm::normalize(settings.light_direction);
    const TriangleSoup& soup = hall().soup;
    const std::vector<cglib::Tile> tiles = cglib::make_tiles(width, height, settings.tile_size);
    std::atomic<std::int64_t> rays { 0 };
    // One tile at a time on cglib's parallel_for, as cglib's renderer runs its tiles.
    cglib::parallel_for(0, static_cast<int>(tiles.size()), threads, 1, [&](int t) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        std::int64_t tile_rays = 0;
        const cglib::Tile& tile = tiles[static_cast<size_t>(t)];
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                const Ray ray = camera.ray(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
                RTCRayHit hit = embree_ray_hit(ray);
                rtcIntersect1(embree.scene, &context, &hit);
                ++tile_rays;
                glm::vec3 color = settings.background;
                if (hit.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
                    Intersection isect;
                    isect.t = hit.ray.tfar;
                    isect.triangle = static_cast<int>(hit.hit.primID);
                    isect.u = hit.hit.u;
                    isect.v = hit.hit.v;
                    const cglib::SurfacePoint surface = cglib::surface_point(soup, ray, isect);
                    Ray shadow;
                    bool lit = false;
                    if (cglib::shadow_ray(surface, light, &shadow)) {
                        RTCRay occlusion = embree_ray(shadow);
                        rtcOccluded1(embree.scene, &context, &occlusion);
                        ++tile_rays;
                        lit = !embree_occluded(occlusion);
                    }
                    color = cglib::shade_diffuse(surface, light, settings.ambient, lit);
                }
                image.pixel(x, y) = glm::vec4(color, 1.0f);
            }
        rays += tile_rays;
    });
    return rays.load();
}

// Argument: threads.
void BM_EmbreeShadedHall(benchmark::State& state)
{
    // The hall at Embree's default settings, as applications use it.
    static const EmbreeScene embree(hall().soup, nullptr);
    const cglib::Camera camera = hall_camera();
    Image image(width, height);
    std::int64_t rays = 0;
    for (auto _ : state) {
        rays += embree_frame(embree, camera, static_cast<int>(state.range(0)), image);
        benchmark::DoNotOptimize(image.pixels().data());
    }
    report(state, rays);
}
BENCHMARK(BM_EmbreeShadedHall)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

#endif

} // namespace

BENCHMARK_MAIN();
