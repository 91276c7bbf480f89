// Task 2 as a job (see jobs/bvh_job.h).
#include <cglib/jobs/bvh_job.h>

#include <cglib/core/asset_paths.h>
#include <cglib/core/heatmap.h>
#include <cglib/core/parallel.h>
#include <cglib/jobs/inspect_job.h>
#include <cglib/jobs/methods.h>
#include <cglib/rt/bvh_statistics.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace cglib::jobs {

void check_bvh_config(const BvhConfig& config)
{
    const BvhBuilderMethod& builder = bvh_builder_method(config.builder);
    bvh_traversal_method(config.traversal);
    const int leaf = config.max_triangles_in_leaf;
    if (leaf >= builder.min_leaf_size && leaf <= builder.max_leaf_size)
        return;
    if (builder.min_leaf_size == builder.max_leaf_size) {
        std::string others;
        for (const BvhBuilderMethod& b : bvh_builders())
            if (leaf >= b.min_leaf_size && leaf <= b.max_leaf_size)
                others += (others.empty() ? "" : " or ") + b.name;
        throw std::invalid_argument("the " + builder.name + " builder keeps the leaf size of "
            + std::to_string(builder.min_leaf_size) + "; leaf size " + std::to_string(leaf)
            + (others.empty() ? " needs another builder" : " needs the builder " + others));
    }
    throw std::invalid_argument("the leaf size must be from " + std::to_string(builder.min_leaf_size) + " to "
        + std::to_string(builder.max_leaf_size) + ", got " + std::to_string(leaf));
}

const char* intersector_name(TriangleIntersector intersector)
{
    return intersector == TriangleIntersector::MollerTrumbore ? "moller" : "watertight";
}

std::optional<TriangleIntersector> parse_intersector(const std::string& name)
{
    for (TriangleIntersector i : { TriangleIntersector::MollerTrumbore, TriangleIntersector::Watertight })
        if (name == intersector_name(i))
            return i;
    return std::nullopt;
}

BVH::Builder bvh_builder(const BvhConfig& config)
{
    check_bvh_config(config);
    return bvh_builder_method(config.builder).make(config.max_triangles_in_leaf);
}

bool intersect_by_recursion(const BVH& bvh, const Ray& ray, Intersection* isect)
{
    if (bvh.nodes.empty() || !is_valid_query(ray))
        return false;
    Intersection nearest;
    if (!bvh.intersect_recursive(ray, &nearest, 0))
        return false;
    *isect = nearest;
    return true;
}

BvhQueries bvh_queries(const BvhConfig& config)
{
    check_bvh_config(config);
    return bvh_traversal_method(config.traversal).queries;
}

std::shared_ptr<const BVH> build_bvh(std::shared_ptr<const TriangleSoup> soup, const BvhConfig& config)
{
    const BVH::Builder builder = bvh_builder(config);
    return std::make_shared<const BVH>(std::move(soup), builder, config.intersector);
}

void check_resolution(int width, int height)
{
    if (width < 0 || height < 0 || (width == 0) != (height == 0) || width > max_resolution || height > max_resolution)
        throw std::invalid_argument("the resolution must be from 1 to " + std::to_string(max_resolution)
            + " on each side, got " + std::to_string(width) + "x" + std::to_string(height));
}

void check_camera(const CameraView& camera)
{
    Camera(camera, 1, 1); // throws "camera: ..." naming what is wrong with it
}

void check_exposure(float exposure)
{
    if (!(std::isfinite(exposure) && exposure > 0.0f))
        throw std::invalid_argument("the exposure must be a number > 0, got " + std::to_string(exposure));
}

void check_bvh_options(const BvhOptions& options)
{
    check_bvh_config(options.config);
    check_resolution(options.width, options.height);
    if (options.camera)
        check_camera(*options.camera);
    check_exposure(options.exposure);
    if (options.threads < 0)
        throw std::invalid_argument("the thread count must not be negative");
    if (options.inspect && (options.inspect->x < 0 || options.inspect->y < 0))
        throw std::invalid_argument(
            format("the pixel to inspect must not be negative, got %d,%d", options.inspect->x, options.inspect->y));
}

