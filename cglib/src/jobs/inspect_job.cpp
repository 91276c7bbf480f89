// The ray inspector as a job (see jobs/inspect_job.h).
#include <cglib/jobs/inspect_job.h>

#include <cglib/core/parallel.h>
#include <cglib/jobs/interrupt.h>
#include <cglib/jobs/methods.h>
#include <cglib/rt/bvh_overlay.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace cglib::jobs {

void check_inspect_pixel(glm::ivec2 pixel, int width, int height)
{
    if (pixel.x < 0 || pixel.y < 0 || pixel.x >= width || pixel.y >= height)
        throw std::invalid_argument(
            format("--inspect: pixel (%d, %d) is outside the %dx%d picture", pixel.x, pixel.y, width, height));
}

Ray pixel_ray(const Camera& camera, glm::ivec2 pixel)
{
    // As Renderer::render_tile casts it with a pixel block of 1.
    return camera.ray(static_cast<float>(pixel.x) + 0.5f, static_cast<float>(pixel.y) + 0.5f);
}

BvhTrace trace_query(const BVH& bvh, const BvhTopology& topology, const BvhConfig& config, const Ray& ray)
{
    check_bvh_config(config);
    const BvhTraversalMethod& traversal = bvh_traversal_method(config.traversal);
    const RecordedQuery query = [&](TraversalRecorder& recorder, Intersection* isect) {
        return traversal.recorded(bvh, ray, isect, recorder);
    };
    return trace_ray(bvh, topology, ray, query);
}

double query_microseconds(const BVH& bvh, const BvhConfig& config, const Ray& ray, int repeats)
{
    using Clock = std::chrono::steady_clock;
    const BvhQueries queries = bvh_queries(config);
    double least = std::numeric_limits<double>::infinity(), overhead = least;
    try {
        for (int i = 0; i < std::max(1, repeats); ++i) {
            Intersection isect;
            const auto start = Clock::now();
            queries.nearest(bvh, ray, &isect);
            const auto stop = Clock::now();
            const auto again = Clock::now();
            least = std::min(least, std::chrono::duration<double, std::micro>(stop - start).count());
            overhead = std::min(overhead, std::chrono::duration<double, std::micro>(again - stop).count());
        }
    } catch (const std::exception&) {
        return -1.0;
    }
    // As the view does, without the clock's own time.
    return std::max(0.0, least - overhead);
}

int counting_stride(int width, int height, int max_rays)
{
    int stride = 1;
    while (static_cast<double>(width / stride + 1) * (height / stride + 1) > max_rays)
        ++stride;
    return stride;
}

NodeCounts frame_node_counts(const BVH& bvh, const BvhConfig& config, const Camera& camera, int stride, int threads,
    const std::atomic<bool>* cancel, ProgressReporter* progress)
{
    check_bvh_config(config);
    if (stride < 1)
        throw std::invalid_argument("frame_node_counts: the stride must be >= 1");
    const int rows = (camera.height() + stride - 1) / stride;
    const int workers = std::max(1, std::min(threads > 0 ? threads : cglib::thread_count(), rows));
    if (progress)
        progress->reset(rows);
    // One recorder per worker; worker w takes rows w, w + workers, ... so that the costly
    // parts of the picture are shared out.
    std::vector<TraversalRecorder> recorders;
    recorders.reserve(static_cast<std::size_t>(workers));
    for (int w = 0; w < workers; ++w)
        recorders.emplace_back(bvh, TraversalRecorder::Mode::NodeCounts);
    const BvhTraversalMethod& traversal = bvh_traversal_method(config.traversal);
    parallel_for(0, workers, workers, 1, [&](int worker) {
        TraversalRecorder& recorder = recorders[static_cast<std::size_t>(worker)];
        const RecorderScope scope(recorder);
        for (int row = worker; row < rows; row += workers) {
            if (cancel && cancel->load(std::memory_order_relaxed))
                return;
            const int y = row * stride;
            for (int x = 0; x < camera.width(); x += stride) {
                const Ray ray = pixel_ray(camera, { x, y });
                Intersection isect;
                traversal.recorded(bvh, ray, &isect, recorder);
                recorder.finish_ray();
            }
            if (progress)
                progress->add(1);
        }
    });
    NodeCounts total;
    total.box_tests.assign(bvh.nodes.size(), 0);
    total.triangle_tests.assign(bvh.nodes.size(), 0);
    for (const TraversalRecorder& recorder : recorders)
        total.add(recorder.counts());
    return total;
}

