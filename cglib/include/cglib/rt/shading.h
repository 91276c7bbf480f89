/// \file
/// Shading of a ray's hit for the renderer's colour modes: the surface point, the offset
/// of secondary-ray origins, and the colour of *Shaded* and *Normals*. Kept apart from the
/// renderer so that a reference without BVH (the tests' brute force) shades exactly alike.
#pragma once

#include <cglib/rt/ray.h>
#include <cglib/rt/triangle_soup.h>

#include <glm/vec3.hpp>

namespace cglib {

/// The surface where a ray hit a triangle.
struct SurfacePoint {
    glm::vec3 position { 0.0f }; ///< from the barycentric coordinates (more exact than origin + t d)
    /// Per coordinate, how far `position` must move off the surface before no triangle test
    /// can see the triangle in front of it again: the rounding of the interpolation and of
    /// the tests' t, a few ulps of the triangle's largest vertex coordinate.
    glm::vec3 position_error { 0.0f };
    glm::vec3 geometric_normal { 0.0f }; ///< unit, turned towards the ray's origin
    glm::vec3 shading_normal { 0.0f }; ///< interpolated vertex normal, unit, as the mesh stores it
    glm::vec3 facing_normal { 0.0f }; ///< the shading normal turned to the geometric normal's side
    glm::vec3 base_color { 0.8f }; ///< the material's base colour (linear RGB)
};

/// The surface point of hit `isect` of `ray`. A degenerate vertex normal (zero or not finite)
/// falls back to the geometric normal; a missing material to the default grey.
/// `isect.triangle` must be a triangle of `soup`.
SurfacePoint surface_point(const TriangleSoup& soup, const Ray& ray, const Intersection& isect);

/// The point `p` moved off its surface along `normal` (the unit geometric normal on the side
/// the new ray leaves towards) just past the box of rounding error `error` around it, and
/// rounded away from the surface: a new ray from there cannot hit the surface it starts on
/// again, yet starts as close as the arithmetic allows. The error bound scales with the
/// triangle's coordinates, so this works at every scale of a scene and far from the origin,
/// where any fixed epsilon fails either for small or for large coordinates (after Pharr,
/// Jakob and Humphreys, "Physically Based Rendering", 3rd ed., section 3.9.5).
glm::vec3 offset_ray_origin(const glm::vec3& p, const glm::vec3& error, const glm::vec3& normal);

/// The shadow ray from `surface` towards the light (`light` unit, pointing to the light), or
/// none if the light is behind the geometric surface (then the point is unlit anyway).
bool shadow_ray(const SurfacePoint& surface, const glm::vec3& light, Ray* ray);

/// *Shaded*: base colour times (ambient + (1 - ambient) max(0, n . light)), the diffuse part
/// only where `lit` (the shadow ray reached the light).
glm::vec3 shade_diffuse(const SurfacePoint& surface, const glm::vec3& light, float ambient, bool lit);

/// *Normals*: the shading normal n as (n + 1) / 2 in display values, returned in linear light
/// so that a saved PNG holds (n + 1) / 2 exactly (up to 8-bit rounding).
glm::vec3 normal_color(const SurfacePoint& surface);

} // namespace cglib
