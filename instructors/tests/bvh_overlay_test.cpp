// The inspector's overlay: projected box corners land on the pixels an independent
// projection gives, boxes around or behind the eye are cut without stray pixels, and the
// overlay is laid over a picture exactly where it is drawn.
#include <cglib/core/image.h>
#include <cglib/rt/bvh_overlay.h>
#include <cglib/rt/camera.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

using cglib::Camera;
using cglib::Overlay;

namespace {

constexpr double pi = 3.14159265358979323846;

// The pixel a point falls on, computed in double from the camera's description alone (eye,
// target, up, field of view), not with Camera; none if behind the eye or off the picture.
std::optional<glm::ivec2> reference_pixel(const cglib::CameraView& view, int width, int height, const glm::vec3& p)
{
    const glm::dvec3 forward = glm::normalize(glm::dvec3(view.target) - glm::dvec3(view.eye));
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(view.up)));
    const glm::dvec3 up = glm::cross(right, forward);
    const glm::dvec3 d = glm::dvec3(p) - glm::dvec3(view.eye);
    const double z = glm::dot(d, forward);
    if (z <= 0.0)
        return std::nullopt;
    const double half_height = std::tan(0.5 * view.vertical_fov_degrees * pi / 180.0);
    const double half_width = half_height * width / height;
    const double x = (glm::dot(d, right) / (z * half_width) + 1.0) * 0.5 * width;
    const double y = (1.0 - glm::dot(d, up) / (z * half_height)) * 0.5 * height;
    if (x < 0.0 || y < 0.0 || x >= width || y >= height)
        return std::nullopt;
    return glm::ivec2(int(std::floor(x)), int(std::floor(y)));
}

bool painted(const Overlay& overlay, int x, int y)
{
    return x >= 0 && y >= 0 && x < overlay.width() && y < overlay.height() && overlay.layer().pixel(x, y).a > 0.0f;
}

// Painted within one pixel of (x, y): the reference and the camera round differently only
// where a corner lies on a pixel's edge.
bool painted_near(const Overlay& overlay, glm::ivec2 p)
{
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (painted(overlay, p.x + dx, p.y + dy))
                return true;
    return false;
}

int painted_count(const Overlay& overlay)
{
    int count = 0;
    for (const glm::vec4& p : overlay.layer().pixels())
        count += p.a > 0.0f;
    return count;
}

} // namespace

TEST(BvhOverlay, ProjectedBoxCornersLandOnTheCameraPixels)
{
    std::mt19937 random(12);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    int corners_seen = 0;
    for (int c = 0; c < 20; ++c) {
        const cglib::CameraView view { { 4.0f * unit(random), 2.0f + unit(random), 6.0f + unit(random) },
            { 0.5f * unit(random), 0.5f * unit(random), 0.0f }, { 0.1f * unit(random), 1.0f, 0.0f },
            40.0f + 20.0f * unit(random) };
        const int width = 200 + c * 7, height = 150 + c * 3;
        const Camera camera(view, width, height);
        for (int b = 0; b < 5; ++b) {
            AABB box;
            box.extend(glm::vec3(unit(random), unit(random), unit(random)) * 2.0f);
            box.extend(glm::vec3(unit(random), unit(random), unit(random)) * 2.0f);
            Overlay overlay(width, height);
            cglib::draw_box(overlay, camera, box, glm::vec3(1.0f));
            for (int i = 0; i < 8; ++i) {
                const glm::vec3 corner(
                    i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z);
                const std::optional<glm::ivec2> pixel = reference_pixel(view, width, height, corner);
                if (!pixel)
                    continue;
                ++corners_seen;
                ASSERT_TRUE(painted_near(overlay, *pixel))
                    << "camera " << c << ", box " << b << ", corner " << i << ": nothing drawn at pixel (" << pixel->x
                    << ", " << pixel->y << ")";
            }
        }
    }
    EXPECT_GT(corners_seen, 300);
}

// A straight edge: every pixel drawn lies within a pixel of the projected segment, and the
// pixels the reference projects its two ends to are drawn.
TEST(BvhOverlay, SegmentIsDrawnAlongItsProjection)
{
    const cglib::CameraView view { { 0.0f, 0.0f, 5.0f }, { 0.0f, 0.0f, 0.0f }, { 0.0f, 1.0f, 0.0f }, 45.0f };
    const Camera camera(view, 320, 240);
    const glm::vec3 a(-1.2f, -0.7f, 0.5f), b(1.1f, 0.9f, -1.5f);
    Overlay overlay(320, 240);
    cglib::draw_segment(overlay, camera, a, b, glm::vec3(1.0f));
    const glm::vec3 pa = camera.project(a), pb = camera.project(b);
    const glm::vec2 d = glm::normalize(glm::vec2(pb) - glm::vec2(pa));
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x) {
            if (!painted(overlay, x, y))
                continue;
            const glm::vec2 q = glm::vec2(float(x) + 0.5f, float(y) + 0.5f) - glm::vec2(pa);
            EXPECT_LE(std::abs(q.x * d.y - q.y * d.x), 1.0f) << "pixel (" << x << ", " << y << ") off the line";
        }
    EXPECT_TRUE(painted_near(overlay, *reference_pixel(view, 320, 240, a)));
    EXPECT_TRUE(painted_near(overlay, *reference_pixel(view, 320, 240, b)));
}