std::string inspection_text(const BvhTrace& trace, const BVH& bvh, const std::vector<std::string>& header)
{
    std::string text;
    for (const std::string& line : header)
        text += line + "\n";
    for (const std::string& line : describe_trace(trace))
        text += line + "\n";
    text += format("%zu steps:\n", trace.steps.size());
    for (std::size_t i = 0; i < trace.steps.size(); ++i) {
        const TraceStep& step = trace.steps[i];
        // Indented by depth, so that the list reads as the tree it walks.
        const std::string indent(static_cast<std::size_t>(std::min(step.depth, 40)) * 2, ' ');
        text += format("%5zu  ", i + 1) + indent + describe_step(step, bvh) + "\n";
    }
    return text;
}

std::string inspection_name(glm::ivec2 pixel)
{
    return format("inspect_%d_%d", pixel.x, pixel.y);
}

namespace {

std::string vec(const glm::vec3& v)
{
    return format("(%.6g, %.6g, %.6g)", double(v.x), double(v.y), double(v.z));
}

} // namespace

std::vector<Output> run_inspection(const BVH& bvh, const BvhOptions& options, const Camera& camera, RenderMode mode,
    const std::string& scene, Report& report)
{
    if (!options.inspect)
        throw std::invalid_argument("run_inspection: no pixel to inspect");
    const glm::ivec2 pixel = *options.inspect;
    check_inspect_pixel(pixel, camera.width(), camera.height());
    const BvhConfig& config = options.config;
    const BvhTopology topology(bvh);
    const Ray ray = pixel_ray(camera, pixel);
    const BvhTrace trace = trace_query(bvh, topology, config, ray);
    if (!trace.error.empty())
        throw std::runtime_error("--inspect: the traversal failed: " + trace.error);

    RenderSettings settings;
    settings.mode = mode;
    settings.threads = options.threads;
    settings.exposure = options.exposure;
    const Renderer renderer(bvh, bvh_queries(config), settings);
    Frame frame;
    RenderControl control;
    control.max_tests = tests_within(max_work());
    control.on_tile_done = [&control](const Tile&) {
        if (interrupted())
            control.stop = true;
    };
    RenderStatistics rendered;
    try {
        rendered = renderer.render(camera, frame, &control);
    } catch (const std::exception& error) {
        throw std::runtime_error(std::string("--inspect: the render failed: ") + error.what());
    }
    if (rendered.over_test_limit)
        throw over_limit_while_running(
            format("%s: rendering %s at %dx%d", scene.c_str(), render_mode_name(mode), camera.width(), camera.height()),
            static_cast<double>(rendered.tests) * test_units, rendered.fraction_done, "of its pixels",
            rendered.threads);
    if (!rendered.completed)
        throw Interrupted(); // the only other reason to stop
    Image picture = renderer.display_image(frame);
    Overlay overlay(camera.width(), camera.height());
    draw_trace(overlay, camera, bvh, trace, static_cast<int>(trace.steps.size()) - 1);
    composite(overlay, picture);

    const std::vector<std::string> header = {
        format("pixel (%d, %d) of the %dx%d %s render of %s", pixel.x, pixel.y, camera.width(), camera.height(),
            render_mode_name(mode), scene.c_str()),
        format("BVH: %zu triangles, %zu nodes; %s builder, leaf size %d, %s triangle test, %s traversal",
            bvh.triangle_indices.size(), bvh.nodes.size(), config.builder.c_str(), config.max_triangles_in_leaf,
            intersector_name(config.intersector), config.traversal.c_str()),
        "camera: eye " + vec(camera.eye()) + ", target " + vec(camera.target()) + ", up " + vec(camera.up())
            + format(", vertical field of view %g degrees", double(camera.vertical_fov_degrees())),
        "ray: origin " + vec(ray.origin) + ", direction " + vec(ray.direction),
        format("query time: %.3f us (the least of 32 runs, unrecorded)", query_microseconds(bvh, config, ray)),
    };
    const std::string name = inspection_name(pixel);
    report.line(format("  inspected pixel (%d, %d): %zu steps, %d nodes entered, %d box tests, %d triangle tests",
        pixel.x, pixel.y, trace.steps.size(), trace.counts.nodes_entered, trace.counts.box_tests,
        trace.counts.triangle_tests));
    std::vector<Output> outputs;
    outputs.emplace_back(name + ".png", std::move(picture));
    outputs.push_back(Output::text_file(name + ".txt", inspection_text(trace, bvh, header)));
    return outputs;
}

} // namespace cglib::jobs
