// Frames per second of the Shaded mode on the hall at 1024x768: cglib's renderer with the
// median and SAH builders on 1 and 2 threads, beside Embree 3 casting the same primary and
// shadow rays with the same shading, tiles and threads (when libembree-dev is installed).
#include <cglib/rt/bvh.h>
#include <cglib/rt/camera.h>
#include <cglib/rt/renderer.h>
#include <cglib/rt/scene.h>
#include <cglib/rt/shading.h>

#include <benchmark/benchmark.h>
#include <glm/glm.hpp>

#ifdef CGLIB_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

#include <atomic>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

constexpr int width = 1024, height = 768;

const Scene& hall()
{
    static const Scene scene = cglib::load_scene(CGLIB_ASSETS_DIR "/scenes/hall.glb");
    return scene;
}

cglib::Camera hall_camera()
{
    const Scene& scene = hall();
    if (!scene.camera)
        throw std::runtime_error("hall.glb has no camera");
    const SceneCamera& c = *scene.camera;
    return cglib::Camera(c.eye, c.target, c.up, c.vertical_fov_degrees, width, height);
}

const BVH& hall_bvh(BvhBuilder builder)
{
    static std::map<BvhBuilder, std::unique_ptr<BVH>> built;
    std::unique_ptr<BVH>& bvh = built[builder];
    if (!bvh) {
        BvhConfig config;
        config.builder = builder;
        bvh = std::make_unique<BVH>(hall().soup, config);
    }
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
    const cglib::Renderer renderer(hall_bvh(state.range(0) ? BvhBuilder::SAH : BvhBuilder::Median), settings);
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
    ->ArgNames({"sah", "threads"})
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

#ifdef CGLIB_HAVE_EMBREE

// The hall in an Embree scene (default build quality, as applications use it).
struct EmbreeHall {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;

    EmbreeHall()
    {
        const TriangleSoup& soup = hall().soup;
        device = rtcNewDevice(nullptr);
        scene = rtcNewScene(device);
        RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), soup.vertices.size()));
        auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), soup.num_triangles()));
        for (size_t i = 0; i < soup.vertices.size(); ++i) {
            vertices[3 * i] = soup.vertices[i].x;
            vertices[3 * i + 1] = soup.vertices[i].y;
            vertices[3 * i + 2] = soup.vertices[i].z;
            indices[i] = static_cast<unsigned>(i);
        }
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(scene, geometry);
        rtcReleaseGeometry(geometry);
        rtcCommitScene(scene);
    }
    ~EmbreeHall()
    {
        rtcReleaseScene(scene);
        rtcReleaseDevice(device);
    }
};

// One Shaded frame with Embree's rtcIntersect1 and rtcOccluded1 and cglib's shading, over
// the same tiles and the same kind of thread pool as cglib's renderer. Returns the rays cast.
std::int64_t embree_frame(const EmbreeHall& embree, const cglib::Camera& camera, int threads, Image& image)
{
    const cglib::RenderSettings settings;
    const glm::vec3 light = glm::normalize(settings.light_direction);
    const TriangleSoup& soup = hall().soup;
    const std::vector<cglib::Tile> tiles = cglib::make_tiles(width, height, settings.tile_size);
    std::atomic<size_t> next{0};
    std::atomic<std::int64_t> rays{0};
    auto worker = [&] {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        std::int64_t my_rays = 0;
        for (size_t t; (t = next.fetch_add(1)) < tiles.size();) {
            const cglib::Tile& tile = tiles[t];
            for (int y = tile.y0; y < tile.y1; ++y)
                for (int x = tile.x0; x < tile.x1; ++x) {
                    const Ray ray = camera.ray(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
                    RTCRayHit hit{};
                    hit.ray.org_x = ray.origin.x, hit.ray.org_y = ray.origin.y, hit.ray.org_z = ray.origin.z;
                    hit.ray.dir_x = ray.direction.x, hit.ray.dir_y = ray.direction.y, hit.ray.dir_z = ray.direction.z;
                    hit.ray.tnear = 0.0f;
                    hit.ray.tfar = ray.tmax;
                    hit.ray.mask = ~0u;
                    hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                    rtcIntersect1(embree.scene, &context, &hit);
                    ++my_rays;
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
                            RTCRay occlusion{};
                            occlusion.org_x = shadow.origin.x, occlusion.org_y = shadow.origin.y;
                            occlusion.org_z = shadow.origin.z;
                            occlusion.dir_x = shadow.direction.x, occlusion.dir_y = shadow.direction.y;
                            occlusion.dir_z = shadow.direction.z;
                            occlusion.tnear = 0.0f;
                            occlusion.tfar = shadow.tmax;
                            occlusion.mask = ~0u;
                            rtcOccluded1(embree.scene, &context, &occlusion);
                            ++my_rays;
                            lit = occlusion.tfar >= 0.0f; // Embree sets tfar to -inf when occluded
                        }
                        color = cglib::shade_diffuse(surface, light, settings.ambient, lit);
                    }
                    image.pixel(x, y) = glm::vec4(color, 1.0f);
                }
        }
        rays += my_rays;
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(worker);
    worker();
    for (std::thread& thread : pool)
        thread.join();
    return rays.load();
}

// Argument: threads.
void BM_EmbreeShadedHall(benchmark::State& state)
{
    static const EmbreeHall embree;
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