// A box around the eye is drawn (its far edges are in view) without a crash or a stray
// diagonal; a box behind the eye draws nothing.
TEST(BvhOverlay, BoxesAroundAndBehindTheEyeAreCutAtTheEye)
{
    const cglib::CameraView view { { 0.0f, 0.0f, 0.0f }, { 0.0f, 0.0f, -1.0f }, { 0.0f, 1.0f, 0.0f }, 60.0f };
    const Camera camera(view, 300, 200);
    AABB around;
    around.extend(glm::vec3(-3.0f, -2.0f, -4.0f));
    around.extend(glm::vec3(3.0f, 2.0f, 4.0f));
    Overlay overlay(300, 200);
    cglib::draw_box(overlay, camera, around, glm::vec3(1.0f));
    // The far face's corners, and the edges from them towards the eye leave the picture.
    for (const glm::vec3& corner :
        { glm::vec3(-3, -2, -4), glm::vec3(3, -2, -4), glm::vec3(3, 2, -4), glm::vec3(-3, 2, -4) })
        if (const auto pixel = reference_pixel(view, 300, 200, corner)) {
            EXPECT_TRUE(painted_near(overlay, *pixel)) << corner.x << " " << corner.y;
        }
    EXPECT_FALSE(painted(overlay, 150, 100)) << "the centre of the view lies inside the far face";

    AABB behind;
    behind.extend(glm::vec3(-1.0f, -1.0f, 1.0f));
    behind.extend(glm::vec3(1.0f, 1.0f, 3.0f));
    Overlay empty(300, 200);
    cglib::draw_box(empty, camera, behind, glm::vec3(1.0f));
    EXPECT_EQ(painted_count(empty), 0);
    EXPECT_EQ(empty.first_row(), empty.end_row());
}

TEST(BvhOverlay, CompositeCoversOnlyWhatIsDrawn)
{
    Image picture(6, 4);
    for (glm::vec4& p : picture.pixels())
        p = glm::vec4(0.2f, 0.4f, 0.6f, 1.0f);
    Overlay overlay(6, 3); // a picture with a legend strip below the render
    overlay.paint(1, 1, glm::vec3(1.0f, 0.0f, 0.0f));
    overlay.paint(4, 2, glm::vec3(0.0f, 1.0f, 0.0f), 0.5f);
    overlay.paint(9, 9, glm::vec3(1.0f)); // outside: ignored
    EXPECT_EQ(overlay.first_row(), 1);
    EXPECT_EQ(overlay.end_row(), 3);
    cglib::composite(overlay, picture);
    EXPECT_EQ(picture.pixel(1, 1), glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_LT(glm::length(picture.pixel(4, 2) - glm::vec4(0.1f, 0.7f, 0.3f, 1.0f)), 1e-6f)
        << "half green over the picture";
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 6; ++x)
            if (!((x == 1 && y == 1) || (x == 4 && y == 2))) {
                EXPECT_EQ(picture.pixel(x, y), glm::vec4(0.2f, 0.4f, 0.6f, 1.0f)) << x << ", " << y;
            }
    overlay.clear();
    EXPECT_EQ(painted_count(overlay), 0);
}

// The hit point's marker is centred on the pixel the hit projects to.
TEST(BvhOverlay, MarkerIsCentredOnTheProjectedPoint)
{
    const cglib::CameraView view { { 1.0f, 2.0f, 3.0f }, { 0.0f, 0.0f, 0.0f }, { 0.0f, 1.0f, 0.0f }, 50.0f };
    const Camera camera(view, 250, 180);
    const glm::vec3 point(0.3f, -0.2f, 0.1f);
    Overlay overlay(250, 180);
    cglib::draw_marker(overlay, camera, point, glm::vec3(1.0f));
    const glm::ivec2 p = *reference_pixel(view, 250, 180, point);
    EXPECT_TRUE(painted(overlay, p.x, p.y));
    EXPECT_EQ(glm::vec3(overlay.layer().pixel(p.x, p.y)), glm::vec3(1.0f)) << "the cross's colour at its centre";
    for (const glm::ivec2 arm : { glm::ivec2(6, 0), glm::ivec2(-6, 0), glm::ivec2(0, 6), glm::ivec2(0, -6) })
        EXPECT_TRUE(painted(overlay, p.x + arm.x, p.y + arm.y)) << arm.x << ", " << arm.y;
    EXPECT_FALSE(painted(overlay, p.x + 5, p.y + 5)) << "a cross, not a square";
}
