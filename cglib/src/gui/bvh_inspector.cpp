// The BVH scene with the ray inspector and the BVH explorer (see bvh_inspector.h): the
// wrapped scene, the inspector's tracing, the input and the panel. The explorer is in
// bvh_explorer.cpp, the picture with its overlay in bvh_inspector_picture.cpp.
#include <cglib/gui/bvh_inspector.h>

#include "bvh_inspector_support.h"

#include <cglib/core/asset_paths.h>
#include <cglib/jobs/inspect_job.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <glm/geometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace cglib::gui {
namespace {

// A press that moves less than this (in framebuffer pixels) before its release is a click.
constexpr float click_slop = 4.0f;

const ImVec4 note_colour(1.0f, 0.85f, 0.4f, 1.0f);

} // namespace

bool BvhInspector::ViewKey::operator==(const ViewKey& o) const
{
    return bvh == o.bvh && config == o.config && camera == o.camera && width == o.width && height == o.height;
}

// =========================================================================================
// The wrapped scene
// =========================================================================================

BvhInspector::BvhInspector(const jobs::BvhOptions& options, const SceneContext& context, bool play)
    : m_scene(std::make_unique<BvhScene>(options, context))
    , m_context(context)
    , m_pixel(options.inspect)
    , m_counter(context.wake)
{
    if (play && m_pixel)
        m_play_when_complete = m_loop = m_play_every_frame = true;
}

BvhInspector::~BvhInspector()
{
    m_counter.cancel();
}

void BvhInspector::update()
{
    m_scene->update();
    take_render();
    retrace();
    if (m_play_when_complete && m_trace && picture_complete()) {
        m_play_when_complete = false;
        m_playing = true;
        m_follow_last = false;
        m_step = 0;
    }
    play(1.0 / 60.0);
    update_counts();
    redraw_overlay();
    compose();
}

void BvhInspector::take_render()
{
    m_render = m_scene->shown_render();
    if (m_render.bvh == m_bvh)
        return;
    // Another BVH (a new build): node numbers mean other nodes now.
    m_bvh = m_render.bvh;
    ++m_bvh_generation;
    m_topology = m_bvh ? BvhTopology(*m_bvh) : BvhTopology();
    m_selected = -1;
    m_depth = std::clamp(m_depth, 0, std::max(0, m_topology.max_depth()));
    m_trace.reset();
    m_trace_key.reset();
    ++m_trace_generation;
    m_subtree_box_tests.clear();
    std::lock_guard<std::mutex> lock(m_counts_mutex);
    m_counter.cancel();
    m_counting = false;
    m_new_counts.reset();
    m_counts.reset();
    m_counts_key.reset();
    m_counts_error.clear();
    ++m_counts_generation;
}

std::optional<BvhInspector::ViewKey> BvhInspector::view_key() const
{
    // A picture shown must be of this BVH; without one (the render has not begun, or it
    // failed: a traversal that is not implemented yet) the drawing goes on a dark ground.
    if (!m_bvh || m_bvh->nodes.empty() || !m_render.camera || (m_render.shown && !m_render.current)
        || m_render.width < 1 || m_render.height < 1)
        return std::nullopt;
    return ViewKey { m_bvh_generation, m_render.config, *m_render.camera, m_render.width, m_render.height };
}

SceneStatus BvhInspector::status() const
{
    SceneStatus status = m_scene->status();
    std::lock_guard<std::mutex> lock(m_counts_mutex);
    if (m_counting && !status.busy) {
        status.busy = true;
        status.activity = "counting the frame's box tests per node";
        status.progress = float(m_counts_progress.fraction());
    }
    status.animating = m_playing;
    return status;
}

std::size_t BvhInspector::memory_bytes() const
{
    std::size_t bytes = m_scene->memory_bytes();
    if (m_composed)
        bytes += m_composed->pixels().size() * sizeof(glm::vec4);
    bytes += m_overlay.layer().pixels().size() * sizeof(glm::vec4);
    bytes += m_topology.parent.size() * 3 * sizeof(int) + m_topology.leaf_of_position.size() * sizeof(int);
    return bytes;
}

// =========================================================================================
// Tracing
// =========================================================================================

