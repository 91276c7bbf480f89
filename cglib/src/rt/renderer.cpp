#include <cglib/rt/renderer.h>

#include <cglib/core/heatmap.h>
#include <cglib/core/parallel.h>
#include <cglib/rt/test_counts.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cglib {

// =========================================================================================
// Modes
// =========================================================================================

const char* render_mode_name(RenderMode mode)
{
    switch (mode) {
    case RenderMode::Shaded:
        return "Shaded";
    case RenderMode::Normals:
        return "Normals";
    case RenderMode::BvhIntersectionTime:
        return "BVH Intersection Time";
    case RenderMode::AabbIntersectionCount:
        return "AABB Intersection Count";
    }
    return "unknown";
}

const char* render_mode_file_name(RenderMode mode)
{
    switch (mode) {
    case RenderMode::Shaded:
        return "shaded";
    case RenderMode::Normals:
        return "normals";
    case RenderMode::BvhIntersectionTime:
        return "intersection_time";
    case RenderMode::AabbIntersectionCount:
        return "aabb_intersection_count";
    }
    return "unknown";
}

std::optional<RenderMode> parse_render_mode(const std::string& name)
{
    auto lower = [](std::string text) {
        std::transform(
            text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return text;
    };
    for (RenderMode mode : all_render_modes)
        if (name == render_mode_file_name(mode) || lower(name) == lower(render_mode_name(mode)))
            return mode;
    return std::nullopt;
}

bool is_heatmap(RenderMode mode)
{
    return mode == RenderMode::BvhIntersectionTime || mode == RenderMode::AabbIntersectionCount;
}

// =========================================================================================
// Settings and tiles
// =========================================================================================

void check_render_settings(const RenderSettings& settings)
{
    auto fail = [](const std::string& problem) { throw std::invalid_argument("render settings: " + problem); };
    if (settings.threads < 0)
        fail("threads must be >= 0, got " + std::to_string(settings.threads));
    if (settings.tile_size < 1)
        fail("tile size must be >= 1, got " + std::to_string(settings.tile_size));
    if (settings.pixel_block < 1)
        fail("pixel block must be >= 1, got " + std::to_string(settings.pixel_block));
    const glm::vec3& l = settings.light_direction;
    const float length = glm::length(l);
    if (!(std::isfinite(length) && length > 0.0f))
        fail("light direction must be finite and not zero");
    if (!(settings.ambient >= 0.0f && settings.ambient <= 1.0f))
        fail("ambient must be in [0, 1], got " + std::to_string(settings.ambient));
    if (!(std::isfinite(settings.exposure) && settings.exposure > 0.0f))
        fail("exposure must be finite and > 0, got " + std::to_string(settings.exposure));
}

std::vector<Tile> make_tiles(int width, int height, int tile_size)
{
    if (width < 0 || height < 0 || tile_size < 1)
        throw std::invalid_argument("make_tiles: bad size " + std::to_string(width) + "x" + std::to_string(height)
            + " or tile size " + std::to_string(tile_size));
    std::vector<Tile> tiles;
    for (int y = 0; y < height; y += tile_size)
        for (int x = 0; x < width; x += tile_size)
            tiles.push_back({ x, y, std::min(width, x + tile_size), std::min(height, y + tile_size) });
    return tiles;
}

// =========================================================================================
// AABB Intersection Count
// =========================================================================================

namespace {

bool box_contains(const AABB& outer, const AABB& inner)
{
    return inner.empty()
        || (glm::all(glm::lessThanEqual(outer.min, inner.min)) && glm::all(glm::lessThanEqual(inner.max, outer.max)));
}

// True if every child's box lies inside its parent's, as a correct build makes them.
bool boxes_nest(const BVH& bvh)
{
    for (const BVH::Node& node : bvh.nodes)
        if (node.left >= 0
            && !(box_contains(node.aabb, bvh.nodes[static_cast<size_t>(node.left)].aabb)
                && box_contains(node.aabb, bvh.nodes[static_cast<size_t>(node.right)].aabb)))
            return false;
    return true;
}

// The number of node boxes the ray intersects, counted down the tree: when boxes nest, a ray
// that misses a box misses every box inside it, also in float, because each slab distance
// is a monotone function of the plane's coordinate (so a child's entry is never before, and
// its exit never after, the parent's). The result equals count_aabb_intersections,
// which tests every node, at a cost of the boxes near the ray instead of all of them
// (a 262k-triangle scene has 65k nodes).
int count_box_hits_in_tree(const BVH& bvh, const Ray& ray)
{
    if (bvh.nodes.empty())
        return 0;
    const RaySlabs slabs(ray);
    int stack[2 * BVH::max_depth + 2];
    int size = 0, count = 0;
    std::uint64_t tests = 0;
    stack[size++] = 0;
    while (size > 0) {
        const BVH::Node& node = bvh.nodes[static_cast<size_t>(stack[--size])];
        float t_entry = 0.0f;
        ++tests;
        if (!node.aabb.intersect_uncounted(slabs, ray.tmin, ray.tmax, &t_entry))
            continue;
        ++count;
        if (node.left >= 0) {
            stack[size++] = node.left;
            stack[size++] = node.right;
        }
    }
    thread_test_counts.box_tests += tests;
    return count;
}

} // namespace

int count_aabb_intersections(const BVH& bvh, const Ray& ray)
{
    const RaySlabs slabs(ray);
    int count = 0;
    float t_entry = 0.0f;
    for (const BVH::Node& node : bvh.nodes)
        count += node.aabb.intersect_uncounted(slabs, ray.tmin, ray.tmax, &t_entry) ? 1 : 0;
    thread_test_counts.box_tests += bvh.nodes.size();
    return count;
}

// =========================================================================================
// Rendering
// =========================================================================================

Renderer::Renderer(const BVH& bvh, const BvhQueries& queries, const RenderSettings& settings)
    : m_bvh(bvh)
    , m_queries(queries)
    , m_settings(settings)
{
    check_render_settings(settings);
    if (!queries.nearest)
        throw std::invalid_argument("Renderer: no nearest-hit query");
    m_light = glm::normalize(settings.light_direction);
    // A student's build may break the nesting; then only testing every node gives the
    // sheet's count (and shows the broken boxes).
    m_count_in_tree = settings.mode == RenderMode::AabbIntersectionCount && boxes_nest(bvh);
}

glm::vec3 Renderer::trace(const Ray& ray, std::int64_t* rays) const
{
    ++*rays;
    Intersection isect;
    if (!m_queries.nearest(m_bvh, ray, &isect))
        return m_settings.background;
    const SurfacePoint surface = surface_point(m_bvh.soup(), ray, isect);
    if (m_settings.mode == RenderMode::Normals)
        return normal_color(surface);
    Ray shadow;
    bool lit = false;
    if (shadow_ray(surface, m_light, &shadow)) {
        ++*rays;
        lit = !occluded(shadow);
    }
    return shade_diffuse(surface, m_light, m_settings.ambient, lit);
}

bool Renderer::occluded(const Ray& ray) const
{
    if (m_queries.any)
        return m_queries.any(m_bvh, ray);
    Intersection isect;
    return m_queries.nearest(m_bvh, ray, &isect);
}

namespace {

// The time two back-to-back clock reads take at least, in microseconds: the part of every
// measured query time that is the clock's own (about 0.02 us natively, 0.1 us in some
// virtual machines), subtracted so that the heatmap shows the query alone.
double clock_overhead_microseconds()
{
    double least = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 64; ++i) {
        const auto a = std::chrono::steady_clock::now();
        const auto b = std::chrono::steady_clock::now();
        least = std::min(least, std::chrono::duration<double, std::micro>(b - a).count());
    }
    return least;
}

} // namespace

