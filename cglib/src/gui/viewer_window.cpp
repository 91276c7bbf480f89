// The viewer's window and context: GLFW's start and end, the window with its OpenGL 3.3 core
// context, Dear ImGui's context with its backends, and the window's geometry.
#include "viewer_window.h"

#include <cglib/gui/viewer.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace cglib::gui {
namespace {

// GLFW reports errors through a callback; the last one goes into NoDisplayError's message.
std::string g_glfw_error;

void record_glfw_error(int /*code*/, const char* description)
{
    g_glfw_error = description ? description : "unknown GLFW error";
}

} // namespace

GlfwLibrary::GlfwLibrary()
{
    g_glfw_error.clear();
    glfwSetErrorCallback(record_glfw_error);
    if (!glfwInit())
        throw NoDisplayError("no display to open a window on (" + g_glfw_error + ")");
}

GlfwLibrary::~GlfwLibrary()
{
    glfwTerminate();
}

GLFWwindow* open_window(int width, int height)
{
    if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) {
        int x = 0, y = 0, w = 0, h = 0;
        glfwGetMonitorWorkarea(monitor, &x, &y, &w, &h);
        if (w > 0 && h > 0) {
            width = std::min(width, w);
            height = std::min(height, h);
        }
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE); // HiDPI on X11 and Windows
    glfwWindowHint(GLFW_COCOA_RETINA_FRAMEBUFFER, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(width, height, "cglib viewer", nullptr, nullptr);
    if (!window)
        throw NoDisplayError("no OpenGL 3.3 core context (" + g_glfw_error + ")");
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1); // vsync: the UI needs no more frames than the monitor shows
    return window;
}

ImGuiContextScope::ImGuiContextScope(GLFWwindow* window, float ui_scale)
{
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // the layout is fixed; no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    if (ui_scale > 1.0f) {
        ImGui::GetStyle().ScaleAllSizes(ui_scale);
        ImFontConfig font;
        font.SizePixels = std::round(13.0f * ui_scale);
        io.Fonts->AddFontDefault(&font);
    }
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
}

ImGuiContextScope::~ImGuiContextScope()
{
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

WindowGeometry geometry_of(GLFWwindow* window)
{
    WindowGeometry g;
    glfwGetFramebufferSize(window, &g.framebuffer_width, &g.framebuffer_height);
    glfwGetWindowSize(window, &g.window_width, &g.window_height);
    if (g.window_width > 0)
        g.pixels_per_unit = float(g.framebuffer_width) / float(g.window_width);
    return g;
}

} // namespace cglib::gui
