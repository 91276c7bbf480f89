#include <cglib/rt/shading.h>

#include <cglib/core/colormap.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cglib {
namespace {

// gamma(n) = n u / (1 - n u), u = 2^-24: the bound on the relative error of n float
// operations in sequence (Higham; PBR 3rd ed., section 3.9.1).
constexpr float gamma(int n)
{
    constexpr float u = std::numeric_limits<float>::epsilon() * 0.5f;
    return (static_cast<float>(n) * u) / (1.0f - static_cast<float>(n) * u);
}

bool usable_normal(const glm::vec3& n)
{
    const float length_squared = glm::dot(n, n);
    return std::isfinite(length_squared) && length_squared > 0.0f;
}

} // namespace

SurfacePoint surface_point(const TriangleSoup& soup, const Ray& ray, const Intersection& isect)
{
    const size_t t = static_cast<size_t>(isect.triangle);
    const glm::vec3& v0 = soup.vertices[3 * t];
    const glm::vec3& v1 = soup.vertices[3 * t + 1];
    const glm::vec3& v2 = soup.vertices[3 * t + 2];
    const float b0 = 1.0f - isect.u - isect.v, b1 = isect.u, b2 = isect.v;

    SurfacePoint surface;
    surface.position = b0 * v0 + b1 * v1 + b2 * v2;
    // How far off the plane a point must be so that no triangle test puts the triangle in
    // front of it: both tests (Moller-Trumbore and watertight) compute t from vertex
    // coordinates relative to the ray origin, with an absolute error of some ulps of the
    // largest coordinate involved divided by the cosine of the angle to the plane, while a
    // point at distance h is at t = h / cosine. So h must exceed a few ulps of the largest
    // vertex coordinate, whatever the angle; the interpolation above adds 7 roundings of
    // its own (PBR 3rd ed., 3.9.4). 32 roundings bound both with room to spare. Taking the
    // largest coordinate of all axes matters: a floor at y = 0 has no y error, yet its
    // t error comes from x and z.
    const glm::vec3 m = glm::max(glm::abs(v0), glm::max(glm::abs(v1), glm::abs(v2)));
    surface.position_error = glm::vec3(gamma(32) * std::max(m.x, std::max(m.y, m.z)));

    glm::vec3 geometric = glm::cross(v1 - v0, v2 - v0);
    geometric = usable_normal(geometric) ? glm::normalize(geometric) : -glm::normalize(ray.direction);
    if (glm::dot(geometric, ray.direction) > 0.0f)
        geometric = -geometric;
    surface.geometric_normal = geometric;

    glm::vec3 shading = geometric;
    if (soup.normals.size() == soup.vertices.size()) {
        const glm::vec3 interpolated
            = b0 * soup.normals[3 * t] + b1 * soup.normals[3 * t + 1] + b2 * soup.normals[3 * t + 2];
        if (usable_normal(interpolated))
            shading = glm::normalize(interpolated);
    }
    surface.shading_normal = shading;
    surface.facing_normal = glm::dot(shading, geometric) < 0.0f ? -shading : shading;

    if (t < soup.material_ids.size()) {
        const int id = soup.material_ids[t];
        if (id >= 0 && static_cast<size_t>(id) < soup.materials.size())
            surface.base_color = soup.materials[static_cast<size_t>(id)].base_color;
    }
    return surface;
}

glm::vec3 offset_ray_origin(const glm::vec3& p, const glm::vec3& error, const glm::vec3& normal)
{
    const float distance = glm::dot(glm::abs(normal), error);
    glm::vec3 offset = distance * normal;
    glm::vec3 moved = p + offset;
    // The addition itself rounds; step one more float away from the surface in each
    // coordinate so the result is surely outside the error box.
    for (int i = 0; i < 3; ++i) {
        if (offset[i] > 0.0f)
            moved[i] = std::nextafter(moved[i], std::numeric_limits<float>::infinity());
        else if (offset[i] < 0.0f)
            moved[i] = std::nextafter(moved[i], -std::numeric_limits<float>::infinity());
    }
    return moved;
}

bool shadow_ray(const SurfacePoint& surface, const glm::vec3& light, Ray* ray)
{
    if (glm::dot(surface.geometric_normal, light) <= 0.0f)
        return false;
    ray->origin = offset_ray_origin(surface.position, surface.position_error, surface.geometric_normal);
    ray->direction = light;
    ray->tmin = 0.0f;
    ray->tmax = std::numeric_limits<float>::infinity();
    return true;
}

glm::vec3 shade_diffuse(const SurfacePoint& surface, const glm::vec3& light, float ambient, bool lit)
{
    const float diffuse = lit ? std::max(0.0f, glm::dot(surface.facing_normal, light)) : 0.0f;
    return surface.base_color * (ambient + (1.0f - ambient) * diffuse);
}

glm::vec3 normal_color(const SurfacePoint& surface)
{
    const glm::vec3 display = 0.5f * (surface.shading_normal + 1.0f);
    return { srgb_to_linear(display.x), srgb_to_linear(display.y), srgb_to_linear(display.z) };
}

} // namespace cglib