namespace {

// The order in which a render takes its tiles: rows of tiles in bit-reversed order (0, 8, 4,
// 12, 2, ... of 16), each row from the left, so that the tiles done at any moment are
// spread over the whole picture: a render stopped over its test budget then knows what the
// whole would have needed, and one that is watched fills in everywhere at once.
std::vector<int> spread_order(const std::vector<Tile>& tiles)
{
    std::vector<int> row_starts; // index of each row's first tile
    for (int i = 0; i < static_cast<int>(tiles.size()); ++i)
        if (i == 0 || tiles[static_cast<size_t>(i)].y0 != tiles[static_cast<size_t>(i) - 1].y0)
            row_starts.push_back(i);
    const int rows = static_cast<int>(row_starts.size());
    int bits = 0;
    while ((1 << bits) < rows)
        ++bits;
    std::vector<int> order;
    order.reserve(tiles.size());
    for (int i = 0; i < (1 << bits); ++i) {
        int row = 0;
        for (int b = 0; b < bits; ++b)
            row |= ((i >> b) & 1) << (bits - 1 - b);
        if (row >= rows)
            continue;
        const int end = row + 1 < rows ? row_starts[static_cast<size_t>(row) + 1] : static_cast<int>(tiles.size());
        for (int t = row_starts[static_cast<size_t>(row)]; t < end; ++t)
            order.push_back(t);
    }
    return order;
}

} // namespace

