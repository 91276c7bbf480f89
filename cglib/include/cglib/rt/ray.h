/// \file
/// `Ray` and `Intersection`: what ray queries take and return.
#pragma once

#include <glm/vec3.hpp>

#include <cmath>
#include <limits>

/// The half-line origin + t * direction for t in [tmin, tmax]. `direction` need not have
/// unit length; t is measured in multiples of it.
struct Ray {
    glm::vec3 origin { 0.0f };
    glm::vec3 direction { 0.0f, 0.0f, -1.0f };
    float tmin = 0.0f;
    float tmax = std::numeric_limits<float>::infinity();
};

/// The nearest hit of a ray: its parameter t, the triangle's index in the soup and the
/// barycentric coordinates (u, v) of the hit point (the point is
/// (1-u-v) * v0 + u * v1 + v * v2).
struct Intersection {
    float t = std::numeric_limits<float>::infinity();
    int triangle = -1;
    float u = 0.0f;
    float v = 0.0f;
};

namespace cglib {

/// True if a ray can hit anything: a finite origin and direction, a direction that is not
/// zero, and tmin <= tmax (neither NaN). Every query returns "no hit" for other rays.
inline bool is_valid_query(const Ray& ray)
{
    const auto finite
        = [](const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
    return finite(ray.origin) && finite(ray.direction) && ray.direction != glm::vec3(0.0f) && !std::isnan(ray.tmin)
        && !std::isnan(ray.tmax) && ray.tmin <= ray.tmax;
}

} // namespace cglib
