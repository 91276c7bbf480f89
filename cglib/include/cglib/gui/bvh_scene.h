/// \file
/// The viewer's *BVH* scene (sheet task 2): a glTF scene ray cast through its BVH by the
/// framework's renderer (the same one `cg --bvh` uses), in the modes Shaded, Normals,
/// *BVH Intersection Time* and *AABB Intersection Count*, with a camera to steer. Loading,
/// building and rendering run in the background; renders are progressive (coarse blocks
/// first, then every pixel) and restart at once when the camera moves.
#pragma once

#include <cglib/core/image.h>
#include <cglib/gui/background_worker.h>
#include <cglib/gui/bvh_cost_panel.h>
#include <cglib/gui/scene.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/bvh_statistics.h>
#include <cglib/rt/camera.h>
#include <cglib/rt/renderer.h>

#include <glm/vec3.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace cglib::gui {

/// The BVH scene.
class BvhScene final : public Scene
{
public:
    /// The ids of the *Image* selector: the render modes' file names ("shaded", "normals",
    /// "intersection_time", "aabb_intersection_count"), as `cg --bvh` names its files.
    static std::vector<std::string> image_ids();

    /// Throws `std::invalid_argument` as `jobs::check_bvh_options` does. A resolution of
    /// 0 x 0 renders at the picture area's size.
    BvhScene(const jobs::BvhOptions& options, const SceneContext& context);
    /// Stops a running render and waits for the background thread.
    ~BvhScene() override;

    std::vector<ImageChoice> images() const override;
    int selected_image() const override { return m_selected; }
    void select_image(int index) override;
    void update() override;
    void draw_panel() override;
    const Image* picture() const override { return m_shown.get(); }
    std::uint64_t picture_version() const override { return m_shown_version; }
    std::optional<PictureChange> picture_change() const override { return m_shown_change; }
    bool picture_complete() const override { return m_complete; }
    SceneStatus status() const override;
    std::size_t memory_bytes() const override;
    void set_picture_area(int width, int height) override;
    bool handle_picture_input(const PictureInput& input) override;

    /// What the shown picture was rendered from, for drawings over it (bvh_inspector.h);
    /// before a picture is shown, what the next one will be rendered from.
    struct ShownRender {
        std::shared_ptr<const BVH> bvh; ///< the current BVH; null while none is built
        jobs::BvhConfig config; ///< the BVH's configuration
        bool shown = false; ///< a picture is shown
        bool current = false; ///< ... and it was rendered with `bvh`
        std::optional<CameraView> camera; ///< none before the scene is loaded
        int width = 0, height = 0; ///< of the render (a heatmap's legend lies below)
        RenderMode mode = RenderMode::Shaded;
        std::string error; ///< the scene's failure, as `status()` tells it
    };
    /// Called on the UI thread after `update()`.
    ShownRender shown_render() const;

private:
    /// Everything a finished picture depends on.
    struct RenderKey {
        CameraView camera;
        int width = 0, height = 0;
        RenderMode mode = RenderMode::Shaded;
        float exposure = 1.0f;
        std::uint64_t bvh_generation = 0;
        bool operator==(const RenderKey& o) const
        {
            return camera == o.camera && width == o.width && height == o.height && mode == o.mode
                && exposure == o.exposure && bvh_generation == o.bvh_generation;
        }
        bool operator!=(const RenderKey& o) const { return !(*this == o); }
    };

    void pump(const std::atomic<bool>& cancelled);
    enum class PassResult { Done, Stopped, Failed };
    PassResult render_pass(const RenderKey& key, int pixel_block, std::unique_lock<std::mutex>& lock);
    RenderKey wanted_key() const; // under m_mutex
    void reset_camera();
    void save_picture();

    SceneContext m_context;
    std::string m_scene_path;
    int m_fixed_width, m_fixed_height;
    int m_selected = 0;
    std::optional<CameraView> m_start_camera; // from the options

    // The UI's settings, copied into m_wanted under m_mutex by update().
    jobs::BvhConfig m_config;
    float m_exposure;
    int m_threads;
    CameraView m_camera;
    bool m_camera_set = false; // false until the scene is loaded and the camera chosen (under m_mutex)
    int m_area_width = 640, m_area_height = 480;
    std::string m_save_message;

    // Shared with the background thread, under m_mutex.
    mutable std::mutex m_mutex;
    RenderKey m_wanted;
    jobs::BvhConfig m_wanted_config;
    int m_wanted_threads = 0;
    std::shared_ptr<const TriangleSoup> m_soup; // the loaded scene's triangles
    std::optional<CameraView> m_initial_camera; // the given, the file's or a framing one; set on load
    std::string m_error;
    std::shared_ptr<const BVH> m_bvh;
    jobs::BvhConfig m_bvh_config;
    BvhStatistics m_bvh_statistics;
    double m_build_seconds = 0.0;
    std::uint64_t m_bvh_generation = 0;
    std::optional<RenderKey> m_done_key; // the key of the finished (fine) picture
    std::shared_ptr<const Image> m_latest; // the newest picture to show
    RenderKey m_latest_key; // ... and what it was rendered from
    std::uint64_t m_latest_version = 0;
    bool m_latest_final = false;
    RenderControl* m_active_control = nullptr;
    RenderKey m_active_key;
    float m_scene_size = 1.0f; // diagonal of the scene's bounds, for the fly speed
    RenderStatistics m_last_render;
    double m_load_seconds = 0.0;
    bool m_pump_active = false;
    bool m_quit = false;
    std::string m_activity;
    // A colour render's finished tiles, copied here as they finish (under m_mutex), and the
    // rows [m_dirty_first, m_dirty_end) they changed since the UI last took them.
    Image m_live;
    bool m_live_dirty = false;
    int m_dirty_first = 0, m_dirty_end = 0;

    // The background thread's own: the frame renders go into, kept between passes so the
    // fine pass starts on top of the coarse one.
    Frame m_frame;

    // The UI thread's own: the picture shown, and the UI's copy of m_live, brought up to
    // date row by row while it is shown.
    std::shared_ptr<const Image> m_shown;
    RenderKey m_shown_key; // what m_shown was rendered from
    std::uint64_t m_shown_version = 0;
    std::optional<PictureChange> m_shown_change;
    std::uint64_t m_taken_version = 0;
    bool m_complete = false;
    std::shared_ptr<Image> m_live_shown;

    BvhCostPanel m_cost_panel; // the panel's trade-off section, measured on a worker of its own

    BackgroundWorker m_worker; // last: destroyed (joined) first, while the rest still exists
};

} // namespace cglib::gui
