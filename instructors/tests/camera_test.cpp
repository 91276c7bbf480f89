// Camera: rays through the image corners match the field of view; framing sees the box.
#include <cglib/rt/camera.h>

#include <glm/glm.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

constexpr double pi = 3.14159265358979323846;

double angle_degrees(const glm::vec3& a, const glm::vec3& b)
{
    const double c = glm::dot(glm::dvec3(glm::normalize(a)), glm::dvec3(glm::normalize(b)));
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / pi;
}

} // namespace

TEST(Camera, CentreRayLooksAtTheTarget)
{
    const cglib::Camera camera({ 1, 2, 3 }, { 4, -2, 3 }, { 0, 1, 0 }, 60.0f, 320, 200);
    const Ray ray = camera.ray(160.0f, 100.0f);
    EXPECT_EQ(ray.origin, glm::vec3(1, 2, 3));
    EXPECT_NEAR(angle_degrees(ray.direction, glm::vec3(3, -4, 0)), 0.0, 1e-3);
    EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-6);
}

TEST(Camera, EdgeRaysSpanTheFieldOfView)
{
    const float fov = 50.0f;
    const int w = 400, h = 300;
    const cglib::Camera camera({ 0, 0, 0 }, { 0, 0, -1 }, { 0, 1, 0 }, fov, w, h);
    EXPECT_NEAR(
        angle_degrees(camera.ray(w / 2.0f, 0.0f).direction, camera.ray(w / 2.0f, float(h)).direction), fov, 1e-3);
    const double horizontal = 2.0 * std::atan(std::tan(fov / 2.0 * pi / 180.0) * w / h) * 180.0 / pi;
    EXPECT_NEAR(angle_degrees(camera.ray(0.0f, h / 2.0f).direction, camera.ray(float(w), h / 2.0f).direction),
        horizontal, 1e-3);
    // Orientation: image top is +y, image right is +x for a camera looking down -z.
    EXPECT_GT(camera.ray(w / 2.0f, 0.0f).direction.y, 0.0f);
    EXPECT_GT(camera.ray(float(w), h / 2.0f).direction.x, 0.0f);
}

TEST(Camera, FramingSeesEveryCornerOfTheBox)
{
    const glm::vec3 lo(-120, 3, 40), hi(80, 50, 41);
    for (auto [w, h] : { std::pair { 1024, 768 }, std::pair { 200, 800 } }) {
        const cglib::Camera camera = cglib::Camera::framing(lo, hi, w, h);
        const glm::vec3 forward = glm::normalize(camera.target() - camera.eye());
        const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up()));
        const glm::vec3 up = glm::cross(right, forward);
        const double tan_v = std::tan(camera.vertical_fov_degrees() / 2.0 * pi / 180.0), tan_h = tan_v * w / h;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
            const glm::vec3 d = p - camera.eye();
            const double z = glm::dot(d, forward);
            ASSERT_GT(z, 0.0) << "corner " << corner << " behind the camera";
            EXPECT_LE(std::abs(glm::dot(d, right)) / z, tan_h)
                << "corner " << corner << " outside left/right, " << w << "x" << h;
            EXPECT_LE(std::abs(glm::dot(d, up)) / z, tan_v)
                << "corner " << corner << " outside top/bottom, " << w << "x" << h;
        }
    }
}

TEST(Camera, FramingAnEmptyOrPointBoxStillWorks)
{
    const glm::vec3 inf(std::numeric_limits<float>::infinity());
    EXPECT_NO_THROW(cglib::Camera::framing(glm::vec3(1), glm::vec3(-1), 10, 10));
    EXPECT_NO_THROW(cglib::Camera::framing(glm::vec3(5), glm::vec3(5), 10, 10));
    EXPECT_THROW(cglib::Camera::framing(-inf, inf, 10, 10), std::invalid_argument);
}

TEST(Camera, BadParametersAreRejected)
{
    const glm::vec3 o(0), z(0, 0, -1), y(0, 1, 0);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_THROW(cglib::Camera(o, o, y, 45, 10, 10), std::invalid_argument) << "eye == target";
    EXPECT_THROW(cglib::Camera(o, y, y, 45, 10, 10), std::invalid_argument) << "up parallel to view";
    EXPECT_THROW(cglib::Camera(o, z, glm::vec3(0), 45, 10, 10), std::invalid_argument) << "zero up";
    EXPECT_THROW(cglib::Camera(o, z, y, 0, 10, 10), std::invalid_argument);
    EXPECT_THROW(cglib::Camera(o, z, y, 180, 10, 10), std::invalid_argument);
    EXPECT_THROW(cglib::Camera(o, z, y, nan, 10, 10), std::invalid_argument);
    EXPECT_THROW(cglib::Camera(glm::vec3(nan), z, y, 45, 10, 10), std::invalid_argument);
    EXPECT_THROW(cglib::Camera(o, z, y, 45, 0, 10), std::invalid_argument);
    EXPECT_THROW(cglib::Camera(o, z, y, 45, 10, -1), std::invalid_argument);
}

// project is the inverse of ray: the ray through a point's projection passes through the
// point, and the depth is the distance along the viewing direction (checked in double).
TEST(Camera, ProjectIsTheInverseOfRay)
{
    const cglib::Camera camera({ 1.5f, 2.0f, 7.0f }, { -0.5f, 1.0f, 0.25f }, { 0.1f, 1.0f, 0.0f }, 55.0f, 333, 217);
    const glm::dvec3 eye(camera.eye());
    const glm::dvec3 forward = glm::normalize(glm::dvec3(camera.target()) - eye);
    for (int i = 0; i < 200; ++i) {
        // Points spread over the image and beyond its edges, at depths from 0.1 to 100.
        const float x = -100.0f + 533.0f * float(i % 20) / 19.0f, y = -50.0f + 317.0f * float(i / 20) / 9.0f;
        const float t = 0.1f * std::pow(1000.0f, float((i * 7) % 200) / 199.0f);
        const Ray ray = camera.ray(x, y);
        const glm::vec3 point = ray.origin + t * ray.direction;
        const glm::vec3 p = camera.project(point);
        EXPECT_NEAR(p.x, x, 2e-3 * (1.0f + std::abs(x))) << "point " << i;
        EXPECT_NEAR(p.y, y, 2e-3 * (1.0f + std::abs(y))) << "point " << i;
        EXPECT_NEAR(p.z, glm::dot(glm::dvec3(point) - eye, forward), 1e-4 * t) << "point " << i;
    }
    EXPECT_LT(camera.project(camera.eye() - (camera.target() - camera.eye())).z, 0.0f) << "a point behind the eye";
}
