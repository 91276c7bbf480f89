// The viewer's event loop and panel (its window and context: viewer_window.cpp). Sections:
// scene registry · panel · input · screenshot · run_viewer
#include <cglib/gui/viewer.h>

#include <cglib/core/srgb8.h>
#include <cglib/gui/image_view.h>

#include "gl.h"
#include "viewer_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <ctime>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cglib::gui {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point start, Clock::time_point end)
{
    return std::chrono::duration<double>(end - start).count();
}

// An error in the panel, in red and wrapped to the panel's width: its messages are long
// sentences (what, how much, how to lift a limit).
void error_text(const std::string& message)
{
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", message.c_str());
    ImGui::PopStyleColor();
}

// =========================================================================================
// Scene registry
// =========================================================================================

struct SceneKind {
    const char* name;
    std::vector<std::string> (*image_ids)();
    std::unique_ptr<Scene> (*make)(const ViewerOptions&, const SceneContext&);
};

const std::vector<SceneKind>& scene_kinds()
{
    static const std::vector<SceneKind> kinds = {
        { "Gauss", &GaussScene::image_ids,
            [](const ViewerOptions& o, const SceneContext& c) -> std::unique_ptr<Scene> {
                return std::make_unique<GaussScene>(o.gauss, c);
            } },
        { "BVH", &BvhScene::image_ids,
            [](const ViewerOptions& o, const SceneContext& c) -> std::unique_ptr<Scene> {
                return std::make_unique<BvhInspector>(o.bvh, c, o.play_inspection);
            } },
        { "Fourier", &FourierScene::image_ids,
            [](const ViewerOptions& o, const SceneContext& c) -> std::unique_ptr<Scene> {
                return std::make_unique<FourierScene>(o.fourier, c);
            } },
    };
    return kinds;
}

const SceneKind* find_scene_kind(const std::string& name)
{
    for (const SceneKind& kind : scene_kinds())
        if (name == kind.name)
            return &kind;
    return nullptr;
}

std::string joined(const std::vector<std::string>& names)
{
    std::string text;
    for (const std::string& name : names)
        text += (text.empty() ? "" : ", ") + name;
    return text;
}

// =========================================================================================
// The viewer: scenes, panel, input
// =========================================================================================

constexpr float panel_width_units = 400.0f; // at a UI scale of 1

class Viewer
{
public:
    Viewer(const ViewerOptions& options, GLFWwindow* window, float ui_scale)
        : m_options(options)
        , m_window(window)
        , m_ui_scale(ui_scale)
    {
        m_context.wake = [] { glfwPostEmptyEvent(); };
        if (!options.scene.empty())
            choose_scene(options.scene, options.image);
    }

    // Scenes first: their destructors join their workers, whose wake() needs GLFW alive.
    ~Viewer() { m_scenes.clear(); }

    Scene* scene() { return m_current.empty() ? nullptr : m_scenes.at(m_current).get(); }
    const std::string& scene_name() const { return m_current; }
    const std::string& scene_error() const { return m_scene_error; }
    std::map<std::string, std::size_t> scene_memory() const
    {
        std::map<std::string, std::size_t> memory;
        for (const auto& [name, scene] : m_scenes)
            memory[name] = scene->memory_bytes();
        return memory;
    }

