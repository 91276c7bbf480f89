/// \file
/// `BvhInspector`: the viewer's BVH scene with two tools that show why a pixel is slow,
/// drawn over its picture. It wraps a `BvhScene` (which loads, builds and renders, and
/// whose panel comes first) and adds two sections to the panel:
///  - Ray inspector: click a pixel (or start with `--inspect X,Y`). Its ray is traced with
///    the scene's BVH, builder, traversal and intersector, every step recorded
///    (jobs/inspect_job.h); the steps are listed, a slider or the arrow keys step through
///    them, and the picture shows the boxes entered up to the step, the triangles tested
///    and the hit (rt/bvh_overlay.h, the drawing `cg --bvh --inspect` makes too).
///  - BVH explorer: the boxes of all nodes at a depth, or of all leaves, coloured by depth,
///    triangle count or share of the frame's box tests; a selected node's split, triangle
///    count, surface area and SAH cost. A click selects the node under the cursor, the
///    arrow keys go to its parent and children.
/// Both say what is missing when the BVH cannot be built or the traversal throws.
#pragma once

#include <cglib/gui/background_worker.h>
#include <cglib/gui/bvh_scene.h>
#include <cglib/gui/scene.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/rt/bvh_overlay.h>
#include <cglib/rt/bvh_topology.h>
#include <cglib/rt/bvh_trace.h>

