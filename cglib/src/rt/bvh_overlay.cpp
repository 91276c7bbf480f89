// Drawings over a rendered picture (see bvh_overlay.h). Sections: the overlay · drawing
// primitives · the inspector's and explorer's pictures
#include <cglib/rt/bvh_overlay.h>

#include <cglib/core/colormap.h>
#include <cglib/core/srgb8.h>
#include <cglib/rt/bvh_topology.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>

namespace cglib {

// =========================================================================================
// The overlay
// =========================================================================================

Overlay::Overlay(int width, int height)
    : m_layer(width, height)
{
}

void Overlay::clear()
{
    if (m_end_row > m_first_row) {
        const std::size_t width = static_cast<std::size_t>(m_layer.width());
        std::fill(m_layer.pixels().begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(m_first_row) * width),
            m_layer.pixels().begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(m_end_row) * width),
            glm::vec4(0.0f));
    }
    m_first_row = m_end_row = 0;
}

void Overlay::copy_from(const Overlay& other)
{
    if (other.width() != width() || other.height() != height())
        throw std::invalid_argument("Overlay::copy_from: the layers differ in size");
    clear();
    const std::size_t w = static_cast<std::size_t>(width());
    const auto from = other.m_layer.pixels().begin();
    std::copy(from + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(other.m_first_row) * w),
        from + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(other.m_end_row) * w),
        m_layer.pixels().begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(other.m_first_row) * w));
    m_first_row = other.m_first_row;
    m_end_row = other.m_end_row;
}

void Overlay::paint(int x, int y, const glm::vec3& colour, float alpha)
{
    if (static_cast<unsigned>(x) >= static_cast<unsigned>(m_layer.width())
        || static_cast<unsigned>(y) >= static_cast<unsigned>(m_layer.height()))
        return;
    glm::vec4& p = m_layer.pixel(x, y);
    p = glm::vec4(colour * alpha, alpha) + p * (1.0f - alpha);
    if (m_end_row <= m_first_row) {
        m_first_row = y;
        m_end_row = y + 1;
    } else {
        m_first_row = std::min(m_first_row, y);
        m_end_row = std::max(m_end_row, y + 1);
    }
}

void composite(const Overlay& overlay, Image& picture, int first_row, int end_row)
{
    const int width = std::min(overlay.width(), picture.width());
    first_row = std::max({ first_row, overlay.first_row(), 0 });
    end_row = std::min({ end_row, overlay.end_row(), picture.height(), overlay.height() });
    for (int y = first_row; y < end_row; ++y) {
        const glm::vec4* layer = &overlay.layer().pixel(0, y);
        glm::vec4* out = &picture.pixel(0, y);
        for (int x = 0; x < width; ++x) {
            const glm::vec4& l = layer[x];
            if (l.a == 0.0f)
                continue;
            out[x] = glm::vec4(glm::vec3(l) + glm::vec3(out[x]) * (1.0f - l.a), out[x].a);
        }
    }
}

void composite(const Overlay& overlay, Image& picture)
{
    composite(overlay, picture, 0, picture.height());
}

// =========================================================================================
// Drawing primitives
// =========================================================================================

namespace {

// Cuts the segment a + s (b - a), s in [0, 1], to the rectangle [lo, hi] (Liang and Barsky
// 1984); false if nothing is left.
bool clip_to_rectangle(glm::dvec2& a, glm::dvec2& b, const glm::dvec2& lo, const glm::dvec2& hi)
{
    double s0 = 0.0, s1 = 1.0;
    const glm::dvec2 d = b - a;
    const double p[4] = { -d.x, d.x, -d.y, d.y };
    const double q[4] = { a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y };
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0)
                return false;
            continue;
        }
        const double s = q[i] / p[i];
        if (p[i] < 0.0)
            s0 = std::max(s0, s);
        else
            s1 = std::min(s1, s);
        if (s0 > s1)
            return false;
    }
    const glm::dvec2 start = a + s0 * d, end = a + s1 * d;
    a = start;
    b = end;
    return true;
}

