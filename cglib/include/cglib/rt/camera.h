/// \file
/// `CameraView` and `Camera`: where a pinhole camera stands and looks, and the camera that
/// turns pixel positions into primary rays.
#pragma once

#include <cglib/rt/ray.h>

#include <glm/vec3.hpp>

namespace cglib {

/// Where a camera stands and looks: position, a point it looks at, the direction that is up
/// in the picture, and the vertical field of view in degrees (full opening angle from the
/// bottom to the top edge). A scene file's camera, the command line's `--camera` and the
/// viewer's steered camera are all one of these.
struct CameraView {
    glm::vec3 eye { 0.0f, 0.0f, 1.0f };
    glm::vec3 target { 0.0f };
    glm::vec3 up { 0.0f, 1.0f, 0.0f };
    float vertical_fov_degrees = 45.0f;

    bool operator==(const CameraView& o) const
    {
        return eye == o.eye && target == o.target && up == o.up && vertical_fov_degrees == o.vertical_fov_degrees;
    }
    bool operator!=(const CameraView& o) const { return !(*this == o); }
};

/// A pinhole camera at `eye` looking at `target`, with `up` pointing up in the picture, a
/// vertical field of view in degrees, and a resolution of `width x height` pixels (square
/// pixels: the horizontal field of view follows from the aspect ratio).
class Camera
{
public:
    /// Throws `std::invalid_argument` unless every number is finite, eye and target differ,
    /// up is not parallel to the viewing direction, the field of view lies in (0, 180)
    /// degrees and the resolution is at least 1 x 1.
    Camera(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up, float vertical_fov_degrees, int width,
        int height);
    /// The camera of `view` at a resolution of `width x height` (checked as above).
    Camera(const CameraView& view, int width, int height);

    /// A camera with a 45 degree field of view, +y up, that sees all of the box
    /// [bounds_min, bounds_max] from above and in front (the +z side, as glTF's front).
    /// An empty box (min > max) or a point frames the unit cube around it.
    /// Throws `std::invalid_argument` for non-finite bounds or a bad resolution.
    static Camera framing(const glm::vec3& bounds_min, const glm::vec3& bounds_max, int width, int height);

    /// The primary ray through the image point (x, y) in pixel units: (0, 0) is the top-left
    /// corner of the image, (width, height) the bottom-right one, (i + 0.5, j + 0.5) the
    /// centre of pixel (i, j). Its origin is the eye, its direction has unit length.
    Ray ray(float x, float y) const;

    /// The inverse of `ray`: the image point (x, y) in pixel units whose ray passes through
    /// `point`, and in z the point's depth along the viewing direction (the distance from
    /// the eye's plane). A point with z <= 0 lies beside or behind the eye; its x and y are
    /// then meaningless.
    glm::vec3 project(const glm::vec3& point) const;

    const glm::vec3& eye() const { return m_eye; }
    const glm::vec3& target() const { return m_target; }
    const glm::vec3& up() const { return m_up; }
    float vertical_fov_degrees() const { return m_vertical_fov_degrees; }
    CameraView view() const { return { m_eye, m_target, m_up, m_vertical_fov_degrees }; }
    int width() const { return m_width; }
    int height() const { return m_height; }

private:
    glm::vec3 m_eye, m_target, m_up;
    float m_vertical_fov_degrees;
    int m_width, m_height;
    // Image-plane basis at distance 1: forward, and right/down scaled to the half extents.
    glm::vec3 m_forward, m_right, m_down;
};

} // namespace cglib
