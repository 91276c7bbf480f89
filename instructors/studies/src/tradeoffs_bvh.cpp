// The BVH and thread studies of cg --tradeoffs (see jobs/tradeoffs_job.h): the sheet's
// median split against the SAH builder with leaf sizes 1 to 16 on the hall, Moller-Trumbore
// against watertight, and the renderer's speed-up with threads.
#include <cglib/jobs/bvh_job.h>
#include <cglib/studies/tradeoffs_job.h>

#include "tradeoffs_mesh.h"
#include "tradeoffs_support.h"

#include <cglib/rt/bvh_statistics.h>
#include <cglib/rt/renderer.h>
#include <cglib/rt/triangle_intersection.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace cglib::jobs {
namespace {

using namespace tradeoffs;

// The traversal every tree is measured with: the framework's iterative one, the same code
// for every tree.
std::string measured_traversal()
{
    return "iterative";
}

// Rays uniformly from inside the scene's box in directions uniform on the sphere: no two
// rays share a path, the opposite of a camera's.
std::vector<Ray> incoherent_rays(const TriangleSoup& soup, int count)
{
    glm::vec3 lo, hi;
    soup_bounds(soup, &lo, &hi);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    std::vector<Ray> rays(static_cast<size_t>(count));
    for (Ray& ray : rays) {
        for (int a = 0; a < 3; ++a)
            ray.origin[a] = lo[a] + (hi[a] - lo[a]) * unit(random);
        do {
            for (int a = 0; a < 3; ++a)
                ray.direction[a] = normal(random);
        } while (glm::length(ray.direction) < 1e-3f);
        ray.direction = glm::normalize(ray.direction);
    }
    return rays;
}

std::vector<Ray> primary_rays(const Camera& camera)
{
    std::vector<Ray> rays;
    for (int y = 0; y < camera.height(); ++y)
        for (int x = 0; x < camera.width(); ++x)
            rays.push_back(camera.ray(float(x) + 0.5f, float(y) + 0.5f));
    return rays;
}

// Nearest hits of every ray, for timing; returns the hits so the work is not optimised away.
int cast(const BVH& bvh, const BvhQueries& queries, const std::vector<Ray>& rays)
{
    int hits = 0;
    for (const Ray& ray : rays) {
        Intersection isect;
        hits += queries.nearest(bvh, ray, &isect) ? 1 : 0;
    }
    return hits;
}

// Where timed loops of inline functions leave their result.
volatile int hit_sink = 0;

// Million rays per second of a timing of `rays` rays: median, and the spread's ends (the
// slowest run gives the smallest rate).
void add_mrays(std::vector<Cell>& row, const Timing& t, size_t rays)
{
    const double r = double(rays) * 1e-6;
    row.insert(row.end(), { r / t.median, r / t.max, r / t.min });
}

std::vector<std::string> mrays_columns(const std::string& name)
{
    return { name, name + "_min", name + "_max" };
}

struct Hall {
    std::shared_ptr<const TriangleSoup> soup;
    Camera camera { glm::vec3(0.0f, 0.0f, 1.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f), 45.0f, 1, 1 };
    std::vector<Ray> primary, incoherent;
};

Study builder_study(const Hall& hall, const TradeoffOptions& options, std::shared_ptr<const BVH>* median_tree,
    std::shared_ptr<const BVH>* fastest_tree, std::string* fastest_name)
{
    Study study;
    study.task = "BVH";
    Table& t = study.table;
    t.name = "bvh_builders";
    t.title = format("BVH builders on the hall (%zu triangles): build time, Mrays/s on one thread (%s traversal), "
                     "SAH cost, memory",
        hall.soup->num_triangles(), measured_traversal().c_str());
    t.columns = { "builder", "leaf_size" };
    for (const auto& c : ms_columns("build_ms"))
        t.columns.push_back(c);
    for (const auto& c : mrays_columns("primary_mrays"))
        t.columns.push_back(c);
    for (const auto& c : mrays_columns("incoherent_mrays"))
        t.columns.push_back(c);
    t.columns.insert(t.columns.end(), { "sah_cost", "bytes_per_triangle", "nodes", "depth" });

    std::vector<BvhConfig> configs;
    BvhConfig median;
    median.traversal = measured_traversal();
    configs.push_back(median);
    for (int leaf : options.quick ? std::vector<int> { 1, 4, 16 } : std::vector<int> { 1, 2, 4, 6, 8, 12, 16 }) {
        BvhConfig sah = median;
        sah.builder = "sah";
        sah.max_triangles_in_leaf = leaf;
        configs.push_back(sah);
    }
    double best_rate = 0.0;
    for (const BvhConfig& config : configs) {
        std::shared_ptr<const BVH> bvh;
        // A build of the whole hall warms nothing a second one would reuse: no warm-up run.
        std::vector<double> seconds;
        for (int i = 0; i < repeats(options); ++i) {
            const auto start = std::chrono::steady_clock::now();
            bvh = build_bvh(hall.soup, config);
            seconds.push_back(seconds_since(start));
        }
        const BvhQueries queries = bvh_queries(config);
        const BvhStatistics s = bvh_statistics(*bvh);
        std::vector<Cell> row = { std::string(config.builder), double(config.max_triangles_in_leaf) };
        add_ms(row, summarise(seconds));
        const Timing primary = time_runs(repeats(options), [&] { cast(*bvh, queries, hall.primary); });
        const Timing incoherent = time_runs(repeats(options), [&] { cast(*bvh, queries, hall.incoherent); });
        add_mrays(row, primary, hall.primary.size());
        add_mrays(row, incoherent, hall.incoherent.size());
        row.insert(row.end(), { s.sah_cost, s.bytes_per_triangle, double(s.nodes), double(s.depth) });
        t.add(std::move(row));
        if (config.builder == "median")
            *median_tree = bvh;
        const double rate = double(hall.incoherent.size()) / incoherent.median;
        if (rate > best_rate) {
            best_rate = rate;
            *fastest_tree = bvh;
            *fastest_name = format("%s tree, leaf size %d", config.builder.c_str(), config.max_triangles_in_leaf);
        }
    }

    const size_t c_leaf = t.column("leaf_size"), c_build = t.column("build_ms"), c_primary = t.column("primary_mrays"),
                 c_incoherent = t.column("incoherent_mrays"), c_cost = t.column("sah_cost"),
                 c_bytes = t.column("bytes_per_triangle");
    const auto& m = t.rows.front();
    study.findings.push_back(format("The sheet's median split: built in %.0f ms, %.2f Mrays/s primary, %.2f Mrays/s "
                                    "incoherent, SAH cost %.1f, %.0f bytes per triangle.",
        number(m[c_build]), number(m[c_primary]), number(m[c_incoherent]), number(m[c_cost]), number(m[c_bytes])));
    if (t.rows.size() == 1) {
        study.recommendation = "Builder: the sheet's median split, the only builder of the students' package.";
        return study;
    }
    const std::vector<Cell>* best = &t.rows[1];
    for (size_t i = 1; i < t.rows.size(); ++i) {
        const auto& r = t.rows[i];
        study.findings.push_back(format("SAH, leaf size %g: built in %.0f ms, %.2f / %.2f Mrays/s (primary / "
                                        "incoherent), SAH cost %.1f, %.0f bytes per triangle.",
            number(r[c_leaf]), number(r[c_build]), number(r[c_primary]), number(r[c_incoherent]), number(r[c_cost]),
            number(r[c_bytes])));
        if (number(r[c_incoherent]) > number((*best)[c_incoherent]))
            best = &r;
    }
    const auto& b = *best;
    study.recommendation = format(
        "Builder: SAH with leaf size %g. It traces %.2fx as many incoherent and %.2fx as many primary rays per second "
        "as the median split (SAH cost %.1f against %.1f) for %.1fx the build time (%.0f ms); smaller leaves cost "
        "memory and build time, larger ones triangle tests. The median split stays the sheet's answer to task 2a.",
        number(b[c_leaf]), number(b[c_incoherent]) / number(m[c_incoherent]),
        number(b[c_primary]) / number(m[c_primary]), number(b[c_cost]), number(m[c_cost]),
        number(b[c_build]) / number(m[c_build]), number(b[c_build]));
    return study;
}

// Rays from inside a closed sphere aimed exactly at its shared edges and vertices: every one
// must hit. Each ray's target is a float point on an edge (or a vertex) of the mesh.
struct EdgeRays {
    std::vector<Ray> edge, vertex;
};

EdgeRays edge_rays(const TriangleSoup& sphere, int count)
{
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_int_distribution<size_t> pick(0, sphere.vertices.size() - 1);
    EdgeRays rays;
    for (int i = 0; i < count; ++i) {
        const size_t corner = pick(random);
        const size_t next = corner - corner % 3 + (corner + 1) % 3;
        const bool at_vertex = i % 5 == 0; // a fifth at vertices
        const float s = at_vertex ? 0.0f : unit(random);
        Ray ray;
        for (int a = 0; a < 3; ++a)
            ray.origin[a] = 0.5f * (unit(random) - 0.5f); // inside, off the centre
        const glm::vec3 target = sphere.vertices[corner] + s * (sphere.vertices[next] - sphere.vertices[corner]);
        ray.direction = target - ray.origin;
        (at_vertex ? rays.vertex : rays.edge).push_back(ray);
    }
    return rays;
}

Study intersector_study(const Hall& hall, const TradeoffOptions& options, const std::shared_ptr<const BVH>& median_tree)
{
    Study study;
    study.task = "BVH";
    Table& t = study.table;
    t.name = "bvh_intersectors";
    t.title = "Moller-Trumbore against watertight: time per test, hall Mrays/s (median tree, one thread), rays through "
              "shared edges and vertices of a closed sphere that miss, relative error of t";
    t.columns = { "intersector" };
    for (const auto& c : ms_columns("ns_per_test"))
        t.columns.push_back(c);
    for (const auto& c : mrays_columns("hall_primary_mrays"))
        t.columns.push_back(c);
    t.columns.insert(t.columns.end(),
        { "edge_rays", "edge_misses", "vertex_rays", "vertex_misses", "t_error_median", "t_error_p99", "t_error_max" });

    const TriangleSoup sphere = tradeoffs::sphere_mesh(options.quick ? 48 : 96, options.quick ? 96 : 192);
    const EdgeRays rays = edge_rays(sphere, options.quick ? 20000 : 200000);
    // The time of one test: every ray of a bundle against every triangle of a patch, a
    // millisecond or more per run, and more runs than elsewhere: short runs are what a
    // busy machine's preemptions spoil.
    std::vector<Ray> bundle(rays.edge.begin(), rays.edge.begin() + 1024);
    const size_t patch = std::min<size_t>(sphere.num_triangles(), options.quick ? 1024 : 4096);

    for (TriangleIntersector intersector : { TriangleIntersector::MollerTrumbore, TriangleIntersector::Watertight }) {
        const bool watertight = intersector == TriangleIntersector::Watertight;
        std::vector<Cell> row = { std::string(intersector_name(intersector)) };
        const Timing tests = time_runs(3 * repeats(options), [&] {
            int hits = 0;
            for (const Ray& ray : bundle) {
                const WatertightRay prepared(ray);
                for (size_t i = 0; i < patch; ++i) {
                    const glm::vec3* v = &sphere.vertices[3 * i];
                    TriangleHit hit;
                    hits += watertight ? intersect_watertight(prepared, v[0], v[1], v[2], 0.0f, 1e30f, &hit)
                                       : intersect_moller_trumbore(ray, v[0], v[1], v[2], 0.0f, 1e30f, &hit);
                }
            }
            hit_sink = hits; // the tests are inline: without a use of their result they could vanish
        });
        const double per_test = 1e9 / double(bundle.size() * patch);
        row.insert(row.end(), { tests.median * per_test, tests.min * per_test, tests.max * per_test });

        // The hall through the same median tree with this intersector.
        BvhConfig config;
        config.intersector = intersector;
        config.traversal = measured_traversal();
        const std::shared_ptr<const BVH> hall_tree
            = median_tree && median_tree->intersector() == intersector ? median_tree : build_bvh(hall.soup, config);
        const BvhQueries queries = bvh_queries(config);
        add_mrays(
            row, time_runs(repeats(options), [&] { cast(*hall_tree, queries, hall.primary); }), hall.primary.size());

        const BVH sphere_tree(std::make_shared<const TriangleSoup>(sphere), bvh_builder(config), intersector);
        std::vector<double> errors;
        auto count_misses = [&](const std::vector<Ray>& set) {
            int misses = 0;
            for (const Ray& ray : set) {
                Intersection isect;
                if (!queries.nearest(sphere_tree, ray, &isect)) {
                    ++misses;
                    continue;
                }
                const glm::vec3* v = &sphere.vertices[3 * size_t(isect.triangle)];
                errors.push_back(relative_t_error(ray, v[0], v[1], v[2], isect.t));
            }
            return misses;
        };
        const int edge_misses = count_misses(rays.edge), vertex_misses = count_misses(rays.vertex);
        const ErrorQuantiles q = quantiles(errors);
        row.insert(row.end(),
            { double(rays.edge.size()), double(edge_misses), double(rays.vertex.size()), double(vertex_misses),
                q.median, q.p99, q.max });
        t.add(std::move(row));
    }
    const auto& mt = t.rows[0];
    const auto& wt = t.rows[1];
    const size_t c_ns = t.column("ns_per_test"), c_hall = t.column("hall_primary_mrays"),
                 c_edge = t.column("edge_misses"), c_vertex = t.column("vertex_misses"), c_rays = t.column("edge_rays"),
                 c_vrays = t.column("vertex_rays"), c_err = t.column("t_error_max"), c_med = t.column("t_error_median");
    study.findings.push_back(format("Moller-Trumbore: %.2f ns per test, %.2f Mrays/s on the hall; %g of %g edge rays "
                                    "and %g of %g vertex rays slip through; t off by %.2g (median) to %.2g.",
        number(mt[c_ns]), number(mt[c_hall]), number(mt[c_edge]), number(mt[c_rays]), number(mt[c_vertex]),
        number(mt[c_vrays]), number(mt[c_med]), number(mt[c_err])));
    study.findings.push_back(format("Watertight: %.2f ns per test, %.2f Mrays/s on the hall; %g edge and %g vertex "
                                    "rays slip through; t off by %.2g (median) to %.2g.",
        number(wt[c_ns]), number(wt[c_hall]), number(wt[c_edge]), number(wt[c_vertex]), number(wt[c_med]),
        number(wt[c_err])));
    // The share of the ray rate that watertight gives up (negative: it was faster).
    const double loss = 1.0 - number(wt[c_hall]) / number(mt[c_hall]);
    const double watertight_misses = number(wt[c_edge]) + number(wt[c_vertex]);
    study.recommendation = format(
        "Intersector: %s. Through the BVH watertight %s %.0f%% of the ray rate (%.2f against %.2f Mrays/s); "
        "Moller-Trumbore lets %g of %g rays aimed at shared edges and vertices slip through (holes in closed meshes, "
        "specks in renders), watertight %g.",
        watertight_misses == 0.0 ? "watertight (the default)" : "none is watertight here",
        loss >= 0.0 ? "gives up" : "gains", std::abs(loss) * 100.0, number(wt[c_hall]), number(mt[c_hall]),
        number(mt[c_edge]) + number(mt[c_vertex]), number(mt[c_rays]) + number(mt[c_vrays]), watertight_misses);
    return study;
}

Study thread_study(const Hall& hall, const TradeoffOptions& options, const std::shared_ptr<const BVH>& tree,
    const std::string& tree_name)
{
    Study study;
    study.task = "Threads";
    Table& t = study.table;
    t.name = "threads";
    const int width = options.quick ? 192 : 512, height = options.quick ? 144 : 384;
    const Camera camera(hall.camera.view(), width, height);
    BvhConfig config;
    config.traversal = measured_traversal();
    const BvhQueries queries = bvh_queries(config);
    t.title = format("Renderer speed-up against threads: the hall, Shaded (primary and shadow rays), %dx%d, %s", width,
        height, tree_name.c_str());
    t.columns = { "threads" };
    for (const auto& c : ms_columns("render_ms"))
        t.columns.push_back(c);
    t.columns.insert(t.columns.end(), { "speedup", "efficiency", "mrays" });

    const int hardware = std::max(1, int(std::thread::hardware_concurrency()));
    std::vector<int> counts;
    for (int n = 1; n <= hardware; n = n < 4 ? n + 1 : n * 2)
        counts.push_back(n);
    if (counts.back() != hardware)
        counts.push_back(hardware);
    counts.push_back(2 * hardware); // more threads than the hardware has
    double one = 0.0;
    for (int n : counts) {
        RenderSettings settings;
        settings.threads = n;
        const Renderer renderer(*tree, queries, settings);
        Frame frame;
        RenderStatistics statistics;
        const Timing time = time_runs(repeats(options), [&] { statistics = renderer.render(camera, frame); });
        if (n == 1)
            one = time.median;
        std::vector<Cell> row = { double(n) };
        add_ms(row, time);
        row.insert(
            row.end(), { one / time.median, one / time.median / n, double(statistics.rays) * 1e-6 / time.median });
        t.add(std::move(row));
    }
    const size_t c_threads = t.column("threads"), c_speedup = t.column("speedup"), c_eff = t.column("efficiency");
    const std::vector<Cell>* at_hardware = nullptr;
    for (const auto& row : t.rows)
        if (number(row[c_threads]) == hardware)
            at_hardware = &row;
    const auto& over = t.rows.back();
    study.findings.push_back(format("%d threads (the hardware's): %.2fx the speed of one (efficiency %.0f%%); %g "
                                    "threads: %.2fx.",
        hardware, number((*at_hardware)[c_speedup]), number((*at_hardware)[c_eff]) * 100.0, number(over[c_threads]),
        number(over[c_speedup])));
    const double at = number((*at_hardware)[c_speedup]);
    if (hardware > 1 && at < 1.1)
        study.recommendation = format("Threads: all hardware threads (the default), though this run cannot show it: "
                                      "%d threads were %.2fx as fast as one, so other work held the cores (see the "
                                      "load average above); the tiles are independent, and an idle machine scales "
                                      "with its cores.",
            hardware, at);
    else if (number(over[c_speedup]) > 1.05 * at)
        study.recommendation = format("Threads: all hardware threads (the default): %.2fx at %d. %g threads measured "
                                      "%.2fx: on a machine shared with other work (see the load average) more "
                                      "threads win a larger share of the cores; on an idle one they only add "
                                      "switching.",
            at, hardware, number(over[c_threads]), number(over[c_speedup]));
    else
        study.recommendation = format("Threads: all hardware threads (the default): %.2fx at %d; more than the "
                                      "hardware has gain nothing (%.2fx at %g).",
            at, hardware, number(over[c_speedup]), number(over[c_threads]));
    return study;
}

} // namespace

