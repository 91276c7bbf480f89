// Internal to the BVH scene's inspector and explorer (bvh_inspector.cpp, bvh_explorer.cpp,
// bvh_inspector_picture.cpp): the clock they time with and the colours of their panel's text.
#pragma once

#include <cglib/core/srgb8.h>

#include <glm/vec3.hpp>
#include <imgui.h>

#include <chrono>

namespace cglib::gui {

using Clock = std::chrono::steady_clock;

inline ImVec4 imgui_colour(const glm::vec3& linear)
{
    return ImVec4(linear_to_srgb8(linear.r) / 255.0f, linear_to_srgb8(linear.g) / 255.0f,
        linear_to_srgb8(linear.b) / 255.0f, 1.0f);
}

inline const ImVec4 error_colour(1.0f, 0.4f, 0.4f, 1.0f);

} // namespace cglib::gui
