// The BVH scene with the ray inspector and the BVH explorer (see bvh_inspector.h).
// Sections: the wrapped scene · tracing · frame counts · the picture · input · panel
#include <cglib/gui/bvh_inspector.h>

#include <cglib/core/asset_paths.h>
#include <cglib/core/srgb8.h>
#include <cglib/jobs/inspect_job.h>
#include <cglib/rt/triangle_intersection.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <glm/geometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

namespace cglib::gui {
namespace {

using Clock = std::chrono::steady_clock;

const char* const show_labels[3] = { "nothing", "the nodes at one depth", "all leaves" };
const char* const colour_labels[3] = { "depth", "triangle count", "share of the frame's box tests" };
const char* const axis_names[3] = { "x", "y", "z" };
// The explorer draws at most this many boxes (a frame's worth of lines stays fast).
constexpr int max_drawn_boxes = 40000;
constexpr int max_drawn_leaves_by_share = 3000;
// A press that moves less than this (in framebuffer pixels) before its release is a click.
constexpr float click_slop = 4.0f;

ImVec4 imgui_colour(const glm::vec3& linear)
{
    return ImVec4(linear_to_srgb8(linear.r) / 255.0f, linear_to_srgb8(linear.g) / 255.0f,
        linear_to_srgb8(linear.b) / 255.0f, 1.0f);
}

const ImVec4 error_colour(1.0f, 0.4f, 0.4f, 1.0f);
const ImVec4 note_colour(1.0f, 0.85f, 0.4f, 1.0f);

std::string vec_text(const glm::vec3& v)
{
    return jobs::format("(%.4g, %.4g, %.4g)", double(v.x), double(v.y), double(v.z));
}

} // namespace

bool BvhInspector::OverlayKey::operator==(const OverlayKey& o) const
{
    return bvh == o.bvh && camera == o.camera && width == o.width && height == o.height && trace == o.trace
        && step == o.step && show == o.show && depth == o.depth && colour_by == o.colour_by && selected == o.selected
        && counts == o.counts;
}

bool BvhInspector::ViewKey::operator==(const ViewKey& o) const
{
    return bvh == o.bvh && config == o.config && camera == o.camera && width == o.width && height == o.height;
}

// =========================================================================================
// The wrapped scene
// =========================================================================================

BvhInspector::BvhInspector(const jobs::BvhOptions& options, const SceneContext& context, bool play)
    : m_scene(std::make_unique<BvhScene>(options, context))
    , m_context(context)
    , m_pixel(options.inspect)
    , m_counter(context.wake)
{
    if (play && m_pixel)
        m_play_when_complete = m_loop = m_play_every_frame = true;
}

BvhInspector::~BvhInspector()
{
    m_counter.cancel();
}

void BvhInspector::update()
{
    m_scene->update();
    take_render();
    retrace();
    if (m_play_when_complete && m_trace && picture_complete()) {
        m_play_when_complete = false;
        m_playing = true;
        m_follow_last = false;
        m_step = 0;
    }
    play(1.0 / 60.0);
    update_counts();
    redraw_overlay();
    compose();
}

void BvhInspector::take_render()
{
    m_render = m_scene->shown_render();
    if (m_render.bvh == m_bvh)
        return;
    // Another BVH (a new build): node numbers mean other nodes now.
    m_bvh = m_render.bvh;
    ++m_bvh_generation;
    m_topology = m_bvh ? BvhTopology(*m_bvh) : BvhTopology();
    m_selected = -1;
    m_depth = std::clamp(m_depth, 0, std::max(0, m_topology.max_depth()));
    m_trace.reset();
    m_trace_key.reset();
    ++m_trace_generation;
    m_subtree_box_tests.clear();
    std::lock_guard<std::mutex> lock(m_counts_mutex);
    m_counter.cancel();
    m_counting = false;
    m_new_counts.reset();
    m_counts.reset();
    m_counts_key.reset();
    m_counts_error.clear();
    ++m_counts_generation;
}

std::optional<BvhInspector::ViewKey> BvhInspector::view_key() const
{
    // A picture shown must be of this BVH; without one (the render has not begun, or it
    // failed: a traversal that is not implemented yet) the drawing goes on a dark ground.
    if (!m_bvh || m_bvh->nodes.empty() || !m_render.camera || (m_render.shown && !m_render.current)
        || m_render.width < 1 || m_render.height < 1)
        return std::nullopt;
    return ViewKey { m_bvh_generation, m_render.config, *m_render.camera, m_render.width, m_render.height };
}

SceneStatus BvhInspector::status() const
{
    SceneStatus status = m_scene->status();
    std::lock_guard<std::mutex> lock(m_counts_mutex);
    if (m_counting && !status.busy) {
        status.busy = true;
        status.activity = "counting the frame's box tests per node";
        status.progress = float(m_counts_progress.fraction());
    }
    status.animating = m_playing;
    return status;
}

std::size_t BvhInspector::memory_bytes() const
{
    std::size_t bytes = m_scene->memory_bytes();
    if (m_composed)
        bytes += m_composed->pixels().size() * sizeof(glm::vec4);
    bytes += m_overlay.layer().pixels().size() * sizeof(glm::vec4);
    bytes += m_topology.parent.size() * 3 * sizeof(int) + m_topology.leaf_of_position.size() * sizeof(int);
    return bytes;
}

// =========================================================================================
// Tracing
// =========================================================================================

void BvhInspector::retrace()
{
    const std::optional<ViewKey> key = view_key();
    // A trace belongs to the BVH it was made with; without a pixel there is none.
    if (!m_pixel || (m_trace_key && m_trace_key->bvh != m_bvh_generation)) {
        if (m_trace || m_trace_key) {
            m_trace.reset();
            m_trace_key.reset();
            ++m_trace_generation;
        }
    }
    if (!m_pixel || !key || (m_trace_key && *m_trace_key == *key && m_traced_pixel == *m_pixel))
        return;
    m_trace_key = key;
    m_traced_pixel = *m_pixel;
    m_trace.reset();
    ++m_trace_generation;
    m_message.clear();
    try {
        jobs::check_inspect_pixel(*m_pixel, key->width, key->height);
        const Camera camera(key->camera, key->width, key->height);
        const Ray ray = jobs::pixel_ray(camera, *m_pixel);
        const auto start = Clock::now();
        m_trace = jobs::trace_query(*m_bvh, m_topology, key->config, ray);
        m_trace_seconds = std::chrono::duration<double>(Clock::now() - start).count();
        m_trace_microseconds = m_trace->error.empty() ? jobs::query_microseconds(*m_bvh, key->config, ray) : -1.0;
    } catch (const std::exception& error) {
        m_message = error.what();
        return;
    }
    const int last = last_step();
    m_step = m_follow_last ? last : std::clamp(m_step, 0, std::max(0, last));
    m_scroll_to_step = true;
}

void BvhInspector::inspect(std::optional<glm::ivec2> pixel)
{
    m_pixel = pixel;
    m_follow_last = true;
    m_playing = false;
}

void BvhInspector::set_explorer(ExplorerShows shows, int depth, ExplorerColours colours)
{
    m_show = static_cast<int>(shows);
    m_depth = std::clamp(depth, 0, std::max(0, m_topology.max_depth()));
    m_colour_by = static_cast<int>(colours);
}

void BvhInspector::select_node(int node)
{
    m_selected = m_bvh && node >= 0 && node < static_cast<int>(m_bvh->nodes.size()) ? node : -1;
}

int BvhInspector::last_step() const
{
    return m_trace ? static_cast<int>(m_trace->steps.size()) - 1 : -1;
}

void BvhInspector::set_step(int step)
{
    if (!m_trace || m_trace->steps.empty())
        return;
    m_step = std::clamp(step, 0, last_step());
    m_follow_last = m_step == last_step();
    m_scroll_to_step = true;
}

void BvhInspector::play(double seconds)
{
    if (!m_playing)
        return;
    if (!m_trace || m_trace->steps.empty()) {
        if (!m_pixel)
            m_playing = false; // nothing to play; with a pixel, the trace may still come
        return;
    }
    int advance = 0;
    if (m_play_every_frame) {
        advance = 1;
    } else {
        m_play_time += seconds;
        const double period = 1.0 / std::max(0.5f, m_steps_per_second);
        while (m_play_time >= period) {
            m_play_time -= period;
            ++advance;
        }
    }
    for (int i = 0; i < advance; ++i) {
        if (m_step < last_step())
            ++m_step;
        else if (m_loop)
            m_step = 0;
        else
            m_playing = false;
    }
    m_follow_last = false;
    m_scroll_to_step = advance > 0;
}

// =========================================================================================
// Frame counts
// =========================================================================================

void BvhInspector::update_counts()
{
    const std::optional<ViewKey> key = view_key();
    std::lock_guard<std::mutex> lock(m_counts_mutex);
    // A count of an earlier BVH is dropped (its nodes are not this tree's).
    if (m_new_counts && m_new_counts_key.bvh != m_bvh_generation)
        m_new_counts.reset();
    if (m_new_counts) {
        m_counts = std::move(m_new_counts);
        m_new_counts.reset();
        m_counts_key = m_new_counts_key;
        m_counting = false;
        ++m_counts_generation;
        // Sums over subtrees: children come before their parent in post order.
        m_subtree_box_tests = m_counts->box_tests;
        for (const int node : m_topology.post_order) {
            const BVH::Node& n = m_bvh->nodes[static_cast<std::size_t>(node)];
            if (n.left >= 0)
                m_subtree_box_tests[static_cast<std::size_t>(node)]
                    += m_subtree_box_tests[static_cast<std::size_t>(n.left)]
                    + m_subtree_box_tests[static_cast<std::size_t>(n.right)];
        }
    }
    const bool wanted = m_colour_by == 2 && (m_show != 0 || m_selected >= 0);
    if (m_counting && (!key || !(*m_counting_key == *key))) {
        m_counter.cancel(); // the view changed: that count is of no use
        m_counting = false;
    }
    // Counted after the render is complete, so that the two do not share the cores.
    if (!wanted || !key || m_counting || !m_scene->picture_complete() || (m_counts_key && *m_counts_key == *key))
        return;
    m_counting = true;
    m_counting_key = key;
    m_counts_error.clear();
    m_counts_stride = jobs::counting_stride(key->width, key->height);
    m_counter.submit([this, view = *key, bvh = m_bvh, stride = m_counts_stride](const std::atomic<bool>& cancelled) {
        std::shared_ptr<const NodeCounts> counts;
        std::string error;
        try {
            const Camera camera(view.camera, view.width, view.height);
            counts = std::make_shared<const NodeCounts>(
                jobs::frame_node_counts(*bvh, view.config, camera, stride, 0, &cancelled, &m_counts_progress));
        } catch (const std::exception& e) {
            error = e.what();
        }
        std::lock_guard<std::mutex> job_lock(m_counts_mutex);
        if (cancelled)
            return;
        if (!error.empty()) {
            m_counts_error = error;
            m_counts_key = view; // not tried again for this view
            m_counting = false;
            return;
        }
        m_new_counts = std::move(counts);
        m_new_counts_key = view;
    });
}

// =========================================================================================
// The picture
// =========================================================================================

BvhInspector::OverlayKey BvhInspector::overlay_key() const
{
    OverlayKey key;
    if (const std::optional<ViewKey> view = view_key()) {
        key.bvh = view->bvh;
        key.camera = view->camera;
        key.width = view->width;
        key.height = view->height;
    }
    key.trace = m_trace ? m_trace_generation : 0;
    key.step = m_trace ? m_step : -1;
    key.show = m_show;
    key.depth = m_show == 1 ? m_depth : 0;
    key.colour_by = m_show != 0 ? m_colour_by : 0;
    key.selected = m_selected;
    key.counts = m_colour_by == 2 ? m_counts_generation : 0;
    return key;
}

void BvhInspector::redraw_overlay()
{
    const OverlayKey key = overlay_key();
    if (m_overlay_key && *m_overlay_key == key)
        return;
    m_overlay_key = key;
    const bool resized = m_overlay.width() != key.width || m_overlay.height() != key.height;
    std::swap(m_overlay, m_previous_overlay);
    if (resized) {
        m_overlay = Overlay(std::max(0, key.width), std::max(0, key.height));
        m_previous_overlay = Overlay(m_overlay.width(), m_overlay.height());
        m_explorer_layer = Overlay(m_overlay.width(), m_overlay.height());
        m_explorer_key.reset();
    }
    const auto start = Clock::now(); // the time a change takes, without making room for it
    // The explorer's part of the key: everything but the trace.
    OverlayKey explorer = key;
    explorer.trace = 0;
    explorer.step = 0;
    if (!(m_explorer_key && *m_explorer_key == explorer)) {
        m_explorer_key = explorer;
        draw_explorer(key);
    }
    m_overlay.copy_from(m_explorer_layer);
    if (key.bvh && m_trace)
        draw_trace(m_overlay, Camera(key.camera, key.width, key.height), *m_bvh, *m_trace, m_step);

    // The rows that differ from the overlay drawn before: a step adds a box or two, and
    // converting and uploading only their rows keeps stepping fast on a large picture.
    const Overlay& before = m_previous_overlay;
    int first = m_overlay.first_row(), end = m_overlay.end_row();
    if (resized) {
        first = 0;
        end = std::numeric_limits<int>::max();
    } else if (before.end_row() > before.first_row()) {
        first = end > first ? std::min(first, before.first_row()) : before.first_row();
        end = std::max(end, before.end_row());
        const auto same_row = [&](int y) {
            const glm::vec4* a = &before.layer().pixel(0, y);
            const glm::vec4* b = &m_overlay.layer().pixel(0, y);
            return std::equal(a, a + m_overlay.width(), b);
        };
        while (first < end && same_row(first))
            ++first;
        while (end > first && same_row(end - 1))
            --end;
    }
    if (end > first) {
        m_dirty_first = m_overlay_dirty ? std::min(m_dirty_first, first) : first;
        m_dirty_end = m_overlay_dirty ? std::max(m_dirty_end, end) : end;
        m_overlay_dirty = true;
    }
    m_compose_milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void BvhInspector::draw_explorer(const OverlayKey& key)
{
    m_explorer_layer.clear();
    m_shown_boxes = 0;
    if (!key.bvh)
        return;
    const Camera camera(key.camera, key.width, key.height);
    std::vector<int> nodes;
    if (m_show == 1 && m_depth < static_cast<int>(m_topology.levels.size()))
        nodes = m_topology.levels[static_cast<std::size_t>(m_depth)];
    if (m_show == 2)
        for (const int node : m_topology.post_order)
            if (m_bvh->nodes[static_cast<std::size_t>(node)].left < 0)
                nodes.push_back(node);
    // The scale of the colours: the largest value among the boxes shown.
    const auto value = [&](int node) -> double {
        if (m_colour_by == 1)
            return m_bvh->nodes[static_cast<std::size_t>(node)].num_triangles;
        if (m_colour_by == 2 && !m_subtree_box_tests.empty())
            return double(m_subtree_box_tests[static_cast<std::size_t>(node)]);
        return 0.0;
    };
    const bool by_share = m_colour_by == 2 && !m_subtree_box_tests.empty();
    // All leaves by their share: only those the frame's rays tested, the hottest first, so
    // that the few that cost most stand out of the many.
    const int most = m_show == 2 && by_share ? max_drawn_leaves_by_share : max_drawn_boxes;
    if (m_show == 2 && by_share)
        nodes.erase(std::remove_if(nodes.begin(), nodes.end(), [&](int n) { return value(n) <= 0.0; }), nodes.end());
    if (static_cast<int>(nodes.size()) > most) {
        // Too many to draw: those with the largest values (the hot ones).
        std::nth_element(
            nodes.begin(), nodes.begin() + most, nodes.end(), [&](int a, int b) { return value(a) > value(b); });
        nodes.resize(static_cast<std::size_t>(most));
    }
    double top = 0.0, least = std::numeric_limits<double>::infinity();
    for (const int node : nodes) {
        top = std::max(top, value(node));
        if (value(node) > 0.0)
            least = std::min(least, value(node));
    }
    const glm::vec3 unknown(0.3f);
    const auto colour = [&](int node) {
        if (m_colour_by == 0)
            return depth_colour(m_topology.depth[static_cast<std::size_t>(node)]);
        if (m_colour_by == 2 && !by_share)
            return unknown;
        if (!(top > 0.0))
            return scale_colour(0.0f);
        // Box tests spread over orders of magnitude: a logarithmic scale from the fewest to
        // the most among the boxes shown tells them apart.
        if (by_share)
            return scale_colour(value(node) <= 0.0 || !(top > least)
                    ? 0.0f
                    : float(std::log(value(node) / least) / std::log(top / least)));
        return scale_colour(float(value(node) / top));
    };
    m_shown_boxes = static_cast<int>(nodes.size());
    draw_nodes(m_explorer_layer, camera, *m_bvh, nodes, colour, m_selected);
}

void BvhInspector::compose()
{
    const Image* base = m_scene->picture();
    const std::uint64_t base_version = m_scene->picture_version();
    const std::optional<PictureChange> base_change = m_scene->picture_change();
    const bool base_changed = base != m_base || base_version != m_base_version;
    const bool has_overlay = m_overlay.end_row() > m_overlay.first_row();
    auto start = Clock::now();

    if (!has_overlay) {
        // Nothing drawn: the scene's picture as it is (with its row changes passed on).
        if (m_show_composed || base_changed) {
            const bool rows_only
                = !m_show_composed && base_change && base == m_base && base_change->since_version == m_base_version;
            ++m_version;
            m_change = rows_only ? std::optional<PictureChange>(
                           PictureChange { m_version - 1, base_change->first_row, base_change->end_row })
                                 : std::nullopt;
        }
        m_show_composed = false;
        m_overlay_dirty = false;
        m_base = base;
        m_base_version = base_version;
        return;
    }

    const int width = base ? base->width() : m_overlay.width();
    const int height = base ? base->height() : m_overlay.height();
    const bool fits = m_composed && m_composed->width() == width && m_composed->height() == height;
    const bool rows_from_base
        = base_changed && base_change && base == m_base && base_change->since_version == m_base_version;
    int first = 0, end = 0;
    if (!m_show_composed || !fits || (base_changed && !rows_from_base)) {
        if (!fits) {
            m_composed = std::make_shared<Image>(width, height);
            start = Clock::now();
        }
        first = 0;
        end = height;
    } else {
        if (rows_from_base) {
            first = base_change->first_row;
            end = base_change->end_row;
        }
        if (m_overlay_dirty) {
            first = end > first ? std::min(first, m_dirty_first) : m_dirty_first;
            end = std::max(end, m_dirty_end);
        }
    }
    first = std::clamp(first, 0, height);
    end = std::clamp(end, first, height);
    if (end > first || !m_show_composed) {
        const std::size_t w = static_cast<std::size_t>(width);
        auto out = m_composed->pixels().begin();
        if (base) {
            const auto in = base->pixels().begin();
            std::copy(in + std::ptrdiff_t(std::size_t(first) * w), in + std::ptrdiff_t(std::size_t(end) * w),
                out + std::ptrdiff_t(std::size_t(first) * w));
        } else {
            // No picture (the render failed or has not begun): the drawing on dark grey.
            std::fill(out + std::ptrdiff_t(std::size_t(first) * w), out + std::ptrdiff_t(std::size_t(end) * w),
                glm::vec4(0.02f, 0.02f, 0.02f, 1.0f));
        }
        composite(m_overlay, *m_composed, first, end);
        const bool rows_only = m_show_composed && fits;
        ++m_version;
        m_change = rows_only ? std::optional<PictureChange>(PictureChange { m_version - 1, first, end }) : std::nullopt;
        m_compose_milliseconds += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    }
    m_show_composed = true;
    m_overlay_dirty = false;
    m_base = base;
    m_base_version = base_version;
}

const Image* BvhInspector::picture() const
{
    return m_show_composed ? m_composed.get() : m_scene->picture();
}

bool BvhInspector::picture_complete() const
{
    if (!m_scene->picture_complete() || m_overlay_dirty)
        return false;
    const std::optional<ViewKey> key = view_key();
    // With a pixel to inspect, complete once its trace is drawn over this very picture.
    if (m_pixel && key && !(m_trace_key && *m_trace_key == *key))
        return false;
    if (m_colour_by == 2 && (m_show != 0 || m_selected >= 0)) {
        std::lock_guard<std::mutex> lock(m_counts_mutex);
        if (m_counting || (key && !(m_counts_key && *m_counts_key == *key)))
            return false;
    }
    return true;
}

// =========================================================================================
// Input
// =========================================================================================

bool BvhInspector::key_pressed(const PictureInput& input, int key, bool repeat)
{
    const bool down = input.key_down && input.key_down(key);
    bool& was = m_key_was_down[key];
    double& held = m_key_down_since[key];
    const bool pressed = down && !was;
    bool fire = pressed;
    if (pressed) {
        held = 0.0;
    } else if (down && repeat) {
        // Held for a third of a second, the key repeats about 30 times per second.
        const auto repeats = [](double seconds) {
            const double delay = 0.33, period = 1.0 / 30.0;
            return seconds < delay ? -1.0 : std::floor((seconds - delay) / period);
        };
        const double before = held;
        held += input.frame_seconds;
        fire = repeats(held) > repeats(before);
    }
    was = down;
    return fire;
}

void BvhInspector::select_node_at(glm::ivec2 pixel)
{
    const std::optional<ViewKey> key = view_key();
    if (!key || pixel.x < 0 || pixel.y < 0 || pixel.x >= key->width || pixel.y >= key->height)
        return;
    const Ray ray = jobs::pixel_ray(Camera(key->camera, key->width, key->height), pixel);
    // The surface under the pixel, found by testing every triangle, so that selecting works
    // whatever the traversal being studied does: its node at the depth shown, else its leaf.
    const WatertightRay watertight(ray);
    float nearest = ray.tmax;
    int position = -1;
    const std::vector<BVH::LeafTriangle>& triangles = m_bvh->leaf_triangles();
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        TriangleHit hit;
        if (intersect_watertight(
                watertight, triangles[i].v0, triangles[i].v1, triangles[i].v2, ray.tmin, nearest, &hit)) {
            nearest = hit.t;
            position = static_cast<int>(i);
        }
    }
    if (position >= 0) {
        int node = m_topology.leaf_of_position[static_cast<std::size_t>(position)];
        while (m_show == 1 && node >= 0 && m_topology.depth[static_cast<std::size_t>(node)] > m_depth)
            node = m_topology.parent[static_cast<std::size_t>(node)];
        m_selected = node;
        return;
    }
    // Nothing hit: the node at the depth shown whose box the ray enters first.
    if (m_depth >= static_cast<int>(m_topology.levels.size()))
        return;
    const RaySlabs slabs(ray);
    float first = std::numeric_limits<float>::infinity();
    for (const int node : m_topology.levels[static_cast<std::size_t>(m_depth)]) {
        float t = 0.0f;
        if (m_bvh->nodes[static_cast<std::size_t>(node)].aabb.intersect(slabs, ray.tmin, ray.tmax, &t) && t < first) {
            first = t;
            m_selected = node;
        }
    }
}

bool BvhInspector::handle_picture_input(const PictureInput& input)
{
    PictureInput forwarded = input;
    bool used = false;
    // A press released without moving is a click: it inspects or selects, and the camera
    // does not orbit for the few pixels the hand moved meanwhile.
    if (input.left_down) {
        if (!m_left_was_down) {
            m_drag = 0.0f;
            m_press_pixel = input.pixel;
        }
        m_drag += glm::length(input.cursor_delta);
        if (m_drag < click_slop)
            forwarded.cursor_delta = glm::vec2(0.0f);
    } else if (m_left_was_down && m_drag < click_slop && m_press_pixel) {
        if (m_click_mode == 0) {
            inspect(m_press_pixel);
        } else {
            select_node_at(*m_press_pixel);
        }
        used = true;
    }
    m_left_was_down = input.left_down;

    // Every key is read every frame, so that a press is seen once.
    const bool left = key_pressed(input, GLFW_KEY_LEFT, true), right = key_pressed(input, GLFW_KEY_RIGHT, true);
    const bool up = key_pressed(input, GLFW_KEY_UP, false), down = key_pressed(input, GLFW_KEY_DOWN, false);
    const bool home = key_pressed(input, GLFW_KEY_HOME, false), end = key_pressed(input, GLFW_KEY_END, false);
    if (m_click_mode == 0 && m_trace && !m_trace->steps.empty()) {
        if (left || right) {
            set_step(m_step + (right ? 1 : 0) - (left ? 1 : 0));
            m_playing = false;
            used = true;
        }
        if (home || end) {
            set_step(home ? 0 : last_step());
            used = true;
        }
    } else if (m_click_mode == 1 && m_bvh && m_selected >= 0) {
        const BVH::Node& node = m_bvh->nodes[static_cast<std::size_t>(m_selected)];
        int next = -1;
        if (up)
            next = m_topology.parent[static_cast<std::size_t>(m_selected)];
        if (left || down)
            next = node.left;
        if (right)
            next = node.right;
        if (next >= 0) {
            m_selected = next;
            if (m_show == 1)
                m_depth = m_topology.depth[static_cast<std::size_t>(next)];
            used = true;
        }
    }
    return m_scene->handle_picture_input(forwarded) || used;
}

// =========================================================================================
// Panel
// =========================================================================================

void BvhInspector::draw_panel()
{
    m_scene->draw_panel();
    ImGui::Separator();
    ImGui::TextUnformatted("A click on the picture");
    ImGui::RadioButton("inspects its ray", &m_click_mode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("selects a node", &m_click_mode, 1);
    if (!m_bvh || m_bvh->nodes.empty()) {
        ImGui::TextWrapped("%s",
            m_render.error.empty() ? "The inspector and the explorer start once the BVH is built."
                                   : "No BVH to inspect (see the error above).");
        return;
    }
    if (ImGui::CollapsingHeader("Ray inspector", ImGuiTreeNodeFlags_DefaultOpen))
        draw_inspector_panel();
    if (ImGui::CollapsingHeader("BVH explorer", ImGuiTreeNodeFlags_DefaultOpen))
        draw_explorer_panel();
}

void BvhInspector::draw_inspector_panel()
{
    if (!m_pixel) {
        ImGui::TextWrapped("Click a pixel to trace its ray step by step with the BVH, builder, traversal and "
                           "intersector above (or start cg with --inspect X,Y).");
        return;
    }
    ImGui::Text("pixel (%d, %d)", m_pixel->x, m_pixel->y);
    ImGui::SameLine();
    if (ImGui::Button("clear"))
        m_pixel.reset();
    ImGui::SameLine();
    if (ImGui::Button("save inspection"))
        save_inspection();
    if (!m_save_message.empty())
        ImGui::TextWrapped("%s", m_save_message.c_str());
    if (!m_message.empty())
        ImGui::TextColored(error_colour, "%s", m_message.c_str());
    if (!m_pixel || !m_trace) {
        if (m_message.empty())
            ImGui::TextUnformatted("waiting for the picture of this BVH ...");
        return;
    }
    const BvhTrace& trace = *m_trace;
    const std::vector<std::string> lines = describe_trace(trace);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const bool bad = (i == 0 && !trace.error.empty()) || lines[i].rfind("note:", 0) == 0;
        if (bad)
            ImGui::TextColored(i == 0 && !trace.error.empty() ? error_colour : note_colour, "%s", lines[i].c_str());
        else
            ImGui::TextWrapped("%s", lines[i].c_str());
    }
    if (m_trace_microseconds >= 0.0)
        ImGui::Text("query %.2f us unrecorded (the time view's measure)", m_trace_microseconds);
    if (trace.steps.empty())
        return;

    const int count = static_cast<int>(trace.steps.size());
    int shown = m_step + 1;
    if (ImGui::SliderInt("step", &shown, 1, count)) {
        set_step(shown - 1);
        m_playing = false;
    }
    if (ImGui::ArrowButton("previous", ImGuiDir_Left)) {
        set_step(m_step - 1);
        m_playing = false;
    }
    ImGui::SameLine();
    if (ImGui::ArrowButton("next", ImGuiDir_Right)) {
        set_step(m_step + 1);
        m_playing = false;
    }
    ImGui::SameLine();
    if (ImGui::Button(m_playing ? "pause" : "play")) {
        m_playing = !m_playing;
        m_play_every_frame = false;
        if (m_playing && m_step >= last_step())
            m_step = 0;
    }
    ImGui::SameLine();
    ImGui::Checkbox("loop", &m_loop);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90.0f);
    ImGui::SliderFloat("steps/s", &m_steps_per_second, 1.0f, 60.0f, "%.0f");
    ImGui::TextDisabled("Left/Right arrows: step, Home/End: first/last");
    const TraceStep& current = trace.steps[static_cast<std::size_t>(m_step)];
    ImGui::TextWrapped("%d: %s", m_step + 1, describe_step(current, *m_bvh).c_str());
    if (std::isfinite(current.best_t))
        ImGui::Text("nearest hit so far: triangle %d at t %.4g", current.best_triangle, double(current.best_t));
    else
        ImGui::TextUnformatted("nearest hit so far: none");

