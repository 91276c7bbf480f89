// Internal to cglib: whether every component of a vector is a finite number.
#pragma once

#include <glm/vec3.hpp>

#include <cmath>

namespace cglib {

inline bool is_finite(const glm::vec3& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace cglib