void BvhInspector::retrace()
{
    const std::optional<ViewKey> key = view_key();
    // A trace belongs to the BVH it was made with; without a pixel there is none.
    if (!m_pixel || (m_trace_key && m_trace_key->bvh != m_bvh_generation)) {
        if (m_trace || m_trace_key) {
            m_trace.reset();
            m_trace_key.reset();
            ++m_trace_generation;
        }
    }
    if (!m_pixel || !key || (m_trace_key && *m_trace_key == *key && m_traced_pixel == *m_pixel))
        return;
    m_trace_key = key;
    m_traced_pixel = *m_pixel;
    m_trace.reset();
    ++m_trace_generation;
    m_message.clear();
    try {
        jobs::check_inspect_pixel(*m_pixel, key->width, key->height);
        const Camera camera(key->camera, key->width, key->height);
        const Ray ray = jobs::pixel_ray(camera, *m_pixel);
        const auto start = Clock::now();
        m_trace = jobs::trace_query(*m_bvh, m_topology, key->config, ray);
        m_trace_seconds = std::chrono::duration<double>(Clock::now() - start).count();
        m_trace_microseconds = m_trace->error.empty() ? jobs::query_microseconds(*m_bvh, key->config, ray) : -1.0;
    } catch (const std::exception& error) {
        m_message = error.what();
        return;
    }
    const int last = last_step();
    m_step = m_follow_last ? last : std::clamp(m_step, 0, std::max(0, last));
    m_scroll_to_step = true;
}

void BvhInspector::inspect(std::optional<glm::ivec2> pixel)
{
    m_pixel = pixel;
    m_follow_last = true;
    m_playing = false;
}

int BvhInspector::last_step() const
{
    return m_trace ? static_cast<int>(m_trace->steps.size()) - 1 : -1;
}

void BvhInspector::set_step(int step)
{
    if (!m_trace || m_trace->steps.empty())
        return;
    m_step = std::clamp(step, 0, last_step());
    m_follow_last = m_step == last_step();
    m_scroll_to_step = true;
}

void BvhInspector::play(double seconds)
{
    if (!m_playing)
        return;
    if (!m_trace || m_trace->steps.empty()) {
        if (!m_pixel)
            m_playing = false; // nothing to play; with a pixel, the trace may still come
        return;
    }
    int advance = 0;
    if (m_play_every_frame) {
        advance = 1;
    } else {
        m_play_time += seconds;
        const double period = 1.0 / std::max(0.5f, m_steps_per_second);
        while (m_play_time >= period) {
            m_play_time -= period;
            ++advance;
        }
    }
    for (int i = 0; i < advance; ++i) {
        if (m_step < last_step())
            ++m_step;
        else if (m_loop)
            m_step = 0;
        else
            m_playing = false;
    }
    m_follow_last = false;
    m_scroll_to_step = advance > 0;
}

// =========================================================================================
// Input
// =========================================================================================

bool BvhInspector::key_pressed(const PictureInput& input, int key, bool repeat)
{
    const bool down = input.key_down && input.key_down(key);
    bool& was = m_key_was_down[key];
    double& held = m_key_down_since[key];
    const bool pressed = down && !was;
    bool fire = pressed;
    if (pressed) {
        held = 0.0;
    } else if (down && repeat) {
        // Held for a third of a second, the key repeats about 30 times per second.
        const auto repeats = [](double seconds) {
            const double delay = 0.33, period = 1.0 / 30.0;
            return seconds < delay ? -1.0 : std::floor((seconds - delay) / period);
        };
        const double before = held;
        held += input.frame_seconds;
        fire = repeats(held) > repeats(before);
    }
    was = down;
    return fire;
}