    // One frame: update the scene, lay out and draw picture and panel.
    void frame(ImageView& view, double frame_seconds)
    {
        const WindowGeometry g = geometry_of(m_window);
        const int panel_pixels = int(std::round(panel_width_units * m_ui_scale * g.pixels_per_unit));
        m_picture_area = PixelRect { 0, 0, std::max(0, g.framebuffer_width - panel_pixels), g.framebuffer_height };

        if (Scene* s = scene()) {
            s->set_picture_area(m_picture_area.width, m_picture_area.height);
            s->update();
            view.show(s->picture(), s->picture_version(), s->picture_change());
        } else {
            view.show(nullptr, 0);
        }

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        handle_input(view, g, frame_seconds);
        draw_panel(view, g);
        ImGui::Render();

        glViewport(0, 0, g.framebuffer_width, g.framebuffer_height);
        glClearColor(0.12f, 0.12f, 0.13f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        view.draw(m_picture_area, g.framebuffer_height);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }

    const PixelRect& picture_area() const { return m_picture_area; }

private:
    void choose_scene(const std::string& name, const std::string& image = {})
    {
        m_scene_error.clear();
        if (!m_scenes.count(name)) {
            const SceneKind* kind = find_scene_kind(name);
            if (!kind)
                return;
            try {
                m_scenes[name] = kind->make(m_options, m_context);
            } catch (const std::exception& e) {
                m_scene_error = name + ": " + e.what();
                return;
            }
        }
        m_current = name;
        if (!image.empty()) {
            const std::vector<ImageChoice> choices = m_scenes[name]->images();
            for (size_t i = 0; i < choices.size(); ++i)
                if (choices[i].id == image)
                    m_scenes[name]->select_image(int(i));
        }
    }

    void draw_panel(const ImageView& view, const WindowGeometry& g)
    {
        const float panel_units = panel_width_units * m_ui_scale;
        ImGui::SetNextWindowPos(ImVec2(float(g.window_width) - panel_units, 0.0f), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(panel_units, float(g.window_height)), ImGuiCond_Always);
        ImGui::Begin(
            "cglib", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);

        const char* shown = m_current.empty() ? "(choose a scene)" : m_current.c_str();
        if (ImGui::BeginCombo("Scene", shown)) {
            for (const SceneKind& kind : scene_kinds())
                if (ImGui::Selectable(kind.name, m_current == kind.name))
                    choose_scene(kind.name);
            ImGui::EndCombo();
        }
        if (!m_scene_error.empty())
            error_text(m_scene_error);

        Scene* s = scene();
        if (!s) {
            ImGui::TextWrapped("Choose a scene: Gauss (task 1), BVH (task 2) or Fourier (task 3, bonus)."
                               " Nothing is loaded before a scene is chosen.");
            ImGui::End();
            return;
        }

        const std::vector<ImageChoice> choices = s->images();
        const int selected = std::clamp(s->selected_image(), 0, int(choices.size()) - 1);
        if (ImGui::BeginCombo("Image", choices.empty() ? "" : choices[size_t(selected)].label.c_str())) {
            for (size_t i = 0; i < choices.size(); ++i)
                if (ImGui::Selectable(choices[i].label.c_str(), int(i) == selected))
                    s->select_image(int(i));
            ImGui::EndCombo();
        }

        const SceneStatus status = s->status();
        if (status.busy) {
            // A bar that moves even when the amount of work is unknown.
            const float progress
                = status.progress >= 0.0f ? status.progress : float(std::fmod(ImGui::GetTime() * 0.5, 1.0));
            ImGui::ProgressBar(progress, ImVec2(-1.0f, 0.0f), status.progress >= 0.0f ? nullptr : "working");
            ImGui::TextWrapped("%s", status.activity.c_str());
        }
        if (!status.error.empty())
            error_text(status.error);
        ImGui::Separator();

        s->draw_panel();

        ImGui::Separator();
        draw_view_info(view);
        ImGui::Text("memory held by %s: %.1f MB", m_current.c_str(), double(s->memory_bytes()) / 1e6);
        ImGui::Text("%.0f frames per second", double(ImGui::GetIO().Framerate));
        ImGui::End();
    }

    void draw_view_info(const ImageView& view)
    {
        if (const Image* image = view.image()) {
            ImGui::Text("zoom %g%%   (wheel: zoom, drag: pan, 1: 100%%, F: fit)", double(view.zoom()) * 100.0);
            if (m_cursor_pixel && m_cursor_pixel->x < image->width() && m_cursor_pixel->y < image->height()) {
                const glm::vec4& p = image->pixel(m_cursor_pixel->x, m_cursor_pixel->y);
                ImGui::Text("pixel (%d, %d)", m_cursor_pixel->x, m_cursor_pixel->y);
                ImGui::Text("  linear  %.4f %.4f %.4f  alpha %.3f", double(p.r), double(p.g), double(p.b), double(p.a));
                ImGui::Text("  sRGB 8-bit  %d %d %d", linear_to_srgb8(p.r), linear_to_srgb8(p.g), linear_to_srgb8(p.b));
            } else {
                ImGui::TextUnformatted("pixel: move the cursor over the image");
            }
        }
    }

    void handle_input(ImageView& view, const WindowGeometry& g, double frame_seconds)
    {
        const ImGuiIO& io = ImGui::GetIO();
        double cx = 0.0, cy = 0.0;
        glfwGetCursorPos(m_window, &cx, &cy);
        const glm::vec2 cursor(float(cx) * g.pixels_per_unit - float(m_picture_area.x),
            float(cy) * g.pixels_per_unit - float(m_picture_area.y));
        const glm::vec2 delta = m_had_cursor ? cursor - m_last_cursor : glm::vec2(0.0f);
        m_last_cursor = cursor;
        m_had_cursor = true;
        const bool over_picture = cursor.x >= 0 && cursor.y >= 0 && cursor.x < float(m_picture_area.width)
            && cursor.y < float(m_picture_area.height);
        m_cursor_pixel = over_picture ? view.pixel_at(cursor) : std::nullopt;

        const bool left = glfwGetMouseButton(m_window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        const bool right = glfwGetMouseButton(m_window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
        const bool middle = glfwGetMouseButton(m_window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
        // A drag that starts on the picture stays the picture's, even across the panel.
        if (!(left || right || middle))
            m_dragging = false;
        else if (over_picture && !io.WantCaptureMouse && !m_dragging)
            m_dragging = true;
        const bool mouse_for_picture = m_dragging || (over_picture && !io.WantCaptureMouse);
        const bool keys_for_picture = !io.WantCaptureKeyboard;

        PictureInput input;
        input.cursor = cursor;
        input.cursor_delta = delta;
        input.pixel = m_cursor_pixel;
        input.wheel = mouse_for_picture ? io.MouseWheel : 0.0f;
        input.left_down = mouse_for_picture && left;
        input.right_down = mouse_for_picture && right;
        input.middle_down = mouse_for_picture && middle;
        GLFWwindow* window = m_window;
        input.key_down
            = [window, keys_for_picture](int key) { return keys_for_picture && glfwGetKey(window, key) == GLFW_PRESS; };
        input.frame_seconds = frame_seconds;
        if (Scene* s = scene(); s && s->handle_picture_input(input))
            return;

        if (input.wheel != 0.0f)
            view.zoom_by(input.wheel > 0.0f ? 1 : -1, cursor);
        if ((input.left_down || input.right_down || input.middle_down) && m_dragging)
            view.pan(delta);
        if (keys_for_picture) {
            if (key_pressed(GLFW_KEY_F) || key_pressed(GLFW_KEY_HOME))
                view.reset();
            if (key_pressed(GLFW_KEY_1) || key_pressed(GLFW_KEY_KP_1) || key_pressed(GLFW_KEY_0))
                view.actual_size();
        }
    }

    // True on the frame a key goes down.
    bool key_pressed(int key)
    {
        const bool down = glfwGetKey(m_window, key) == GLFW_PRESS;
        bool& was = m_key_was_down[key];
        const bool pressed = down && !was;
        was = down;
        return pressed;
    }

    ViewerOptions m_options;
    GLFWwindow* m_window;
    float m_ui_scale;
    SceneContext m_context;
    std::map<std::string, std::unique_ptr<Scene>> m_scenes;
    std::string m_current;
    std::string m_scene_error;
    PixelRect m_picture_area;
    glm::vec2 m_last_cursor { 0.0f };
    bool m_had_cursor = false;
    bool m_dragging = false;
    std::optional<glm::ivec2> m_cursor_pixel;
    std::map<int, bool> m_key_was_down;
};

// =========================================================================================
// Screenshot
// =========================================================================================

// The back buffer as drawn, top row first (OpenGL counts rows from the bottom).
Srgb8Image read_back_buffer(int width, int height)
{
    Srgb8Image shot;
    shot.width = width;
    shot.height = height;
    shot.rgba.resize(size_t(width) * size_t(height) * 4);
    std::vector<std::uint8_t> bottom_up(shot.rgba.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    const size_t row = size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::copy_n(&bottom_up[size_t(height - 1 - y) * row], row, &shot.rgba[size_t(y) * row]);
    for (size_t i = 3; i < shot.rgba.size(); i += 4)
        shot.rgba[i] = 255; // the window is opaque, whatever alpha the framebuffer keeps
    return shot;
}

} // namespace

// =========================================================================================
// run_viewer
// =========================================================================================

std::vector<std::string> viewer_scene_names()
{
    std::vector<std::string> names;
    for (const SceneKind& kind : scene_kinds())
        names.push_back(kind.name);
    return names;
}

namespace {

bool same_ignoring_case(const std::string& a, const std::string& b)
{
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](unsigned char x, unsigned char y) {
        return std::tolower(x) == std::tolower(y);
    });
}

} // namespace

std::string canonical_scene_name(const std::string& name)
{
    for (const SceneKind& kind : scene_kinds())
        if (same_ignoring_case(name, kind.name))
            return kind.name;
    return name;
}

std::string canonical_image_id(const std::string& scene, const std::string& id)
{
    const SceneKind* kind = find_scene_kind(scene);
    if (!kind)
        return id;
    for (const std::string& candidate : kind->image_ids())
        if (same_ignoring_case(id, candidate))
            return candidate;
    return id;
}

std::vector<std::string> viewer_image_ids(const std::string& scene)
{
    const SceneKind* kind = find_scene_kind(scene);
    if (!kind)
        throw std::invalid_argument("unknown scene '" + scene + "' (scenes: " + joined(viewer_scene_names()) + ")");
    return kind->image_ids();
}

void check_viewer_options(const ViewerOptions& options)
{
    if (options.scene.empty()) {
        if (!options.screenshot.empty())
            throw std::invalid_argument("a screenshot needs a scene (scenes: " + joined(viewer_scene_names()) + ")");
        if (!options.image.empty())
            throw std::invalid_argument("an image needs a scene (scenes: " + joined(viewer_scene_names()) + ")");
        return;
    }
    const std::vector<std::string> ids = viewer_image_ids(options.scene);
    if (!options.image.empty() && std::find(ids.begin(), ids.end(), options.image) == ids.end())
        throw std::invalid_argument(
            "scene " + options.scene + " has no image '" + options.image + "' (images: " + joined(ids) + ")");
    if (options.window_width < 1 || options.window_height < 1)
        throw std::invalid_argument("window size must be positive");
}

ViewerReport run_viewer(const ViewerOptions& options)
{
    const Clock::time_point start = Clock::now();
    check_viewer_options(options);
    ViewerReport report;

    GlfwLibrary glfw;
    GLFWwindow* window = open_window(options.window_width, options.window_height);
    struct WindowCloser {
        GLFWwindow* window;
        ~WindowCloser() { glfwDestroyWindow(window); }
    } closer { window };

    float xscale = 1.0f, yscale = 1.0f;
    glfwGetWindowContentScale(window, &xscale, &yscale);
    const WindowGeometry g0 = geometry_of(window);
    // Content scale is framebuffer pixels per logical pixel; where the window already
    // counts in logical units (macOS) only the rest is the UI's to scale.
    const float ui_scale = std::max(1.0f, xscale / g0.pixels_per_unit);

    ImGuiContextScope imgui(window, ui_scale);
    std::optional<ImageView> view;
    view.emplace();
    auto viewer = std::make_unique<Viewer>(options, window, ui_scale);

    const bool screenshot = !options.screenshot.empty();
    int complete_frames = 0;
    Clock::time_point last = Clock::now();
    std::clock_t cpu_last = std::clock();
    std::exception_ptr failure;
    try {
        while (!glfwWindowShouldClose(window)) {
            Scene* s = viewer->scene();
            const SceneStatus before = s ? s->status() : SceneStatus {};
            const bool busy = before.busy;
            const bool animating = before.animating && !busy;
            // Busy or animating: about 60 frames per second without spinning a core that
            // the workers need; their wake-ups (a render's come with every finished tile)
            // do not make more frames. Idle: sleep until input or a wake-up. A screenshot waits only
            // while work runs, as the user's window does.
            if (busy || animating) {
                const Clock::time_point next = last + std::chrono::microseconds(1000000 / 60);
                for (Clock::time_point now = Clock::now(); now < next; now = Clock::now())
                    glfwWaitEventsTimeout(seconds_between(now, next));
                glfwPollEvents();
            } else if (screenshot) {
                glfwPollEvents();
            } else {
                glfwWaitEventsTimeout(0.5);
            }

            const Clock::time_point now = Clock::now();
            const double frame_seconds = seconds_between(last, now);
            last = now;
            const std::clock_t cpu_now = std::clock();
            const double frame_cpu_seconds = double(cpu_now - cpu_last) / CLOCKS_PER_SEC;
            cpu_last = cpu_now;
            viewer->frame(*view, frame_seconds);
            ++report.frames;
            if (busy) {
                ++report.busy_frames;
                report.busy_seconds += frame_seconds;
            }
            if (busy && before.progress >= 0.0f) {
                ++report.progress_frames;
                report.progress_seconds += frame_seconds;
            }
            if (animating) {
                ++report.animation_frames;
                report.animation_seconds += frame_seconds;
                report.animation_cpu_seconds += frame_cpu_seconds;
            }

            if (screenshot) {
                s = viewer->scene();
                if (!viewer->scene_error().empty())
                    throw std::runtime_error(viewer->scene_error());
                const SceneStatus status = s ? s->status() : SceneStatus {};
                if (!status.error.empty() && !status.busy)
                    throw std::runtime_error(status.error);
                // Dear ImGui sizes its widgets during the first frames; a few complete frames
                // in a row make sure the panel has settled.
                complete_frames = (s && s->picture_complete() && !status.busy) ? complete_frames + 1 : 0;
                if (complete_frames >= 3) {
                    const WindowGeometry g = geometry_of(window);
                    report.framebuffer_width = g.framebuffer_width;
                    report.framebuffer_height = g.framebuffer_height;
                    report.picture_width = viewer->picture_area().width;
                    from_srgb8(read_back_buffer(g.framebuffer_width, g.framebuffer_height)).save(options.screenshot);
                    break;
                }
            }
            glfwSwapBuffers(window);
            if (report.frames == 1)
                report.seconds_to_first_frame = seconds_between(start, Clock::now());
            if (options.frame_limit > 0 && report.frames >= options.frame_limit)
                break;
        }
    } catch (...) {
        failure = std::current_exception();
    }

    // The window goes at once; running work may take a moment to stop.
    glfwHideWindow(window);
    report.scene_memory = viewer->scene_memory();
    view.reset();
    viewer.reset();
    if (failure)
        std::rethrow_exception(failure);
    return report;
}

} // namespace cglib::gui
