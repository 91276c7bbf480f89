/// \file
/// The interactive viewer: a window with the picture on the left and a Dear ImGui panel on
/// the right, with the *Scene* selector and each scene's *Image* selector and controls
/// (GLFW, OpenGL 3.3 core). `cg` without a batch job calls `run_viewer`.
#pragma once

#include <cglib/gui/bvh_inspector.h>
#include <cglib/gui/bvh_scene.h>
#include <cglib/gui/fourier_scene.h>
#include <cglib/gui/gauss_scene.h>

#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace cglib::gui {

/// Thrown by `run_viewer` when no window can be opened: no display, or no OpenGL 3.3 core
/// context. The message says which, with GLFW's own words.
struct NoDisplayError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// What the viewer starts with.
struct ViewerOptions {
    std::string scene; ///< the scene chosen at start ("Gauss", ...); empty: none yet
    std::string image; ///< the id of its *Image* entry; empty: the scene's first
    std::string screenshot; ///< if set: render until the picture is complete, save the
                            ///< whole framebuffer (top row first) as this PNG, and return
    jobs::GaussOptions gauss; ///< the Gauss scene's start values, as for `cg --gauss`
    jobs::BvhOptions bvh; ///< the BVH scene's, as for `cg --bvh` (0 x 0: the window's size)
    jobs::FourierOptions fourier; ///< the Fourier scene's, as for `cg --fourier`
    int window_width = 1400, window_height = 920; ///< shrunk to the monitor's work area
    long frame_limit = 0; ///< > 0: close after this many frames (benchmarks); 0: no limit
    /// With `bvh.inspect`: play the inspection's steps in a loop, one per frame, from the
    /// start (the benchmark of the inspector's frame rate).
    bool play_inspection = false;
};

/// What a viewer run measured, for benchmarks and the screenshot tests.
struct ViewerReport {
    double seconds_to_first_frame = 0.0; ///< from `run_viewer`'s start to the first frame shown
    long frames = 0; ///< frames drawn
    long busy_frames = 0; ///< ... of which while a scene worked in the background
    double busy_seconds = 0.0; ///< time spent in those
    long progress_frames = 0; ///< ... of which while that work reported progress (a render)
    double progress_seconds = 0.0; ///< time spent in those
    long animation_frames = 0; ///< frames while a scene animated (`SceneStatus::animating`)
    double animation_seconds = 0.0; ///< time spent in those
    /// Processor time the process used for those frames (no background work runs then), a
    /// measure of their cost that other programs on the machine do not change.
    double animation_cpu_seconds = 0.0;
    int framebuffer_width = 0, framebuffer_height = 0;
    int picture_width = 0; ///< the picture area: the framebuffer's left part
    std::map<std::string, std::size_t> scene_memory; ///< bytes each scene held at the end
};

/// The names of the *Scene* selector, in its order.
std::vector<std::string> viewer_scene_names();
/// The ids `ViewerOptions::image` takes for a scene. Throws `std::invalid_argument` for an
/// unknown scene name.
std::vector<std::string> viewer_image_ids(const std::string& scene);

/// The scene name as the *Scene* selector spells it, for a name in any letter case
/// ("bvh" gives "BVH"); a name that is no scene's comes back unchanged.
std::string canonical_scene_name(const std::string& name);
/// The image id of `scene` (a canonical scene name) spelled as `viewer_image_ids` gives it,
/// for an id in any letter case ("Shaded" gives "shaded"); anything else comes back
/// unchanged.
std::string canonical_image_id(const std::string& scene, const std::string& id);

/// Throws `std::invalid_argument` naming the value when `options` names an unknown scene
/// or image, or asks for a screenshot without a scene.
void check_viewer_options(const ViewerOptions& options);

/// Opens the viewer and runs it until the window is closed (or, with a screenshot, until
/// it is saved). Background work is stopped and joined before it returns.
/// Throws `NoDisplayError` without a display or OpenGL 3.3, `std::invalid_argument` as
/// `check_viewer_options` does, and `std::runtime_error` when a screenshot cannot be made
/// (its scene failed, e.g. a bad input file, or the file cannot be written).
ViewerReport run_viewer(const ViewerOptions& options);

} // namespace cglib::gui