bool BvhInspector::handle_picture_input(const PictureInput& input)
{
    PictureInput forwarded = input;
    bool used = false;
    // A press released without moving is a click: it inspects or selects, and the camera
    // does not orbit for the few pixels the hand moved meanwhile.
    if (input.left_down) {
        if (!m_left_was_down) {
            m_drag = 0.0f;
            m_press_pixel = input.pixel;
        }
        m_drag += glm::length(input.cursor_delta);
        if (m_drag < click_slop)
            forwarded.cursor_delta = glm::vec2(0.0f);
    } else if (m_left_was_down && m_drag < click_slop && m_press_pixel) {
        if (m_click_mode == 0) {
            inspect(m_press_pixel);
        } else {
            select_node_at(*m_press_pixel);
        }
        used = true;
    }
    m_left_was_down = input.left_down;

    // Every key is read every frame, so that a press is seen once.
    const bool left = key_pressed(input, GLFW_KEY_LEFT, true), right = key_pressed(input, GLFW_KEY_RIGHT, true);
    const bool up = key_pressed(input, GLFW_KEY_UP, false), down = key_pressed(input, GLFW_KEY_DOWN, false);
    const bool home = key_pressed(input, GLFW_KEY_HOME, false), end = key_pressed(input, GLFW_KEY_END, false);
    if (m_click_mode == 0 && m_trace && !m_trace->steps.empty()) {
        if (left || right) {
            set_step(m_step + (right ? 1 : 0) - (left ? 1 : 0));
            m_playing = false;
            used = true;
        }
        if (home || end) {
            set_step(home ? 0 : last_step());
            used = true;
        }
    } else if (m_click_mode == 1 && m_bvh && m_selected >= 0) {
        const BVH::Node& node = m_bvh->nodes[static_cast<std::size_t>(m_selected)];
        int next = -1;
        if (up)
            next = m_topology.parent[static_cast<std::size_t>(m_selected)];
        if (left || down)
            next = node.left;
        if (right)
            next = node.right;
        if (next >= 0) {
            m_selected = next;
            if (m_show == 1)
                m_depth = m_topology.depth[static_cast<std::size_t>(next)];
            used = true;
        }
    }
    return m_scene->handle_picture_input(forwarded) || used;
}

// =========================================================================================
// Panel
// =========================================================================================

