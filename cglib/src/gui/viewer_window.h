// Internal to cglib's viewer (viewer.cpp, viewer_window.cpp): its window with an OpenGL 3.3
// core context, Dear ImGui on top of them, and the window's size in pixels and in units.
#pragma once

struct GLFWwindow;

namespace cglib::gui {

// glfwInit and glfwTerminate as a scope.
struct GlfwLibrary {
    GlfwLibrary();
    ~GlfwLibrary();
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;
};

GLFWwindow* open_window(int width, int height);

// Dear ImGui's context and its GLFW and OpenGL3 backends as a scope.
struct ImGuiContextScope {
    explicit ImGuiContextScope(GLFWwindow* window, float ui_scale);
    ~ImGuiContextScope();
    ImGuiContextScope(const ImGuiContextScope&) = delete;
    ImGuiContextScope& operator=(const ImGuiContextScope&) = delete;
};

// Size of the framebuffer and of the window; they differ on HiDPI screens that scale
// window coordinates (macOS), where one window unit is several framebuffer pixels.
struct WindowGeometry {
    int framebuffer_width = 0, framebuffer_height = 0;
    int window_width = 0, window_height = 0;
    float pixels_per_unit = 1.0f; // framebuffer pixels per window unit
};

WindowGeometry geometry_of(GLFWwindow* window);

} // namespace cglib::gui