std::string bvh_scene_file(const BvhOptions& options)
{
    return options.scene_file.empty() ? cglib::asset_path("scenes/hall.glb") : options.scene_file;
}

SceneFile load_bvh_scene(const std::string& path)
{
    SceneFile scene = load_scene(path);
    if (scene.soup.num_triangles() == 0)
        throw std::runtime_error(path + ": the scene has no triangles to render"
            + (scene.warnings.empty() ? std::string() : " (" + scene.warnings.front() + ")"));
    return scene;
}

void soup_bounds(const TriangleSoup& soup, glm::vec3* lo, glm::vec3* hi)
{
    *lo = glm::vec3(std::numeric_limits<float>::infinity());
    *hi = glm::vec3(-std::numeric_limits<float>::infinity());
    for (const glm::vec3& v : soup.vertices) {
        *lo = glm::min(*lo, v);
        *hi = glm::max(*hi, v);
    }
}

namespace {

// Camera's messages begin with "camera: ", which the scene file's message says already.
std::string camera_problem(const std::exception& error)
{
    const std::string message = error.what();
    const std::string prefix = "camera: ";
    return message.compare(0, prefix.size(), prefix) == 0 ? message.substr(prefix.size()) : message;
}

} // namespace

CameraView choose_camera(const std::optional<CameraView>& given, const SceneFile& scene, const std::string& scene_path,
    int width, int height)
{
    if (given)
        return *given;
    if (scene.camera) {
        try {
            Camera(*scene.camera, width, height);
        } catch (const std::invalid_argument& error) {
            throw std::runtime_error(scene_path + ": the scene's camera cannot be used: " + camera_problem(error)
                + "; choose one with --camera");
        }
        return *scene.camera;
    }
    glm::vec3 lo, hi;
    soup_bounds(scene.soup, &lo, &hi);
    try {
        return Camera::framing(lo, hi, width, height).view();
    } catch (const std::invalid_argument& error) {
        throw std::runtime_error(
            scene_path + ": no camera can frame the scene: " + camera_problem(error) + "; choose one with --camera");
    }
}

double render_work(int width, int height, RenderMode mode, int tree_depth, int pixel_block)
{
    const int block = std::max(1, pixel_block);
    const double rays_per_pixel = mode == RenderMode::Shaded ? 2.0 : 1.0; // a shadow ray per hit
    const double primary = std::ceil(double(width) / block) * std::ceil(double(height) / block);
    return primary * rays_per_pixel * (std::max(0, tree_depth) + 1.0) * ray_level_units;
}

namespace {

// A picture as run_bvh keeps it: heatmaps with their legend strip below.
double picture_bytes(int width, int height)
{
    return image_bytes(width, height + heatmap_legend_height(width));
}

int render_threads(int threads)
{
    return threads > 0 ? threads : cglib::thread_count();
}

} // namespace

void check_render(int width, int height, RenderMode mode, int tree_depth, int pixel_block, int threads)
{
    const std::string what
        = format("rendering %s at %dx%d (tree depth %d)", render_mode_name(mode), width, height, tree_depth);
    check_work(what, render_work(width, height, mode, tree_depth, pixel_block), render_threads(threads));
    check_memory(what, 2.0 * picture_bytes(width, height)); // the frame and the picture made from it
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void report_statistics(const BvhStatistics& s, Report& report)
{
    report.line(format("  %d triangles, %d nodes, %d leaves, depth %d, SAH cost %.2f, %.1f bytes per triangle",
        s.triangles, s.nodes, s.leaves, s.depth, s.sah_cost, s.bytes_per_triangle));
    std::string sizes = "  leaf sizes:";
    for (size_t n = 0; n < s.leaf_size_histogram.size(); ++n)
        if (s.leaf_size_histogram[n] > 0)
            sizes += format(" %zu:%d", n, s.leaf_size_histogram[n]);
    report.line(sizes);
}

} // namespace