void BvhInspector::draw_panel()
{
    m_scene->draw_panel();
    ImGui::Separator();
    ImGui::TextUnformatted("A click on the picture");
    ImGui::RadioButton("inspects its ray", &m_click_mode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("selects a node", &m_click_mode, 1);
    if (!m_bvh || m_bvh->nodes.empty()) {
        ImGui::TextWrapped("%s",
            m_render.error.empty() ? "The inspector and the explorer start once the BVH is built."
                                   : "No BVH to inspect (see the error above).");
        return;
    }
    if (ImGui::CollapsingHeader("Ray inspector", ImGuiTreeNodeFlags_DefaultOpen))
        draw_inspector_panel();
    if (ImGui::CollapsingHeader("BVH explorer", ImGuiTreeNodeFlags_DefaultOpen))
        draw_explorer_panel();
}

void BvhInspector::draw_inspector_panel()
{
    if (!m_pixel) {
        ImGui::TextWrapped("Click a pixel to trace its ray step by step with the BVH, builder, traversal and "
                           "intersector above (or start cg with --inspect X,Y).");
        return;
    }
    ImGui::Text("pixel (%d, %d)", m_pixel->x, m_pixel->y);
    ImGui::SameLine();
    if (ImGui::Button("clear"))
        m_pixel.reset();
    ImGui::SameLine();
    if (ImGui::Button("save inspection"))
        save_inspection();
    if (!m_save_message.empty())
        ImGui::TextWrapped("%s", m_save_message.c_str());
    if (!m_message.empty())
        ImGui::TextColored(error_colour, "%s", m_message.c_str());
    if (!m_pixel || !m_trace) {
        if (m_message.empty())
            ImGui::TextUnformatted("waiting for the picture of this BVH ...");
        return;
    }
    const BvhTrace& trace = *m_trace;
    const std::vector<std::string> lines = describe_trace(trace);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const bool bad = (i == 0 && !trace.error.empty()) || lines[i].rfind("note:", 0) == 0;
        if (bad)
            ImGui::TextColored(i == 0 && !trace.error.empty() ? error_colour : note_colour, "%s", lines[i].c_str());
        else
            ImGui::TextWrapped("%s", lines[i].c_str());
    }
    if (m_trace_microseconds >= 0.0)
        ImGui::Text("query %.2f us unrecorded (the time view's measure)", m_trace_microseconds);
    if (trace.steps.empty())
        return;

    const int count = static_cast<int>(trace.steps.size());
    int shown = m_step + 1;
    if (ImGui::SliderInt("step", &shown, 1, count)) {
        set_step(shown - 1);
        m_playing = false;
    }
    if (ImGui::ArrowButton("previous", ImGuiDir_Left)) {
        set_step(m_step - 1);
        m_playing = false;
    }
    ImGui::SameLine();
    if (ImGui::ArrowButton("next", ImGuiDir_Right)) {
        set_step(m_step + 1);
        m_playing = false;
    }
    ImGui::SameLine();
    if (ImGui::Button(m_playing ? "pause" : "play")) {
        m_playing = !m_playing;
        m_play_every_frame = false;
        if (m_playing && m_step >= last_step())
            m_step = 0;
    }
    ImGui::SameLine();
    ImGui::Checkbox("loop", &m_loop);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90.0f);
    ImGui::SliderFloat("steps/s", &m_steps_per_second, 1.0f, 60.0f, "%.0f");
    ImGui::TextDisabled("Left/Right arrows: step, Home/End: first/last");
    const TraceStep& current = trace.steps[static_cast<std::size_t>(m_step)];
    ImGui::TextWrapped("%d: %s", m_step + 1, describe_step(current, *m_bvh).c_str());
    if (std::isfinite(current.best_t))
        ImGui::Text("nearest hit so far: triangle %d at t %.4g", current.best_triangle, double(current.best_t));
    else
        ImGui::TextUnformatted("nearest hit so far: none");

    ImGui::BeginChild("steps", ImVec2(0.0f, 12.5f * ImGui::GetTextLineHeightWithSpacing()), true,
        ImGuiWindowFlags_HorizontalScrollbar);
    const float line = ImGui::GetTextLineHeightWithSpacing();
    if (m_scroll_to_step) {
        ImGui::SetScrollY(std::max(0.0f, float(m_step) * line - 100.0f));
        m_scroll_to_step = false;
    }
    ImGuiListClipper clipper;
    clipper.Begin(count, line);
    while (clipper.Step())
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
            const TraceStep& step = trace.steps[static_cast<std::size_t>(i)];
            const std::string indent(static_cast<std::size_t>(std::min(step.depth, 30)), ' ');
            const std::string text = jobs::format("%4d ", i + 1) + indent + describe_step(step, *m_bvh);
            const bool coloured = step.kind == TraceStepKind::Enter || step.kind == TraceStepKind::Skip;
            if (coloured)
                ImGui::PushStyleColor(ImGuiCol_Text,
                    step.kind == TraceStepKind::Skip ? ImVec4(0.6f, 0.6f, 0.6f, 1.0f)
                                                     : imgui_colour(depth_colour(step.depth)));
            ImGui::PushID(i);
            if (ImGui::Selectable(text.c_str(), i == m_step)) {
                set_step(i);
                m_playing = false;
                m_scroll_to_step = false;
            }
            ImGui::PopID();
            if (coloured)
                ImGui::PopStyleColor();
        }
    ImGui::EndChild();
    ImGui::TextDisabled("recorded in %.2f ms; the last change drawn and composed in %.1f ms", m_trace_seconds * 1e3,
        m_compose_milliseconds);
}

void BvhInspector::save_inspection()
{
    if (!m_pixel || !m_trace || !m_bvh)
        return;
    try {
        const std::filesystem::path folder = cglib::default_output_dir();
        std::filesystem::create_directories(folder);
        const std::string name = "viewer_" + jobs::inspection_name(*m_pixel);
        if (const Image* shown = picture())
            shown->save((folder / (name + ".png")).string());
        std::ofstream text(folder / (name + ".txt"), std::ios::binary);
        text << jobs::inspection_text(*m_trace, *m_bvh,
            { jobs::format(
                "pixel (%d, %d), step %d of %zu shown", m_pixel->x, m_pixel->y, m_step + 1, m_trace->steps.size()) });
        if (!text)
            throw std::runtime_error((folder / (name + ".txt")).string() + ": cannot write");
        m_save_message = "saved " + (folder / name).string() + ".png and .txt";
    } catch (const std::exception& e) {
        m_save_message = e.what();
    }
}

} // namespace cglib::gui