// The tests a render's threads have made together, and its bound (0: none).
struct Renderer::TestBudget {
    std::atomic<std::uint64_t> made { 0 };
    std::uint64_t max = 0;

    // Adds what this thread made since `*counted` (its count then); false once over the bound.
    bool add(std::uint64_t* counted)
    {
        const std::uint64_t now = thread_test_counts.total();
        const std::uint64_t total = made.fetch_add(now - *counted, std::memory_order_relaxed) + (now - *counted);
        *counted = now;
        return max == 0 || total <= max;
    }
};

// Renders `tile`; false if it stopped early, over the test budget.
bool Renderer::render_tile(const Camera& camera, const Tile& tile, Frame& frame, double clock_overhead,
    TestBudget& budget, std::int64_t* rays) const
{
    std::uint64_t counted = thread_test_counts.total();
    const int block = m_settings.pixel_block;
    // Blocks are aligned to the image, not the tile, so a coarse render looks the same
    // whatever the tile size; a block that straddles tiles is filled by each tile in part.
    const int bx0 = tile.x0 / block * block, by0 = tile.y0 / block * block;
    for (int by = by0; by < tile.y1; by += block)
        for (int bx = bx0; bx < tile.x1; bx += block) {
            const Ray ray = camera.ray(static_cast<float>(bx) + 0.5f, static_cast<float>(by) + 0.5f);
            glm::vec4 color(0.0f);
            float heat = 0.0f;
            switch (m_settings.mode) {
            case RenderMode::Shaded:
            case RenderMode::Normals:
                color = glm::vec4(trace(ray, rays), 1.0f);
                break;
            case RenderMode::BvhIntersectionTime: {
                Intersection isect;
                const auto start = std::chrono::steady_clock::now();
                m_queries.nearest(m_bvh, ray, &isect);
                const auto stop = std::chrono::steady_clock::now();
                heat = static_cast<float>(
                    std::max(0.0, std::chrono::duration<double, std::micro>(stop - start).count() - clock_overhead));
                ++*rays;
                break;
            }
            case RenderMode::AabbIntersectionCount:
                heat = static_cast<float>(
                    m_count_in_tree ? count_box_hits_in_tree(m_bvh, ray) : count_aabb_intersections(m_bvh, ray));
                ++*rays;
                break;
            }
            for (int y = std::max(by, tile.y0); y < std::min(by + block, tile.y1); ++y)
                for (int x = std::max(bx, tile.x0); x < std::min(bx + block, tile.x1); ++x) {
                    if (is_heatmap(m_settings.mode))
                        frame.heat[static_cast<size_t>(y) * static_cast<size_t>(frame.width) + static_cast<size_t>(x)]
                            = heat;
                    else
                        frame.color.pixel(x, y) = color;
                }
            if (thread_test_counts.total() - counted >= test_count_step && !budget.add(&counted))
                return false;
        }
    return budget.add(&counted);
}