std::vector<Output> run_bvh(const BvhOptions& options, std::optional<RenderMode> only_mode, Report& report)
{
    check_bvh_options(options);
    const std::string path = bvh_scene_file(options);
    const int width = options.width > 0 ? options.width : batch_width;
    const int height = options.height > 0 ? options.height : batch_height;
    const int threads = render_threads(options.threads);
    // An inspection renders one mode, Shaded unless another is chosen.
    std::vector<RenderMode> modes;
    for (RenderMode mode : all_render_modes)
        if (options.inspect ? mode == only_mode.value_or(RenderMode::Shaded) : !only_mode || *only_mode == mode)
            modes.push_back(mode);

    auto start = std::chrono::steady_clock::now();
    SceneFile scene = load_bvh_scene(path);
    report.line(format("BVH: %s: %zu triangles, %zu materials, loaded in %.2f s", path.c_str(),
        scene.soup.num_triangles(), scene.soup.materials.size(), seconds_since(start)));
    for (const std::string& warning : scene.warnings)
        report.line("  warning: " + warning);

    const Camera camera(choose_camera(options.camera, scene, path, width, height), width, height);
    const auto soup = std::make_shared<const TriangleSoup>(std::move(scene.soup));

    start = std::chrono::steady_clock::now();
    std::shared_ptr<const BVH> bvh;
    try {
        bvh = build_bvh(soup, options.config);
    } catch (const std::exception& error) { // also a broken build_bvh's std::logic_error
        throw std::runtime_error(path + ": cannot build a BVH: " + error.what());
    }

    const BvhConfig& config = options.config;
    report.line(format("  built (%s, leaf size %d, %s, %s traversal) in %.2f s", config.builder.c_str(),
        config.max_triangles_in_leaf, intersector_name(config.intersector), config.traversal.c_str(),
        seconds_since(start)));
    const BvhStatistics statistics = bvh_statistics(*bvh);
    report_statistics(statistics, report);

    double work = 0.0;
    for (RenderMode mode : modes)
        work += render_work(width, height, mode, statistics.depth);
    const std::string what = format("%s: rendering %zu mode(s) at %dx%d", path.c_str(), modes.size(), width, height);
    check_work(what + format(" (tree depth %d)", statistics.depth), work, threads);
    // Every picture is kept for writing, and one frame is rendered at a time.
    check_memory(what, (static_cast<double>(modes.size()) + 1.0) * picture_bytes(width, height));
    if (estimated_seconds(work, threads) >= 1.0)
        report.line("  rendering: " + describe_estimate(work, threads));
    if (options.inspect)
        return run_inspection(*bvh, options, camera, modes.front(), path, report);

    std::vector<Output> outputs;
    double measured = 0.0; // work units of the renders so far, counted as they ran
    for (RenderMode mode : modes) {
        throw_if_interrupted();
        RenderSettings settings;
        settings.mode = mode;
        settings.threads = options.threads;
        settings.exposure = options.exposure;
        const Renderer renderer(*bvh, bvh_queries(config), settings);
        Frame frame;
        RenderControl control;
        control.max_tests = tests_within(max_work() - measured);
        const std::string name = render_mode_name(mode);
        control.on_tile_done = [&](const Tile&) {
            if (interrupted())
                control.stop = true;
            report.progress(name, control.progress);
        };
        const RenderStatistics rendered = renderer.render(camera, frame, &control);
        report.step_done(name, control.progress);
        measured += static_cast<double>(rendered.tests) * test_units;
        if (rendered.over_test_limit)
            throw over_limit_while_running(what, measured,
                (static_cast<double>(outputs.size()) + rendered.fraction_done) / static_cast<double>(modes.size()),
                "of its pixels", threads);
        if (!rendered.completed)
            throw Interrupted(); // the only other reason to stop
        report.line(format("  %-24s %dx%d, %d thread(s), %.3f s, %.2f Mrays/s", name.c_str(), camera.width(),
            camera.height(), rendered.threads, rendered.seconds, rendered.mrays_per_second()));
        outputs.push_back(
            { std::string("bvh_") + render_mode_file_name(mode) + ".png", renderer.display_image(frame) });
    }
    return outputs;
}

} // namespace cglib::jobs