void paint_brush(Overlay& overlay, int x, int y, const glm::vec3& colour, int thickness)
{
    const int lo = -(thickness - 1) / 2, hi = thickness / 2;
    for (int dy = lo; dy <= hi; ++dy)
        for (int dx = lo; dx <= hi; ++dx)
            overlay.paint(x + dx, y + dy, colour);
}

bool finite(const glm::vec3& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The depth below which a point counts as behind the eye, for a segment whose ends lie at
// depths za and zb: a small part of their depths, so that a box around the eye is cut
// close to it and its projected ends stay far from overflowing.
double near_depth(double za, double zb)
{
    return 1e-4 * std::max(std::abs(za), std::abs(zb));
}

} // namespace

void draw_line(Overlay& overlay, glm::vec2 a, glm::vec2 b, const glm::vec3& colour, int thickness)
{
    if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y)))
        return;
    thickness = std::clamp(thickness, 1, 5);
    glm::dvec2 p(a), q(b);
    // Pixel (i, j) covers [i, i + 1) x [j, j + 1); the margin keeps the brush's reach.
    const double margin = thickness;
    if (!clip_to_rectangle(p, q, glm::dvec2(-margin), glm::dvec2(overlay.width() + margin, overlay.height() + margin)))
        return;
    int x0 = static_cast<int>(std::floor(p.x)), y0 = static_cast<int>(std::floor(p.y));
    const int x1 = static_cast<int>(std::floor(q.x)), y1 = static_cast<int>(std::floor(q.y));
    // Bresenham's line between the two end pixels.
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int error = dx + dy;
    for (;;) {
        paint_brush(overlay, x0, y0, colour, thickness);
        if (x0 == x1 && y0 == y1)
            break;
        const int e2 = 2 * error;
        if (e2 >= dy) {
            error += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            error += dx;
            y0 += sy;
        }
    }
}

void draw_segment(Overlay& overlay, const Camera& camera, const glm::vec3& a, const glm::vec3& b,
    const glm::vec3& colour, int thickness)
{
    if (!finite(a) || !finite(b))
        return;
    glm::vec3 pa = camera.project(a), pb = camera.project(b);
    const double near = near_depth(pa.z, pb.z);
    if (!(near > 0.0) || (pa.z < near && pb.z < near))
        return;
    // The part in front of the plane at depth `near`: depth is an affine function along
    // the segment, so the cut lies where it reaches `near`.
    if (pa.z < near)
        pa = camera.project(a + float((near - pa.z) / (double(pb.z) - pa.z)) * (b - a));
    else if (pb.z < near)
        pb = camera.project(b + float((near - pb.z) / (double(pa.z) - pb.z)) * (a - b));
    if (!(pa.z > 0.0f && pb.z > 0.0f))
        return; // rounding put the cut behind the eye
    draw_line(overlay, glm::vec2(pa), glm::vec2(pb), colour, thickness);
}

void draw_box(Overlay& overlay, const Camera& camera, const AABB& box, const glm::vec3& colour, int thickness)
{
    if (box.empty())
        return;
    glm::vec3 corner[8];
    for (int i = 0; i < 8; ++i)
        corner[i]
            = glm::vec3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z);
    // The edges join corners that differ in one coordinate (one bit of their number).
    for (int i = 0; i < 8; ++i)
        for (const int bit : { 1, 2, 4 })
            if (!(i & bit))
                draw_segment(overlay, camera, corner[i], corner[i | bit], colour, thickness);
}