#include <glm/vec2.hpp>

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace cglib::gui {

/// The BVH scene with the ray inspector and the BVH explorer.
class BvhInspector final : public Scene
{
public:
    /// As `BvhScene` (throws as it does). With `options.inspect` the inspector opens on that
    /// pixel, showing all steps; `play` then plays the steps in a loop, one per frame, once
    /// the picture is complete.
    BvhInspector(const jobs::BvhOptions& options, const SceneContext& context, bool play = false);
    ~BvhInspector() override;

    std::vector<ImageChoice> images() const override { return m_scene->images(); }
    int selected_image() const override { return m_scene->selected_image(); }
    void select_image(int index) override { m_scene->select_image(index); }
    void update() override;
    void draw_panel() override;
    const Image* picture() const override;
    std::uint64_t picture_version() const override { return m_version; }
    std::optional<PictureChange> picture_change() const override { return m_change; }
    bool picture_complete() const override;
    SceneStatus status() const override;
    std::size_t memory_bytes() const override;
    void set_picture_area(int width, int height) override { m_scene->set_picture_area(width, height); }
    bool handle_picture_input(const PictureInput& input) override;

    // ---- What the panel and the mouse set, for tests and tools ------------------------------

    /// Inspects `pixel`'s ray (none: closes the inspection), showing all steps, as a click does.
    void inspect(std::optional<glm::ivec2> pixel);
    std::optional<glm::ivec2> inspected_pixel() const { return m_pixel; }
    /// The inspected pixel's trace, once made for the picture shown.
    const BvhTrace* trace() const { return m_trace ? &*m_trace : nullptr; }
    /// The step shown (an index into `trace()->steps`), and going to one.
    int step() const { return m_step; }
    void show_step(int step) { set_step(step); }

    /// What the explorer shows.
    enum class ExplorerShows { Nothing, NodesAtDepth, AllLeaves };
    /// How it colours the boxes.
    enum class ExplorerColours { Depth, TriangleCount, BoxTestShare };
    void set_explorer(ExplorerShows shows, int depth, ExplorerColours colours);
    /// A click selects the node under it (true) or inspects the pixel's ray (false).
    void set_click_selects_nodes(bool selects) { m_click_mode = selects ? 1 : 0; }
    /// The selected node (-1: none), and selecting one.
    int selected_node() const { return m_selected; }
    void select_node(int node);

private:
    // Everything the overlay is drawn from; it is redrawn when this changes.
    struct OverlayKey {
        std::uint64_t bvh = 0; // m_bvh_generation; 0: nothing to draw
        CameraView camera;
        int width = 0, height = 0;
        std::uint64_t trace = 0; // m_trace_generation
        int step = 0;
        int show = 0, depth = 0, colour_by = 0, selected = -1;
        std::uint64_t counts = 0; // m_counts_generation
        bool operator==(const OverlayKey& o) const;
    };
    // What a trace or a frame count was made for.
    struct ViewKey {
        std::uint64_t bvh = 0; // m_bvh_generation
        jobs::BvhConfig config;
        CameraView camera;
        int width = 0, height = 0;
        bool operator==(const ViewKey& o) const;
    };

    void take_render();
    void retrace();
    void play(double seconds);
    void update_counts();
    OverlayKey overlay_key() const;
    void redraw_overlay();
    void draw_explorer(const OverlayKey& key);
    void compose();
    void select_node_at(glm::ivec2 pixel);
    int last_step() const;
    void set_step(int step);
    bool key_pressed(const PictureInput& input, int key, bool repeat);
    void draw_inspector_panel();
    void draw_explorer_panel();
    void save_inspection();
    std::optional<ViewKey> view_key() const;

    std::unique_ptr<BvhScene> m_scene;
    SceneContext m_context;
    BvhScene::ShownRender m_render; // as of the last update()
    std::shared_ptr<const BVH> m_bvh; // the BVH m_topology describes
    std::uint64_t m_bvh_generation = 0; // counts the BVHs seen, so that keys never mix them up
    BvhTopology m_topology;

    // The inspector.
    std::optional<glm::ivec2> m_pixel;
    std::optional<ViewKey> m_trace_key;
    std::optional<BvhTrace> m_trace;
    glm::ivec2 m_traced_pixel { 0 };
    std::uint64_t m_trace_generation = 0;
    double m_trace_microseconds = -1.0;
    double m_trace_seconds = 0.0; // the time the recorded trace took
    int m_step = 0; // index into m_trace->steps
    bool m_follow_last = true; // show all steps (as batch mode does) until the user steps
    bool m_playing = false, m_loop = false;
    float m_steps_per_second = 10.0f;
    double m_play_time = 0.0;
    bool m_play_every_frame = false;
    bool m_play_when_complete = false;
    bool m_scroll_to_step = false;
    std::string m_message; // why there is no trace
    std::string m_save_message; // where "save inspection" wrote

    // The explorer.
    int m_click_mode = 0; // 0: a click inspects the pixel's ray, 1: it selects a node
    int m_show = 0; // 0: nothing, 1: the nodes at m_depth, 2: all leaves
    int m_depth = 1;
    int m_colour_by = 0; // 0: depth, 1: triangle count, 2: share of the frame's box tests
    int m_selected = -1;
    int m_shown_boxes = 0;

    // The frame's per-node counts, made on m_counter's thread (under m_counts_mutex).
    mutable std::mutex m_counts_mutex;
    std::optional<ViewKey> m_counts_key, m_counting_key;
    std::shared_ptr<const NodeCounts> m_counts, m_new_counts;
    ViewKey m_new_counts_key;
    std::vector<std::uint64_t> m_subtree_box_tests; // UI thread: sums over subtrees
    std::uint64_t m_counts_generation = 0;
    int m_counts_stride = 1;
    std::string m_counts_error;
    ProgressReporter m_counts_progress;
    bool m_counting = false;

    // The picture: the scene's with the overlay laid over it. The overlay drawn before is
    // kept, so that only the rows that differ are composed, converted and uploaded again.
    Overlay m_overlay, m_previous_overlay;
    // The explorer's boxes, drawn again only when they change (all leaves of a large scene
    // take a tenth of a second), under the trace.
    Overlay m_explorer_layer;
    std::optional<OverlayKey> m_explorer_key;
    std::optional<OverlayKey> m_overlay_key;
    int m_dirty_first = 0, m_dirty_end = 0; // overlay rows changed since composed
    bool m_overlay_dirty = false;
    const Image* m_base = nullptr;
    std::uint64_t m_base_version = 0;
    std::shared_ptr<Image> m_composed;
    bool m_show_composed = false;
    std::uint64_t m_version = 0;
    std::optional<PictureChange> m_change;
    double m_compose_milliseconds = 0.0;

    // Input.
    bool m_left_was_down = false;
    float m_drag = 0.0f;
    std::optional<glm::ivec2> m_press_pixel;
    std::map<int, double> m_key_down_since; // key -> seconds held, for repeats
    std::map<int, bool> m_key_was_down;

    BackgroundWorker m_counter; // last: joined first
};

} // namespace cglib::gui
