/// \file
/// `ImageView`: an image on screen pixel-exact, with zoom, pan and the pixel under the
/// cursor. Needs a current OpenGL 3.3 core context for its whole life.
#pragma once

#include <cglib/core/image.h>
#include <cglib/core/srgb8.h>
#include <cglib/gui/scene.h>

#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>

namespace cglib::gui {

/// A rectangle of the framebuffer in pixels, `x` to the right and `y` down from the
/// framebuffer's top-left corner.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
};

/// Shows an `Image` as the 8-bit sRGB bytes of its PNG file (`to_srgb8`): at zoom 1 every
/// image pixel covers exactly one framebuffer pixel, whatever the image's width. Zoom
/// levels are 1/16 ... 1/2 and 1 ... 32; positions are whole framebuffer pixels.
/// Coordinates named "area" are framebuffer pixels from the area's top-left corner.
class ImageView
{
public:
    /// Creates the texture and the shader (needs a current context).
    ImageView();
    /// Frees them (needs the same context, still current).
    ~ImageView();
    ImageView(const ImageView&) = delete;
    ImageView& operator=(const ImageView&) = delete;

    /// Shows `image` (null: nothing). The pixels are converted and uploaded only when
    /// `version` or the image changes; only the rows of `change` when it says how `image`
    /// differs from the version shown. A first image, or one of another size, is placed by
    /// `reset` unless the user has zoomed or panned.
    void show(const Image* image, std::uint64_t version, const std::optional<PictureChange>& change = std::nullopt);
    /// Draws into `area`; `framebuffer_height` converts to OpenGL's bottom-up rows.
    void draw(const PixelRect& area, int framebuffer_height);

    /// Zooms `steps` levels in (negative: out), keeping the image point under `around` fixed.
    void zoom_by(int steps, glm::vec2 around);
    /// Moves the image by `delta` framebuffer pixels.
    void pan(glm::vec2 delta);
    /// Zoom 1, centred, or the largest level that fits when zoom 1 does not.
    void reset();
    /// Zoom 1, centred, even when the image is larger than the area.
    void actual_size();

    /// The zoom factor: framebuffer pixels per image pixel.
    float zoom() const;
    /// The image pixel under an area position, if the image is there.
    std::optional<glm::ivec2> pixel_at(glm::vec2 area_position) const;
    /// The image shown (null if none).
    const Image* image() const { return m_image; }

private:
    void place(bool fit);

    unsigned m_texture = 0, m_program = 0, m_vertex_array = 0;
    int m_uniform_area = -1, m_uniform_offset = -1, m_uniform_zoom = -1, m_uniform_size = -1,
        m_uniform_framebuffer_height = -1, m_uniform_image = -1;
    const Image* m_image = nullptr;
    std::uint64_t m_version = 0;
    int m_texture_width = 0, m_texture_height = 0;
    Srgb8Image m_bytes;
    PixelRect m_area;
    int m_zoom_level = 0; // index into the zoom table, set by place()
    glm::vec2 m_offset { 0.0f }; // image top-left in area coordinates
    bool m_user_moved = false;
    bool m_placed = false;
};

} // namespace cglib::gui
