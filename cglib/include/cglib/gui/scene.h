/// \file
/// `Scene`: what the viewer shows under one entry of its *Scene* selector (Gauss, BVH,
/// Fourier). A scene owns its data and its background work; the viewer only displays its
/// picture, draws its panel and forwards input. The viewer calls every member on its UI
/// thread.
#pragma once

#include <cglib/core/image.h>

#include <glm/vec2.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cglib::gui {

/// One entry of a scene's *Image* selector.
struct ImageChoice {
    std::string id; ///< the name `--image` takes, e.g. "sigma5_9x9_2d"
    std::string label; ///< what the selector shows, e.g. "2D: sigma 5, 9x9"
};

/// Mouse and keyboard state over the picture area, for scenes that steer with it (the BVH
/// camera). Positions are in framebuffer pixels from the picture area's top-left corner.
struct PictureInput {
    glm::vec2 cursor { 0.0f };
    glm::vec2 cursor_delta { 0.0f }; ///< movement since the last frame
    /// The pixel of the shown picture under the cursor (the view may be zoomed and panned).
    std::optional<glm::ivec2> pixel;
    float wheel = 0.0f; ///< wheel steps this frame, positive away from the user
    bool left_down = false, right_down = false, middle_down = false;
    /// Is the key with this GLFW key code held down (only while the picture has the focus)?
    std::function<bool(int key)> key_down;
    double frame_seconds = 0.0; ///< time since the last frame
};

/// What a scene is doing in the background, for the viewer's progress indicator.
struct SceneStatus {
    bool busy = false; ///< work runs or waits
    float progress = -1.f; ///< in [0, 1], or negative when unknown
    std::string activity; ///< what runs now, e.g. "filtering 2D, sigma 10, 49x49"
    std::string error; ///< the last failure the user should see (a file and its problem)
    /// The picture changes from frame to frame without background work (a playback): the
    /// viewer draws continuously, at about 60 frames per second, while this is true.
    bool animating = false;
};

/// How a picture differs from an earlier version of it: only in rows [first_row, end_row).
struct PictureChange {
    std::uint64_t since_version = 0; ///< the earlier `picture_version()`
    int first_row = 0, end_row = 0;
};

/// A scene of the viewer. It is made when the user first chooses it and kept afterwards, so
/// that switching back is instant; its destructor stops its background work.
class Scene
{
public:
    virtual ~Scene() = default;

    /// The entries of the *Image* selector, in the order shown.
    virtual std::vector<ImageChoice> images() const = 0;
    /// The index of the shown entry of `images()`.
    virtual int selected_image() const = 0;
    /// Shows entry `index` of `images()` (ignored when out of range).
    virtual void select_image(int index) = 0;

    /// Called once per frame before drawing: takes over finished background results.
    virtual void update() = 0;
    /// Draws the scene's controls and statistics into the viewer's panel (Dear ImGui).
    virtual void draw_panel() = 0;

    /// The picture to show now (null while none is ready), in linear light.
    virtual const Image* picture() const = 0;
    /// Changes whenever the pixels or the size of `picture()` change.
    virtual std::uint64_t picture_version() const = 0;
    /// If `picture()` is the same image as at an earlier version and differs from it only
    /// in some rows: which (the viewer then converts and uploads just these). None: any
    /// pixel may have changed.
    virtual std::optional<PictureChange> picture_change() const { return std::nullopt; }
    /// True when `picture()` is the final result of the current settings (nothing pending).
    virtual bool picture_complete() const = 0;

    /// What runs in the background, and the last error.
    virtual SceneStatus status() const = 0;
    /// The bytes of pixel, mesh and acceleration data the scene holds now.
    virtual std::size_t memory_bytes() const = 0;

    /// Tells the scene the size of the picture area in framebuffer pixels (renderers render
    /// at that size; image scenes ignore it).
    virtual void set_picture_area(int /*width*/, int /*height*/) { }
    /// Input over the picture area; returns true if the scene used it (then the viewer does
    /// not zoom or pan with it).
    virtual bool handle_picture_input(const PictureInput& /*input*/) { return false; }
};

/// What the viewer hands to a scene it makes.
struct SceneContext {
    /// Wakes the viewer's event loop; thread-safe. Background jobs call it when they finish
    /// something worth showing.
    std::function<void()> wake;
};

} // namespace cglib::gui