void draw_triangle(Overlay& overlay, const Camera& camera, const glm::vec3& v0, const glm::vec3& v1,
    const glm::vec3& v2, const glm::vec3& colour, float fill)
{
    if (fill > 0.0f && finite(v0) && finite(v1) && finite(v2)) {
        const glm::vec3 p[3] = { camera.project(v0), camera.project(v1), camera.project(v2) };
        const double near = near_depth(p[0].z, std::max(p[1].z, p[2].z));
        if (p[0].z > near && p[1].z > near && p[2].z > near) {
            const auto edge = [](const glm::vec3& a, const glm::vec3& b, double x, double y) {
                return (double(b.x) - a.x) * (y - a.y) - (double(b.y) - a.y) * (x - a.x);
            };
            const double area = edge(p[0], p[1], p[2].x, p[2].y);
            const int x_lo = std::max(0, static_cast<int>(std::floor(std::min({ p[0].x, p[1].x, p[2].x }))));
            const int x_hi
                = std::min(overlay.width() - 1, static_cast<int>(std::floor(std::max({ p[0].x, p[1].x, p[2].x }))));
            const int y_lo = std::max(0, static_cast<int>(std::floor(std::min({ p[0].y, p[1].y, p[2].y }))));
            const int y_hi
                = std::min(overlay.height() - 1, static_cast<int>(std::floor(std::max({ p[0].y, p[1].y, p[2].y }))));
            if (area != 0.0)
                for (int y = y_lo; y <= y_hi; ++y)
                    for (int x = x_lo; x <= x_hi; ++x) {
                        // The pixel centre inside all three edges, for either winding.
                        const double cx = x + 0.5, cy = y + 0.5;
                        const double e0 = edge(p[1], p[2], cx, cy) * area, e1 = edge(p[2], p[0], cx, cy) * area,
                                     e2 = edge(p[0], p[1], cx, cy) * area;
                        if (e0 >= 0.0 && e1 >= 0.0 && e2 >= 0.0)
                            overlay.paint(x, y, colour, fill);
                    }
        }
    }
    draw_segment(overlay, camera, v0, v1, colour);
    draw_segment(overlay, camera, v1, v2, colour);
    draw_segment(overlay, camera, v2, v0, colour);
}

void draw_marker(Overlay& overlay, const Camera& camera, const glm::vec3& point, const glm::vec3& colour)
{
    if (!finite(point))
        return;
    const glm::vec3 p = camera.project(point);
    if (!(p.z > 0.0f) || !std::isfinite(p.x) || !std::isfinite(p.y))
        return;
    const glm::vec2 c(std::floor(p.x) + 0.5f, std::floor(p.y) + 0.5f);
    const float arm = 6.0f;
    for (const auto& [width, shade] : { std::pair<int, glm::vec3> { 3, glm::vec3(0.0f) }, { 1, colour } }) {
        draw_line(overlay, c - glm::vec2(arm, 0.0f), c + glm::vec2(arm, 0.0f), shade, width);
        draw_line(overlay, c - glm::vec2(0.0f, arm), c + glm::vec2(0.0f, arm), shade, width);
    }
}

// =========================================================================================
// The inspector's and explorer's pictures
// =========================================================================================

namespace {

glm::vec3 from_srgb(int r, int g, int b)
{
    return glm::vec3(
        srgb8_to_linear(std::uint8_t(r)), srgb8_to_linear(std::uint8_t(g)), srgb8_to_linear(std::uint8_t(b)));
}

} // namespace

glm::vec3 depth_colour(int depth)
{
    // Eight hues that stay apart from each other and from the shaded scene's greys.
    static const glm::vec3 palette[8]
        = { from_srgb(255, 90, 54), from_srgb(255, 210, 60), from_srgb(90, 210, 90), from_srgb(60, 200, 255),
              from_srgb(110, 130, 255), from_srgb(190, 100, 255), from_srgb(255, 100, 200), from_srgb(235, 235, 235) };
    return palette[static_cast<std::size_t>(((depth % 8) + 8) % 8)];
}

glm::vec3 scale_colour(float value)
{
    const float v = std::isfinite(value) ? std::clamp(value, 0.0f, 1.0f) : 0.0f;
    return inferno(0.3f + 0.7f * v);
}

