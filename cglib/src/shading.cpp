#include <cglib/rt/shading.h>

#include <cglib/core/colormap.h>

#include <glm/glm.hpp>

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
    // Error of the weighted sum above: 7 roundings on the largest terms (PBR 3rd ed., 3.9.4).
    surface.position_error = gamma(7) * (glm::abs(b0 * v0) + glm::abs(b1 * v1) + glm::abs(b2 * v2));

    glm::vec3 geometric = glm::cross(v1 - v0, v2 - v0);
    geometric = usable_normal(geometric) ? glm::normalize(geometric) : -glm::normalize(ray.direction);
    if (glm::dot(geometric, ray.direction) > 0.0f)
        geometric = -geometric;
    surface.geometric_normal = geometric;

    glm::vec3 shading = geometric;
    if (soup.normals.size() == soup.vertices.size()) {
        const glm::vec3 interpolated = b0 * soup.normals[3 * t] + b1 * soup.normals[3 * t + 1] + b2 * soup.normals[3 * t + 2];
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
    return {srgb_to_linear(display.x), srgb_to_linear(display.y), srgb_to_linear(display.z)};
}

} // namespace cglib
