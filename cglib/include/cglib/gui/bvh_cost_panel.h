/// \file
/// The BVH panel's live trade-off: for the frame just drawn, histograms of the time per
/// primary ray and of the box tests per ray (Dear ImGui's plot widgets), beside the same
/// numbers for the other builder's tree. That tree is built once, in the background, when
/// the user asks for the comparison, and kept for later frames of the same scene.
#pragma once

#include <cglib/gui/background_worker.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/jobs/bvh_ray_cost.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/camera.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace cglib::gui {

/// `values` counted into `bins` equal bins from 0 to `largest` (> 0); values below 0 go into
/// the first bin, larger ones and NaN into the last (a `bins` below 1 counts as 1). The
/// heights the histogram widget draws.
std::vector<float> histogram(const std::vector<float>& values, int bins, float largest);

/// The builder after `config`'s in the registry (methods.h; the first after the last), with
/// the same intersector and traversal and the default leaf size.
jobs::BvhConfig other_builder(const jobs::BvhConfig& config);

/// The section of the BVH panel. Used on the UI thread; measures on a worker of its own.
class BvhCostPanel
{
public:
    /// `wake` (thread-safe) is called when a measurement is done.
    explicit BvhCostPanel(std::function<void()> wake);
    ~BvhCostPanel();

    /// Draws the section for the frame just drawn: its tree and configuration, and its
    /// camera (none while a frame is still being drawn: the last numbers stay). A frame
    /// other than the last one measured starts a measurement.
    void draw(
        const std::shared_ptr<const BVH>& bvh, const jobs::BvhConfig& config, const std::optional<Camera>& camera);

    /// The bytes of the other builder's tree, while it is kept.
    std::size_t memory_bytes() const;
    /// True while a measurement runs or waits.
    bool busy() const { return m_worker.busy(); }

private:
    struct Measured {
        std::string label; // "median (this frame)"
        jobs::RayCosts costs;
        double build_seconds = 0.0; // the other tree's, 0 for this frame's
    };
    void measure(const std::shared_ptr<const BVH>& bvh, const jobs::BvhConfig& config, const Camera& camera,
        bool compare, const std::atomic<bool>& cancelled);
    void draw_column(const Measured& m, float largest_ns, float largest_tests);

    std::function<void()> m_wake;
    bool m_compare = false; // the user's choice
    // What the last measurement was asked for, to start a new one when the frame changes.
    std::weak_ptr<const BVH> m_asked_bvh; // compared by owner: a new tree never equals a freed one
    std::optional<CameraView> m_asked_camera;
    bool m_asked_compare = false;

    mutable std::mutex m_mutex; // the results and the other tree, shared with the worker
    std::optional<Measured> m_this, m_other;
    std::string m_activity, m_error;
    std::shared_ptr<const BVH> m_other_tree;
    jobs::BvhConfig m_other_config;
    const TriangleSoup* m_other_soup = nullptr;

    BackgroundWorker m_worker; // last: joined first
};

} // namespace cglib::gui