void draw_trace(Overlay& overlay, const Camera& camera, const BVH& bvh, const BvhTrace& trace, int last_step)
{
    if (last_step < 0 || trace.steps.empty())
        return;
    const int end = std::min(last_step, static_cast<int>(trace.steps.size()) - 1);
    const glm::vec3 grey = from_srgb(150, 150, 150), tested = from_srgb(80, 230, 230), hit = from_srgb(255, 255, 255);
    const auto node_box = [&](int node) -> const AABB& { return bvh.nodes.at(static_cast<std::size_t>(node)).aabb; };
    const auto leaf_triangles = [&](int node, const glm::vec3& colour, float fill) {
        const BVH::Node& leaf = bvh.nodes.at(static_cast<std::size_t>(node));
        for (int i = leaf.triangle_idx; i < leaf.triangle_idx + leaf.num_triangles; ++i) {
            const BVH::LeafTriangle& t = bvh.leaf_triangles()[static_cast<std::size_t>(i)];
            draw_triangle(overlay, camera, t.v0, t.v1, t.v2, colour, fill);
        }
    };
    for (int i = 0; i <= end; ++i) {
        const TraceStep& step = trace.steps[static_cast<std::size_t>(i)];
        const bool current = i == end;
        const int thickness = current ? 3 : 1;
        switch (step.kind) {
        case TraceStepKind::RootTest:
            if (current)
                draw_box(overlay, camera, node_box(step.node), depth_colour(0), thickness);
            break;
        case TraceStepKind::Enter:
            draw_box(overlay, camera, node_box(step.node), depth_colour(step.depth), thickness);
            break;
        case TraceStepKind::Skip:
            draw_box(overlay, camera, node_box(step.node), grey, thickness);
            break;
        case TraceStepKind::Children:
            if (current) {
                const BVH::Node& node = bvh.nodes.at(static_cast<std::size_t>(step.node));
                if (step.left.hit)
                    draw_box(overlay, camera, node_box(node.left), depth_colour(step.depth + 1), 2);
                if (step.right.hit)
                    draw_box(overlay, camera, node_box(node.right), depth_colour(step.depth + 1), 2);
            }
            break;
        case TraceStepKind::Leaf:
            if (step.node >= 0)
                leaf_triangles(step.node, tested, current ? 0.3f : 0.0f);
            break;
        case TraceStepKind::Hit:
            if (step.best_triangle >= 0 && static_cast<std::size_t>(step.best_triangle) < bvh.soup().num_triangles()) {
                const glm::vec3* v = &bvh.soup().vertices[3 * static_cast<std::size_t>(step.best_triangle)];
                draw_triangle(overlay, camera, v[0], v[1], v[2], hit, current ? 0.6f : 0.35f);
            }
            break;
        case TraceStepKind::Unknown:
            break;
        }
    }
    const TraceStep& last = trace.steps[static_cast<std::size_t>(end)];
    if (std::isfinite(last.best_t))
        draw_marker(overlay, camera, trace.ray.origin + last.best_t * trace.ray.direction, hit);
}

void draw_nodes(Overlay& overlay, const Camera& camera, const BVH& bvh, const std::vector<int>& nodes,
    const std::function<glm::vec3(int node)>& colour, int selected)
{
    for (const int node : nodes)
        draw_box(overlay, camera, bvh.nodes.at(static_cast<std::size_t>(node)).aabb, colour(node));
    if (selected < 0)
        return;
    const AABB& box = bvh.nodes.at(static_cast<std::size_t>(selected)).aabb;
    draw_box(overlay, camera, box, glm::vec3(1.0f), 3);
    const NodeSplit split = infer_split(bvh, selected);
    if (!split.inner || box.empty())
        return;
    // The rectangle where the plane at `position` along the axis cuts the box.
    const int u = (split.axis + 1) % 3, v = (split.axis + 2) % 3;
    glm::vec3 corner[4];
    for (int i = 0; i < 4; ++i) {
        corner[i][split.axis] = split.position;
        corner[i][u] = (i == 1 || i == 2) ? box.max[u] : box.min[u];
        corner[i][v] = (i >= 2) ? box.max[v] : box.min[v];
    }
    const glm::vec3 plane = from_srgb(255, 60, 220);
    for (int i = 0; i < 4; ++i)
        draw_segment(overlay, camera, corner[i], corner[(i + 1) % 4], plane, 2);
    draw_segment(overlay, camera, corner[0], corner[2], plane, 1);
    draw_segment(overlay, camera, corner[1], corner[3], plane, 1);
}

} // namespace cglib