    ImGui::BeginChild("steps", ImVec2(0.0f, 12.5f * ImGui::GetTextLineHeightWithSpacing()), true,
        ImGuiWindowFlags_HorizontalScrollbar);
    const float line = ImGui::GetTextLineHeightWithSpacing();
    if (m_scroll_to_step) {
        ImGui::SetScrollY(std::max(0.0f, float(m_step) * line - 100.0f));
        m_scroll_to_step = false;
    }
    ImGuiListClipper clipper;
    clipper.Begin(count, line);
    while (clipper.Step())
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
            const TraceStep& step = trace.steps[static_cast<std::size_t>(i)];
            const std::string indent(static_cast<std::size_t>(std::min(step.depth, 30)), ' ');
            const std::string text = jobs::format("%4d ", i + 1) + indent + describe_step(step, *m_bvh);
            const bool coloured = step.kind == TraceStepKind::Enter || step.kind == TraceStepKind::Skip;
            if (coloured)
                ImGui::PushStyleColor(ImGuiCol_Text,
                    step.kind == TraceStepKind::Skip ? ImVec4(0.6f, 0.6f, 0.6f, 1.0f)
                                                     : imgui_colour(depth_colour(step.depth)));
            ImGui::PushID(i);
            if (ImGui::Selectable(text.c_str(), i == m_step)) {
                set_step(i);
                m_playing = false;
                m_scroll_to_step = false;
            }
            ImGui::PopID();
            if (coloured)
                ImGui::PopStyleColor();
        }
    ImGui::EndChild();
    ImGui::TextDisabled("recorded in %.2f ms; the last change drawn and composed in %.1f ms", m_trace_seconds * 1e3,
        m_compose_milliseconds);
}