RenderStatistics Renderer::render(const Camera& camera, Frame& frame, RenderControl* control) const
{
    const auto start = std::chrono::steady_clock::now();
    const int width = camera.width(), height = camera.height();
    const bool heatmap = is_heatmap(m_settings.mode);
    const bool fits = frame.width == width && frame.height == height
        && (heatmap ? frame.heat.size() == static_cast<size_t>(width) * static_cast<size_t>(height)
                    : frame.color.width() == width && frame.color.height() == height);
    if (!fits) {
        frame.width = width;
        frame.height = height;
        frame.color = heatmap ? Image() : Image(width, height);
        frame.heat.assign(heatmap ? static_cast<size_t>(width) * static_cast<size_t>(height) : 0, 0.0f);
    }

    const std::vector<Tile> tiles = make_tiles(width, height, m_settings.tile_size);
    const std::vector<int> order = spread_order(tiles);
    const double clock_overhead
        = m_settings.mode == RenderMode::BvhIntersectionTime ? clock_overhead_microseconds() : 0.0;
    if (control)
        control->progress.reset(static_cast<std::int64_t>(tiles.size()));
    // One tile at a time: tiles are coarse already, and a stop request is then seen
    // within one tile's time. Threads 0 means cglib::thread_count(), as for parallel_for.
    std::atomic<std::int64_t> rays { 0 };
    std::atomic<std::int64_t> tiles_done { 0 };
    std::atomic<bool> stopped { false }, over_test_limit { false };
    TestBudget budget;
    budget.max = control ? control->max_tests : 0;
    const int ran = parallel_for(0, static_cast<int>(tiles.size()), m_settings.threads, 1, [&](int index) {
        if (stopped.load(std::memory_order_relaxed))
            return;
        if (control && control->stop.load(std::memory_order_relaxed)) {
            stopped.store(true, std::memory_order_relaxed);
            return;
        }
        const Tile& tile = tiles[static_cast<size_t>(order[static_cast<size_t>(index)])];
        std::int64_t tile_rays = 0;
        const bool within_budget = render_tile(camera, tile, frame, clock_overhead, budget, &tile_rays);
        rays.fetch_add(tile_rays, std::memory_order_relaxed);
        if (!within_budget) {
            over_test_limit.store(true, std::memory_order_relaxed);
            stopped.store(true, std::memory_order_relaxed);
            return;
        }
        tiles_done.fetch_add(1, std::memory_order_relaxed);
        if (control) {
            control->progress.add(1);
            if (control->on_tile_done)
                control->on_tile_done(tile);
        }
    });

    RenderStatistics statistics;
    statistics.completed = !stopped.load();
    statistics.over_test_limit = over_test_limit.load();
    statistics.rays = rays.load();
    statistics.tests = budget.made.load();
    statistics.fraction_done
        = tiles.empty() ? 1.0 : static_cast<double>(tiles_done.load()) / static_cast<double>(tiles.size());
    statistics.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    statistics.threads = ran;
    return statistics;
}

Image Renderer::display_image(const Frame& frame) const
{
    if (!is_heatmap(m_settings.mode))
        return frame.color;
    HeatmapLegend legend;
    double top = 0.0;
    if (m_settings.mode == RenderMode::BvhIntersectionTime) {
        legend.title = "BVH INTERSECTION TIME PER RAY [us]";
        top = value_quantile(frame.heat, 0.99);
    } else {
        legend.title = "AABB INTERSECTIONS PER RAY";
        legend.integer_ticks = true;
        for (float count : frame.heat)
            top = std::max(top, static_cast<double>(count));
    }
    legend.max_value = top / m_settings.exposure;
    if (!(legend.max_value > 0.0) || !std::isfinite(legend.max_value))
        legend.max_value = 1.0; // an empty view: every pixel 0
    return heatmap_image(frame.heat, frame.width, frame.height, legend);
}

} // namespace cglib
