#include <cglib/rt/camera.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cglib {
namespace {

constexpr double pi = 3.14159265358979323846;

bool finite(const glm::vec3& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void check_resolution(int width, int height)
{
    if (width < 1 || height < 1)
        throw std::invalid_argument(
            "camera: resolution must be at least 1x1, got " + std::to_string(width) + "x" + std::to_string(height));
}

} // namespace

Camera::Camera(const CameraView& view, int width, int height)
    : Camera(view.eye, view.target, view.up, view.vertical_fov_degrees, width, height)
{
}

Camera::Camera(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up, float vertical_fov_degrees,
    int width, int height)
    : m_eye(eye)
    , m_target(target)
    , m_up(up)
    , m_vertical_fov_degrees(vertical_fov_degrees)
    , m_width(width)
    , m_height(height)
{
    if (!finite(eye) || !finite(target) || !finite(up))
        throw std::invalid_argument("camera: eye, target and up must be finite");
    check_resolution(width, height);
    if (!(vertical_fov_degrees > 0.0f && vertical_fov_degrees < 180.0f))
        throw std::invalid_argument(
            "camera: vertical field of view must be in (0, 180) degrees, got " + std::to_string(vertical_fov_degrees));
    // Double precision: an eye and target far from the origin but close together must still
    // give a clean direction.
    const glm::dvec3 forward = glm::dvec3(target) - glm::dvec3(eye);
    const double distance = glm::length(forward);
    if (!(distance > 0.0) || !std::isfinite(distance))
        throw std::invalid_argument("camera: eye and target must differ");
    const glm::dvec3 f = forward / distance;
    const glm::dvec3 side = glm::cross(f, glm::dvec3(up));
    const double side_length = glm::length(side);
    if (!(side_length > 1e-9 * glm::length(glm::dvec3(up))) || !(side_length > 0.0))
        throw std::invalid_argument("camera: up must not be zero or parallel to the viewing direction");
    const glm::dvec3 r = side / side_length;
    const glm::dvec3 u = glm::cross(r, f);

    const double half_height = std::tan(0.5 * vertical_fov_degrees * pi / 180.0);
    const double half_width = half_height * width / height;
    m_forward = glm::vec3(f);
    m_right = glm::vec3(r * half_width);
    m_down = glm::vec3(-u * half_height);
}

Camera Camera::framing(const glm::vec3& bounds_min, const glm::vec3& bounds_max, int width, int height)
{
    if (!finite(bounds_min) || !finite(bounds_max))
        throw std::invalid_argument("camera: bounds to frame must be finite");
    check_resolution(width, height);
    glm::dvec3 lo = bounds_min, hi = bounds_max;
    if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z)
        lo = hi = glm::dvec3(0.0);
    const glm::dvec3 centre = 0.5 * (lo + hi);
    double radius = 0.5 * glm::length(hi - lo);
    if (!(radius > 0.0))
        radius = std::sqrt(3.0) / 2.0;

    constexpr float fov = 45.0f;
    const double half_vertical = 0.5 * fov * pi / 180.0;
    const double half_horizontal = std::atan(std::tan(half_vertical) * width / height);
    // The bounding sphere touches the narrower side of the view cone.
    const double distance = radius / std::sin(std::min(half_vertical, half_horizontal));
    const glm::dvec3 direction = glm::normalize(glm::dvec3(0.35, 0.45, 1.0));
    const glm::dvec3 eye = centre + distance * direction;
    return Camera(glm::vec3(eye), glm::vec3(centre), glm::vec3(0.0f, 1.0f, 0.0f), fov, width, height);
}

Ray Camera::ray(float x, float y) const
{
    const float sx = 2.0f * x / static_cast<float>(m_width) - 1.0f;
    const float sy = 2.0f * y / static_cast<float>(m_height) - 1.0f;
    Ray ray;
    ray.origin = m_eye;
    ray.direction = glm::normalize(m_forward + sx * m_right + sy * m_down);
    return ray;
}

glm::vec3 Camera::project(const glm::vec3& point) const
{
    // `ray` points along forward + sx right + sy down, whose three parts are orthogonal, so
    // the point's offset from the eye splits into them by dot products. In double, so that
    // points far off the image's centre keep their precision.
    const glm::dvec3 d = glm::dvec3(point) - glm::dvec3(m_eye);
    const glm::dvec3 forward(m_forward), right(m_right), down(m_down);
    const double z = glm::dot(d, forward);
    const double sx = glm::dot(d, right) / (z * glm::dot(right, right));
    const double sy = glm::dot(d, down) / (z * glm::dot(down, down));
    return glm::vec3(static_cast<float>((sx + 1.0) * 0.5 * m_width), static_cast<float>((sy + 1.0) * 0.5 * m_height),
        static_cast<float>(z));
}

} // namespace cglib
