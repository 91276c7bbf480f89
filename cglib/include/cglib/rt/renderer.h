/// \file
/// `Renderer`: ray casts a triangle mesh through its BVH, in tiles on the framework's worker
/// threads, in the visualisation modes of exercise sheet 4. Batch mode (`cg --bvh`) and the viewer
/// call the same renderer: a render can be stopped between tiles from another thread,
/// reports its progress, hands out every finished tile, and can be run coarse first
/// (one ray per block of pixels) and fine later.
///
/// A viewer renders on a thread of its own and shows each tile as it arrives:
///
///     cglib::RenderControl control;
///     control.on_tile_done = [&](const cglib::Tile& tile) { copy_to_texture(frame, tile); };
///     std::thread worker([&] { renderer.render(camera, frame, &control); });
///     ...                        // show control.progress.fraction()
///     control.stop = true;       // the camera moved: end after the tiles in flight
///     worker.join();
///
/// The renderer is handed the queries it asks the BVH (`BvhQueries`): the sheet's
/// `intersect_recursive` or another traversal of the registry (jobs/methods.h).
///
/// Sections: modes · settings · frames and control · the renderer
#pragma once

#include <cglib/core/image.h>
#include <cglib/core/progress.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/camera.h>
#include <cglib/rt/shading.h>

#include <glm/vec3.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cglib {

// ---- modes ---------------------------------------------------------------------------------

/// What a render shows; the sheet's visualisation modes keep the sheet's names.
enum class RenderMode {
    Shaded, ///< base colour, one directional light, hard shadows
    Normals, ///< the shading normal n as the colour (n + 1) / 2
    BvhIntersectionTime, ///< heatmap: microseconds the primary ray's BVH query took (clock overhead removed)
    AabbIntersectionCount, ///< heatmap: node boxes of the whole hierarchy the ray intersects
};

/// Every mode, in the order above.
constexpr RenderMode all_render_modes[]
    = { RenderMode::Shaded, RenderMode::Normals, RenderMode::BvhIntersectionTime, RenderMode::AabbIntersectionCount };

/// The mode's name as the sheet and the viewer write it, e.g. "BVH Intersection Time".
const char* render_mode_name(RenderMode mode);
/// The mode's name in file and command-line form, e.g. "intersection_time"; cg writes
/// `bvh_<this>.png`.
const char* render_mode_file_name(RenderMode mode);
/// The mode whose file name (or, ignoring case, sheet name) is `name`; none if unknown.
std::optional<RenderMode> parse_render_mode(const std::string& name);
/// True for the modes whose result is a heatmap (a number per pixel).
bool is_heatmap(RenderMode mode);

/// The sheet's "AABB Intersection Count" of one ray: the number of node boxes of the whole
/// hierarchy that the ray intersects in [ray.tmin, ray.tmax], testing every node.
int count_aabb_intersections(const BVH& bvh, const Ray& ray);

// ---- settings ------------------------------------------------------------------------------

/// How to render, with the defaults batch mode uses.
struct RenderSettings {
    RenderMode mode = RenderMode::Shaded;
    /// Worker threads (>= 0); 0: `cglib::thread_count()`, the hardware's count unless set.
    int threads = 0;
    /// Tiles are `tile_size x tile_size` pixels (>= 1), the unit of work, progress and stop.
    int tile_size = 32;
    /// Coarse preview (>= 1): one primary ray per `pixel_block x pixel_block` pixels, through
    /// the block's top-left pixel, whose result fills the block. 1 renders every pixel; a
    /// coarse pixel equals the fine render's pixel at the block's corner.
    int pixel_block = 1;
    /// Direction towards the directional light (need not be unit length, must not be zero).
    glm::vec3 light_direction { 0.35f, 1.0f, 0.25f };
    /// Shaded: the fraction of the base colour seen where the light does not reach, in [0, 1].
    float ambient = 0.15f;
    /// Colour (linear RGB) of pixels whose ray hits nothing, in the colour modes.
    glm::vec3 background { 0.55f, 0.65f, 0.8f };
    /// Heatmaps: the heat is multiplied by this (> 0) before colour mapping, so 2 shows
    /// differences among the cool pixels better and saturates the hot ones sooner.
    float exposure = 1.0f;
};

/// Throws `std::invalid_argument` naming the first setting out of its range.
void check_render_settings(const RenderSettings& settings);

/// The traversals a renderer runs: the nearest-hit query of primary rays, and the any-hit
/// query of shadow rays (none: the nearest-hit query serves for both). Each returns false
/// for a ray that hits nothing, leaving `*isect` unchanged.
struct BvhQueries {
    bool (*nearest)(const BVH& bvh, const Ray& ray, Intersection* isect) = nullptr;
    bool (*any)(const BVH& bvh, const Ray& ray) = nullptr;
};

