/// \file
/// Drawings over a rendered picture, in the picture's own pixels: node boxes as projected
/// wireframes, triangles, a hit point, and the ray inspector's and the BVH explorer's
/// pictures made of them. Batch mode (`cg --bvh --inspect`) and the viewer draw with these
/// same functions into an `Overlay` and lay it over the same render with `composite`, so
/// both show the same pixels.
///
/// Points are projected with `Camera::project`; segments are cut at a plane just in front
/// of the eye and at the picture's edges, so boxes around or behind the eye draw correctly.
///
/// Sections: the overlay · drawing primitives · the inspector's and explorer's pictures
#pragma once

#include <cglib/core/image.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/bvh_trace.h>
#include <cglib/rt/camera.h>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <functional>
#include <vector>

namespace cglib {

// ---- the overlay -------------------------------------------------------------------------------

/// A layer of `width x height` pixels to lay over a picture: per pixel a colour in linear
/// light, premultiplied by its coverage, and the coverage in alpha (0: the picture shows).
/// Later drawing goes over earlier drawing.
class Overlay
{
public:
    Overlay() = default;
    /// An empty (transparent) layer.
    Overlay(int width, int height);

    int width() const { return m_layer.width(); }
    int height() const { return m_layer.height(); }
    /// Makes every pixel transparent again.
    void clear();
    /// Makes this layer equal to `other`, which must have the same size (copying only the
    /// rows either has drawn in).
    void copy_from(const Overlay& other);
    /// Paints pixel (x, y) with `colour` (linear RGB) at coverage `alpha` in [0, 1] over what
    /// is there; pixels outside the layer are ignored.
    void paint(int x, int y, const glm::vec3& colour, float alpha = 1.0f);
    /// The rows [first_row(), end_row()) hold everything painted since the last `clear`.
    int first_row() const { return m_first_row; }
    int end_row() const { return m_end_row; }
    /// The premultiplied pixels.
    const Image& layer() const { return m_layer; }

private:
    Image m_layer;
    int m_first_row = 0, m_end_row = 0;
};

/// Lays `overlay` over rows [first_row, end_row) of `picture` (clamped to both): colour =
/// overlay + picture * (1 - coverage). The overlay covers the picture's top-left corner
/// (a heatmap's legend below the render is left alone).
void composite(const Overlay& overlay, Image& picture, int first_row, int end_row);
/// `composite` of every row.
void composite(const Overlay& overlay, Image& picture);

// ---- drawing primitives ----------------------------------------------------------------------

/// A line between two image points (pixel units as `Camera::ray` takes them), `thickness`
/// pixels wide (1 to 5).
void draw_line(Overlay& overlay, glm::vec2 a, glm::vec2 b, const glm::vec3& colour, int thickness = 1);
/// The segment a-b of the scene as `camera` sees it (the part in front of the eye).
void draw_segment(Overlay& overlay, const Camera& camera, const glm::vec3& a, const glm::vec3& b,
    const glm::vec3& colour, int thickness = 1);
/// The twelve edges of `box` (nothing for an empty box).
void draw_box(Overlay& overlay, const Camera& camera, const AABB& box, const glm::vec3& colour, int thickness = 1);
/// The three edges of a triangle, and its inside at coverage `fill` (0: none; the inside
/// is drawn only when the whole triangle lies in front of the eye).
void draw_triangle(Overlay& overlay, const Camera& camera, const glm::vec3& v0, const glm::vec3& v1,
    const glm::vec3& v2, const glm::vec3& colour, float fill = 0.0f);
/// A cross of `colour` with a dark rim at the image position of `point`, if in front.
void draw_marker(Overlay& overlay, const Camera& camera, const glm::vec3& point, const glm::vec3& colour);

// ---- the inspector's and explorer's pictures ---------------------------------------------------

/// The colour of the boxes of nodes at `depth` (a cycle of eight, linear light).
glm::vec3 depth_colour(int depth);
/// The colour of a value in [0, 1] of the explorer's scales (the upper part of inferno,
/// which stays visible over a dark picture).
glm::vec3 scale_colour(float value);

/// The inspector's picture of `trace` up to step `last_step` (all steps if beyond the end;
/// nothing if negative): the boxes of the nodes entered, in the order of the steps and
/// coloured by depth, skipped boxes in grey, the triangles of the leaves tested, the hit
/// triangle filled, and the nearest hit found by then marked; the box, leaf or hit of
/// `last_step` itself is drawn thicker.
void draw_trace(Overlay& overlay, const Camera& camera, const BVH& bvh, const BvhTrace& trace, int last_step);

/// The explorer's picture: the boxes of `nodes` coloured by `colour(node)`, and, if
/// `selected` >= 0, that node's box thicker in white with its split plane (`infer_split`)
/// drawn as a rectangle across its box.
void draw_nodes(Overlay& overlay, const Camera& camera, const BVH& bvh, const std::vector<int>& nodes,
    const std::function<glm::vec3(int node)>& colour, int selected);

} // namespace cglib