std::vector<Study> bvh_tradeoffs(const TradeoffOptions& options, Report& report)
{
    auto start = std::chrono::steady_clock::now();
    const OneThread one_thread; // builds and ray rates on one thread; the thread study sets its own
    const std::string path = bvh_scene_file({});
    SceneFile scene = load_bvh_scene(path);
    Hall hall;
    const int width = options.quick ? 160 : 480, height = options.quick ? 120 : 360;
    hall.camera = Camera(choose_camera(std::nullopt, scene, path, width, height), width, height);
    hall.soup = std::make_shared<const TriangleSoup>(std::move(scene.soup));
    hall.primary = primary_rays(hall.camera);
    hall.incoherent = incoherent_rays(*hall.soup, options.quick ? 20000 : 200000);

    std::shared_ptr<const BVH> median_tree, fastest_tree;
    std::string fastest_name;
    std::vector<Study> studies;
    studies.push_back(builder_study(hall, options, &median_tree, &fastest_tree, &fastest_name));
    studies.push_back(intersector_study(hall, options, median_tree));
    report.line(format("  BVH: %zu tables in %.1f s", studies.size(), seconds_since(start)));
    start = std::chrono::steady_clock::now();
    studies.push_back(thread_study(hall, options, fastest_tree, fastest_name));
    report.line(format("  Threads: 1 table in %.1f s", seconds_since(start)));
    return studies;
}

} // namespace cglib::jobs