void BvhInspector::draw_explorer_panel()
{
    const BVH& bvh = *m_bvh;
    ImGui::Combo("show", &m_show, show_labels, 3);
    ImGui::BeginDisabled(m_show != 1);
    ImGui::SliderInt("depth", &m_depth, 0, std::max(0, m_topology.max_depth()));
    m_depth = std::clamp(m_depth, 0, std::max(0, m_topology.max_depth()));
    ImGui::EndDisabled();
    ImGui::Combo("colour by", &m_colour_by, colour_labels, 3);
    if (m_show != 0) {
        const std::size_t all = m_show == 1 && m_depth < int(m_topology.levels.size())
            ? m_topology.levels[std::size_t(m_depth)].size()
            : std::size_t(
                std::count_if(bvh.nodes.begin(), bvh.nodes.end(), [](const BVH::Node& n) { return n.left < 0; }));
        if (std::size_t(m_shown_boxes) < all)
            ImGui::Text("%d boxes drawn of %zu (those with the largest values)", m_shown_boxes, all);
        else
            ImGui::Text("%d boxes drawn", m_shown_boxes);
        if (m_colour_by == 2)
            ImGui::TextDisabled("colour: logarithmic from few (purple) to most (yellow) box tests");
    }

    std::shared_ptr<const NodeCounts> counts;
    {
        std::lock_guard<std::mutex> lock(m_counts_mutex);
        counts = m_counts;
        if (m_colour_by == 2) {
            if (m_counting)
                ImGui::Text("counting box tests: %.0f%%", m_counts_progress.fraction() * 100.0);
            else if (!m_counts_error.empty())
                ImGui::TextColored(error_colour, "cannot count: %s", m_counts_error.c_str());
            else if (!counts)
                ImGui::TextUnformatted("box tests are counted once the picture is complete");
        }
    }
    if (counts && !m_subtree_box_tests.empty())
        ImGui::TextWrapped("frame: %llu box tests and %llu triangle tests of %llu rays (every %d. pixel in x and y)",
            static_cast<unsigned long long>(counts->total_box_tests),
            static_cast<unsigned long long>(counts->total_triangle_tests),
            static_cast<unsigned long long>(counts->rays), m_counts_stride);

    if (m_selected < 0 || m_selected >= static_cast<int>(bvh.nodes.size())) {
        ImGui::TextWrapped("Select a node: a click on the picture (with \"selects a node\") picks the node of the "
                           "surface under it at the depth shown; Up goes to the parent, Left and Right to the "
                           "children.");
        if (ImGui::Button("select the root"))
            m_selected = 0;
    } else {
        const BVH::Node& node = bvh.nodes[static_cast<std::size_t>(m_selected)];
        const int depth = m_topology.depth[static_cast<std::size_t>(m_selected)];
        ImGui::TextColored(imgui_colour(depth_colour(depth)), "node %d, depth %d, %s", m_selected, depth,
            node.left < 0 ? "leaf" : "inner node");
        ImGui::Text("%d triangle%s%s", node.num_triangles, node.num_triangles == 1 ? "" : "s",
            node.left < 0 ? "" : " in its subtree");
        const double area = node.aabb.surface_area(), root = bvh.nodes[0].aabb.surface_area();
        ImGui::Text("surface area %.4g (%.2f%% of the root's)", area, root > 0.0 ? 100.0 * area / root : 0.0);
        ImGui::Text("SAH cost of its subtree %.3f", subtree_sah_cost(bvh, m_selected));
        const NodeSplit split = infer_split(bvh, m_selected);
        if (split.inner)
            ImGui::TextWrapped("split along %s at %.4g%s", axis_names[split.axis], double(split.position),
                split.clean ? "" : " (the children's triangle centres overlap)");
        ImGui::TextWrapped("box %s to %s", vec_text(node.aabb.min).c_str(), vec_text(node.aabb.max).c_str());
        if (counts && !m_subtree_box_tests.empty() && counts->total_box_tests > 0) {
            const double total = double(counts->total_box_tests);
            ImGui::Text("box tests: %.2f%% of the frame's its own, %.2f%% in its subtree",
                100.0 * double(counts->box_tests[std::size_t(m_selected)]) / total,
                100.0 * double(m_subtree_box_tests[std::size_t(m_selected)]) / total);
            if (node.left < 0 && counts->total_triangle_tests > 0)
                ImGui::Text("triangle tests: %.2f%% of the frame's",
                    100.0 * double(counts->triangle_tests[std::size_t(m_selected)])
                        / double(counts->total_triangle_tests));
        }
        const int parent = m_topology.parent[static_cast<std::size_t>(m_selected)];
        ImGui::BeginDisabled(parent < 0);
        if (ImGui::Button("parent"))
            m_selected = parent;
        ImGui::EndDisabled();
        ImGui::BeginDisabled(node.left < 0);
        ImGui::SameLine();
        if (ImGui::Button("left child"))
            m_selected = node.left;
        ImGui::SameLine();
        if (ImGui::Button("right child"))
            m_selected = node.right;
        ImGui::EndDisabled();
        ImGui::SameLine();
        if (ImGui::Button("deselect"))
            m_selected = -1;
        if (m_selected >= 0 && m_show == 1)
            m_depth = m_topology.depth[static_cast<std::size_t>(m_selected)];
    }

    // The leaves that cost the frame most box tests: where to look first.
    if (counts && counts->total_box_tests > 0 && ImGui::TreeNode("leaves with the most box tests")) {
        std::vector<int> leaves;
        for (int i = 0; i < static_cast<int>(bvh.nodes.size()); ++i)
            if (bvh.nodes[static_cast<std::size_t>(i)].left < 0)
                leaves.push_back(i);
        const std::size_t top = std::min<std::size_t>(10, leaves.size());
        std::partial_sort(leaves.begin(), leaves.begin() + std::ptrdiff_t(top), leaves.end(),
            [&](int a, int b) { return counts->box_tests[std::size_t(a)] > counts->box_tests[std::size_t(b)]; });
        for (std::size_t i = 0; i < top; ++i) {
            const int leaf = leaves[i];
            const std::string label = jobs::format("leaf %d: %.2f%% of the box tests, %d triangles", leaf,
                100.0 * double(counts->box_tests[std::size_t(leaf)]) / double(counts->total_box_tests),
                bvh.nodes[std::size_t(leaf)].num_triangles);
            if (ImGui::Selectable(label.c_str(), leaf == m_selected))
                m_selected = leaf;
        }
        ImGui::TreePop();
    }
}

void BvhInspector::save_inspection()
{
    if (!m_pixel || !m_trace || !m_bvh)
        return;
    try {
        const std::filesystem::path folder = cglib::default_output_dir();
        std::filesystem::create_directories(folder);
        const std::string name = "viewer_" + jobs::inspection_name(*m_pixel);
        if (const Image* shown = picture())
            shown->save((folder / (name + ".png")).string());
        std::ofstream text(folder / (name + ".txt"), std::ios::binary);
        text << jobs::inspection_text(*m_trace, *m_bvh,
            { jobs::format(
                "pixel (%d, %d), step %d of %zu shown", m_pixel->x, m_pixel->y, m_step + 1, m_trace->steps.size()) });
        if (!text)
            throw std::runtime_error((folder / (name + ".txt")).string() + ": cannot write");
        m_save_message = "saved " + (folder / name).string() + ".png and .txt";
    } catch (const std::exception& e) {
        m_save_message = e.what();
    }
}

} // namespace cglib::gui