// ---- frames and control ----------------------------------------------------------------------

/// A rectangle of pixels [x0, x1) x [y0, y1).
struct Tile {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// The tiles of a `width x height` image, row by row from the top left; the last tiles of a
/// row or column are cut to the image.
std::vector<Tile> make_tiles(int width, int height, int tile_size);

/// What a render produces, `width x height` pixels. Colour modes fill `color` (linear RGB,
/// alpha 1); heatmap modes fill `heat` (row by row; microseconds or counts).
struct Frame {
    int width = 0; ///< in pixels
    int height = 0; ///< in pixels
    Image color; ///< colour modes: the picture; empty for heatmaps
    std::vector<float> heat; ///< heatmaps: one number per pixel, row by row; empty otherwise
};

/// Steers a render from outside and watches it. Everything may be used from other threads
/// while `Renderer::render` runs.
struct RenderControl {
    /// Set to true to end the render after the tiles in flight; `render` then returns early.
    std::atomic<bool> stop { false };
    /// Finished tiles out of all tiles, reset when a render starts.
    ProgressReporter progress;
    /// Called on a worker thread right after each tile is finished (its pixels are final);
    /// a viewer copies the tile out here. May be empty. Must be safe to call concurrently.
    std::function<void(const Tile&)> on_tile_done;
    /// The most box and triangle tests (test_counts.h) the render may make; 0: no bound.
    /// Counted while it runs, it holds where no estimate made beforehand sees the work, as
    /// where the boxes overlap and every ray visits every leaf. Once passed, the render ends
    /// after the rays in flight (passing it by at most `test_count_step` per thread) with
    /// `RenderStatistics::over_test_limit`.
    std::uint64_t max_tests = 0;
};

/// How many tests a thread makes between two looks at a render's common count.
constexpr std::uint64_t test_count_step = 1 << 16;

/// What a render did.
struct RenderStatistics {
    bool completed = false; ///< false if stopped before every tile was done
    bool over_test_limit = false; ///< stopped because it passed `RenderControl::max_tests`
    std::uint64_t tests = 0; ///< box and triangle tests made (test_counts.h)
    double fraction_done = 0; ///< of the tiles, in [0, 1]
    std::int64_t rays = 0; ///< primary and shadow rays cast
    double seconds = 0.0; ///< wall-clock time of the render
    int threads = 0; ///< worker threads used
    /// Rays per second in millions (0 for an empty render).
    double mrays_per_second() const { return seconds > 0.0 ? static_cast<double>(rays) / seconds * 1e-6 : 0.0; }
};

// ---- the renderer ----------------------------------------------------------------------------

/// Ray casts the triangles of a BVH with the given queries. The BVH must outlive the
/// renderer. A renderer holds no per-frame state: several may render the same BVH at once.
class Renderer
{
public:
    /// Throws `std::invalid_argument` for settings out of range (see `check_render_settings`)
    /// or queries without a nearest-hit query.
    Renderer(const BVH& bvh, const BvhQueries& queries, const RenderSettings& settings = {});

    /// Renders `camera`'s view into `frame`, which is resized (and cleared) if its size or
    /// kind differs from the camera's resolution and the mode; otherwise pixels of tiles not
    /// reached before a stop keep their previous values, so a fine render can start on top
    /// of a coarse one. The result depends neither on the thread count nor on the tile size
    /// (except in BvhIntersectionTime, which measures time). The tiles are taken rows apart
    /// (in bit-reversed order of their rows), so that those done at any moment are spread
    /// over the picture. Rethrows the first exception of a worker after all workers have
    /// stopped.
    RenderStatistics render(const Camera& camera, Frame& frame, RenderControl* control = nullptr) const;

    /// The image to show or save: `frame.color` for the colour modes; for heatmaps
    /// `heatmap_image` with a legend strip below, on a scale from 0 to the frame's maximum
    /// count (AABB Intersection Count) or its 99th percentile of time (BVH Intersection Time,
    /// robust against a few preempted pixels), divided by the exposure.
    Image display_image(const Frame& frame) const;

    const RenderSettings& settings() const { return m_settings; }
    const BVH& bvh() const { return m_bvh; }
    const BvhQueries& queries() const { return m_queries; }

private:
    struct TestBudget;
    bool render_tile(const Camera& camera, const Tile& tile, Frame& frame, double clock_overhead, TestBudget& budget,
        std::int64_t* rays) const;
    glm::vec3 trace(const Ray& ray, std::int64_t* rays) const;

    bool occluded(const Ray& ray) const;

    const BVH& m_bvh;
    BvhQueries m_queries;
    RenderSettings m_settings;
    glm::vec3 m_light; // unit length
    bool m_count_in_tree = false; // AABB Intersection Count may skip boxes inside missed ones
};

} // namespace cglib
