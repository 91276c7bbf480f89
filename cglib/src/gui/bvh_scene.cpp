#include <cglib/gui/bvh_scene.h>

#include <cglib/core/asset_paths.h>
#include <cglib/core/heatmap.h>
#include <cglib/core/parallel.h>
#include <cglib/jobs/methods.h>
#include <cglib/rt/camera.h>
#include <cglib/rt/scene_file.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <glm/geometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <thread>
#include <utility>

namespace cglib::gui {
namespace {

using Clock = std::chrono::steady_clock;

// The coarse pass casts one ray per block of this many pixels squared: 1/64 of the rays,
// so a moved camera shows a picture at once.
constexpr int coarse_block = 8;
const char* const intersector_labels[2] = { "Moller-Trumbore", "watertight" };

// A choice among the methods of the registry by name, with the chosen one's description;
// with only one, its description alone. True if the choice changed.
template <class Method> bool method_choice(const char* label, std::string& chosen, const std::vector<Method>& methods)
{
    const Method* current = nullptr;
    for (const Method& m : methods)
        if (m.name == chosen)
            current = &m;
    if (methods.size() < 2) {
        ImGui::TextWrapped("%s: %s", label, current ? current->description.c_str() : chosen.c_str());
        return false;
    }
    bool changed = false;
    if (ImGui::BeginCombo(label, chosen.c_str())) {
        for (const Method& m : methods)
            if (ImGui::Selectable(m.name.c_str(), &m == current) && &m != current) {
                chosen = m.name;
                current = &m;
                changed = true;
            }
        ImGui::EndCombo();
    }
    if (current)
        ImGui::TextWrapped("%s", current->description.c_str());
    return changed;
}

std::size_t image_bytes(const Image* image)
{
    return image ? image->pixels().size() * sizeof(glm::vec4) : 0;
}

} // namespace

std::vector<std::string> BvhScene::image_ids()
{
    std::vector<std::string> ids;
    for (RenderMode mode : all_render_modes)
        ids.push_back(render_mode_file_name(mode));
    return ids;
}

BvhScene::BvhScene(const jobs::BvhOptions& options, const SceneContext& context)
    : m_context(context)
    , m_scene_path(jobs::bvh_scene_file(options))
    , m_fixed_width(options.width)
    , m_fixed_height(options.height)
    , m_start_camera(options.camera)
    , m_config(options.config)
    , m_exposure(options.exposure)
    , m_threads(options.threads)
    , m_cost_panel(context.wake)
    , m_worker(context.wake)
{
    jobs::check_bvh_options(options);
}

BvhScene::~BvhScene()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_quit = true;
    if (m_active_control)
        m_active_control->stop = true;
}

std::vector<ImageChoice> BvhScene::images() const
{
    std::vector<ImageChoice> choices;
    for (RenderMode mode : all_render_modes)
        choices.push_back({ render_mode_file_name(mode), render_mode_name(mode) });
    return choices;
}

void BvhScene::select_image(int index)
{
    if (index >= 0 && index < int(std::size(all_render_modes)))
        m_selected = index;
}

void BvhScene::set_picture_area(int width, int height)
{
    m_area_width = std::max(1, width);
    m_area_height = std::max(1, height);
}

BvhScene::RenderKey BvhScene::wanted_key() const
{
    RenderKey key;
    key.camera = m_camera;
    key.mode = all_render_modes[m_selected];
    key.width = m_fixed_width > 0 ? m_fixed_width : m_area_width;
    key.height = m_fixed_height > 0 ? m_fixed_height : m_area_height;
    // A heatmap's legend goes below the picture: together they fill the area at 100%.
    if (m_fixed_height == 0 && is_heatmap(key.mode))
        key.height = std::max(1, m_area_height - heatmap_legend_height(key.width));
    key.exposure = m_exposure;
    key.bvh_generation = m_bvh_generation;
    return key;
}

void BvhScene::update()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_camera_set && m_initial_camera) {
        m_camera = *m_initial_camera;
        m_camera_set = true;
    }
    m_wanted = wanted_key();
    m_wanted_config = m_config;
    m_wanted_threads = m_threads;
    // A render of another picture than the wanted one stops at once.
    if (m_active_control && m_active_key != m_wanted)
        m_active_control->stop = true;

    const bool up_to_date = m_soup && m_bvh && m_bvh_config == m_wanted_config && m_done_key && *m_done_key == m_wanted;
    const bool work_left = m_error.empty() && !m_quit && (!m_soup || (m_camera_set && !up_to_date));
    if (work_left && !m_pump_active) {
        m_pump_active = true;
        m_worker.submit([this](const std::atomic<bool>& cancelled) { pump(cancelled); });
    }

    // Finished tiles of a colour render show at the next frame. While the UI's copy is
    // shown, only the rows they changed are copied (and converted and uploaded by the view).
    if (m_live_dirty) {
        const bool same_picture = m_live_shown && m_shown == m_live_shown && m_live_shown->width() == m_live.width()
            && m_live_shown->height() == m_live.height();
        if (same_picture) {
            const std::size_t width = std::size_t(m_live.width());
            std::copy(m_live.pixels().begin() + std::ptrdiff_t(std::size_t(m_dirty_first) * width),
                m_live.pixels().begin() + std::ptrdiff_t(std::size_t(m_dirty_end) * width),
                m_live_shown->pixels().begin() + std::ptrdiff_t(std::size_t(m_dirty_first) * width));
            m_shown_change = PictureChange { m_shown_version, m_dirty_first, m_dirty_end };
        } else {
            if (m_live_shown)
                *m_live_shown = m_live; // same size: no new allocation
            else
                m_live_shown = std::make_shared<Image>(m_live);
            m_shown_change.reset();
        }
        m_shown = m_live_shown;
        m_shown_key = m_active_key;
        ++m_shown_version;
        m_live_dirty = false;
    }
    if (m_latest_version != m_taken_version) {
        m_shown = m_latest;
        m_shown_key = m_latest_key;
        ++m_shown_version;
        m_shown_change.reset();
        m_taken_version = m_latest_version;
    }
    m_complete = up_to_date && m_latest_final && m_shown == m_latest;
}

void BvhScene::pump(const std::atomic<bool>& cancelled)
{
    std::unique_lock<std::mutex> lock(m_mutex);
    while (!cancelled && !m_quit && m_error.empty()) {
        if (!m_soup) {
            m_activity = "loading " + m_scene_path;
            const int width = m_fixed_width > 0 ? m_fixed_width : m_area_width;
            const int height = m_fixed_height > 0 ? m_fixed_height : m_area_height;
            lock.unlock();
            std::shared_ptr<const TriangleSoup> soup;
            CameraView camera;
            float size = 1.0f;
            std::string error;
            const auto start = Clock::now();
            try {
                SceneFile scene = jobs::load_bvh_scene(m_scene_path);
                camera = jobs::choose_camera(m_start_camera, scene, m_scene_path, width, height);
                glm::vec3 lo, hi;
                jobs::soup_bounds(scene.soup, &lo, &hi);
                size = std::max(1e-3f, glm::length(hi - lo));
                soup = std::make_shared<const TriangleSoup>(std::move(scene.soup));
            } catch (const std::exception& e) {
                error = e.what();
            }
            const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
            lock.lock();
            if (!error.empty()) {
                m_error = error;
                break;
            }
            m_scene_size = size;
            m_initial_camera = camera;
            m_soup = soup;
            m_load_seconds = seconds;
            m_context.wake();
            continue;
        }
        if (!m_camera_set)
            break; // the UI picks the camera in update() and starts the work again

        if (!m_bvh || m_bvh_config != m_wanted_config) {
            const jobs::BvhConfig config = m_wanted_config;
            const std::shared_ptr<const TriangleSoup> soup = m_soup;
            m_activity = "building the BVH (" + config.builder + " builder)";
            m_bvh.reset(); // its memory goes before the new one is built
            lock.unlock();
            std::shared_ptr<const BVH> bvh;
            BvhStatistics statistics;
            std::string error;
            const auto start = Clock::now();
            try {
                bvh = jobs::build_bvh(soup, config);
                statistics = bvh_statistics(*bvh);
            } catch (const std::exception& e) {
                error = m_scene_path + ": cannot build a BVH: " + e.what();
            }
            const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
            lock.lock();
            if (!error.empty()) {
                m_error = error;
                break;
            }
            m_bvh = bvh;
            m_bvh_config = config;
            m_bvh_statistics = statistics;
            m_build_seconds = seconds;
            ++m_bvh_generation;
            m_context.wake();
            continue;
        }

        RenderKey key = m_wanted;
        key.bvh_generation = m_bvh_generation;
        if (m_done_key && *m_done_key == key)
            break;
        const PassResult coarse = render_pass(key, coarse_block, lock);
        if (coarse == PassResult::Failed)
            break;
        if (coarse == PassResult::Stopped)
            continue;
        const PassResult fine = render_pass(key, 1, lock);
        if (fine == PassResult::Failed)
            break;
        if (fine == PassResult::Done)
            m_done_key = key;
    }
    m_activity.clear();
    m_pump_active = false;
}

BvhScene::PassResult BvhScene::render_pass(const RenderKey& key, int pixel_block, std::unique_lock<std::mutex>& lock)
{
    const std::shared_ptr<const BVH> bvh = m_bvh;
    const BvhQueries queries = jobs::bvh_queries(m_bvh_config);
    RenderSettings settings;
    settings.mode = key.mode;
    settings.threads = m_wanted_threads;
    settings.pixel_block = pixel_block;
    settings.exposure = key.exposure;
    std::optional<Renderer> renderer;
    std::optional<cglib::Camera> camera;
    try {
        renderer.emplace(*bvh, queries, settings);
        camera.emplace(key.camera, key.width, key.height);
        jobs::check_render(key.width, key.height, key.mode, m_bvh_statistics.depth, 1, m_wanted_threads); // fine pass
    } catch (const std::exception& e) {
        m_error = std::string("cannot render: ") + e.what();
        return PassResult::Failed;
    }

    const bool colour = !is_heatmap(key.mode);
    // Tiles not yet rendered show what was there: the coarse pass over the last picture
    // of the same size, the fine pass over the coarse one.
    if (colour && !(m_live.width() == key.width && m_live.height() == key.height))
        m_live = Image(key.width, key.height);
    RenderControl control;
    control.max_tests = jobs::tests_within(jobs::max_work());
    control.on_tile_done = [this, colour](const Tile& tile) {
        if (!colour)
            return;
        std::lock_guard<std::mutex> tile_lock(m_mutex);
        for (int y = tile.y0; y < tile.y1; ++y)
            std::copy(&m_frame.color.pixel(tile.x0, y), &m_frame.color.pixel(tile.x0, y) + (tile.x1 - tile.x0),
                &m_live.pixel(tile.x0, y));
        m_dirty_first = m_live_dirty ? std::min(m_dirty_first, tile.y0) : tile.y0;
        m_dirty_end = m_live_dirty ? std::max(m_dirty_end, tile.y1) : tile.y1;
        m_live_dirty = true;
        m_context.wake();
    };
    m_active_control = &control;
    m_active_key = key;
    m_activity = std::string("rendering ") + render_mode_name(key.mode) + (pixel_block > 1 ? ", coarse" : "");
    lock.unlock();

    RenderStatistics statistics;
    std::string error;
    Image display;
    try {
        statistics = renderer->render(*camera, m_frame, &control);
        if (statistics.completed)
            display = renderer->display_image(m_frame);
    } catch (const std::exception& e) {
        error = std::string("render failed: ") + e.what();
    }
    if (statistics.over_test_limit)
        error = std::string("cannot render: ")
            + jobs::over_limit_while_running(
                jobs::format("rendering %s at %dx%d", render_mode_name(key.mode), key.width, key.height),
                static_cast<double>(statistics.tests) * jobs::test_units, statistics.fraction_done, "of its pixels",
                statistics.threads)
                  .what();
    lock.lock();
    m_active_control = nullptr;
    if (!error.empty()) {
        m_error = error;
        return PassResult::Failed;
    }
    if (!statistics.completed)
        return PassResult::Stopped;
    m_latest = std::make_shared<const Image>(std::move(display));
    m_latest_key = key;
    ++m_latest_version;
    m_latest_final = pixel_block == 1;
    m_live_dirty = false;
    m_last_render = statistics;
    m_context.wake();
    return PassResult::Done;
}

BvhScene::ShownRender BvhScene::shown_render() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    ShownRender render;
    render.bvh = m_bvh;
    render.config = m_bvh_config;
    render.shown = m_shown != nullptr;
    render.current = render.shown && m_bvh && m_shown_key.bvh_generation == m_bvh_generation;
    const RenderKey& key = render.shown ? m_shown_key : m_wanted;
    if (render.shown || m_camera_set)
        render.camera = key.camera;
    render.width = key.width;
    render.height = key.height;
    render.mode = key.mode;
    render.error = m_error;
    return render;
}

SceneStatus BvhScene::status() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    SceneStatus status;
    status.busy = m_pump_active || m_cost_panel.busy();
    status.activity = m_activity;
    status.error = m_error;
    if (m_active_control)
        status.progress = float(m_active_control->progress.fraction());
    return status;
}

std::size_t BvhScene::memory_bytes() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    std::size_t bytes = 0;
    if (m_soup) {
        const TriangleSoup& soup = *m_soup;
        bytes += (soup.vertices.capacity() + soup.normals.capacity()) * sizeof(glm::vec3)
            + soup.material_ids.capacity() * sizeof(int) + soup.materials.size() * sizeof(Material);
    }
    if (m_bvh)
        bytes += std::size_t(m_bvh_statistics.bytes_per_triangle * m_bvh_statistics.triangles);
    // The render frame, the live copy and the UI's copy of it have the picture's size; the
    // shown picture too.
    bytes += 2 * image_bytes(&m_live) + image_bytes(m_live_shown.get()) + image_bytes(m_latest.get());
    return bytes + m_cost_panel.memory_bytes();
}

void BvhScene::reset_camera()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_initial_camera)
        m_camera = *m_initial_camera;
}

bool BvhScene::handle_picture_input(const PictureInput& input)
{
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (!m_camera_set)
            return false;
    }
    CameraView camera = m_camera;
    bool used = false;
    const glm::vec3 world_up(0.0f, 1.0f, 0.0f);

    // Orbit around the target: drag left and right turns about +y, up and down tilts.
    if (input.left_down && (input.cursor_delta.x != 0.0f || input.cursor_delta.y != 0.0f)) {
        const glm::vec3 offset = camera.eye - camera.target;
        const float radius = glm::length(offset);
        float yaw = std::atan2(offset.x, offset.z);
        float pitch = std::asin(std::clamp(offset.y / radius, -1.0f, 1.0f));
        yaw -= input.cursor_delta.x * 0.005f;
        pitch = std::clamp(pitch + input.cursor_delta.y * 0.005f, -1.5f, 1.5f);
        camera.eye = camera.target
            + radius * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
        camera.up = world_up;
        used = true;
    }
    if (input.left_down)
        used = true; // a click on the picture is the camera's, not the view's pan
    // Wheel: move towards the target (never onto it) or away from it.
    if (input.wheel != 0.0f) {
        const glm::vec3 offset = camera.eye - camera.target;
        camera.eye = camera.target + offset * std::pow(0.85f, input.wheel);
        used = true;
    }
    // WASD / QE fly eye and target together, at a fifth of the scene's size per second.
    if (input.key_down) {
        const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
        const glm::vec3 right = glm::normalize(glm::cross(forward, world_up));
        glm::vec3 move(0.0f);
        move += forward * float(input.key_down(GLFW_KEY_W) - input.key_down(GLFW_KEY_S));
        move += right * float(input.key_down(GLFW_KEY_D) - input.key_down(GLFW_KEY_A));
        move += world_up * float(input.key_down(GLFW_KEY_E) - input.key_down(GLFW_KEY_Q));
        if (move != glm::vec3(0.0f)) {
            const glm::vec3 step = move * (0.2f * m_scene_size * float(std::min(input.frame_seconds, 0.1)));
            camera.eye += step;
            camera.target += step;
            camera.up = world_up;
            used = true;
        }
        if (input.key_down(GLFW_KEY_R)) {
            reset_camera();
            return true;
        }
    }
    // Keep a camera the renderer accepts: finite, eye off the target, up not along the view.
    const glm::vec3 view = camera.target - camera.eye;
    const bool valid = std::isfinite(camera.eye.x + camera.eye.y + camera.eye.z) && glm::length(view) > 1e-6f
        && glm::length(glm::cross(glm::normalize(view), camera.up)) > 1e-3f;
    if (valid && !(camera == m_camera)) {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_camera = camera;
        m_wanted = wanted_key();
        if (m_active_control && m_active_key != m_wanted)
            m_active_control->stop = true; // the render restarts for the new camera at once
    }
    return used;
}

void BvhScene::save_picture()
{
    if (!m_shown) {
        m_save_message = "nothing to save yet";
        return;
    }
    try {
        const std::filesystem::path folder = cglib::default_output_dir();
        std::filesystem::create_directories(folder);
        const std::filesystem::path path
            = folder / (std::string("viewer_bvh_") + render_mode_file_name(all_render_modes[m_selected]) + ".png");
        m_shown->save(path.string());
        m_save_message = "saved " + path.string();
    } catch (const std::exception& e) {
        m_save_message = e.what();
    }
}

void BvhScene::draw_panel()
{
    ImGui::TextUnformatted("Camera: drag to orbit, WASD/QE to fly,\nwheel to zoom, R to reset");
    if (ImGui::Button("reset camera"))
        reset_camera();
    ImGui::SameLine();
    if (ImGui::Button("save image"))
        save_picture();
    if (!m_save_message.empty())
        ImGui::TextWrapped("%s", m_save_message.c_str());

    ImGui::Separator();
    if (method_choice("builder", m_config.builder, jobs::bvh_builders())) {
        const jobs::BvhBuilderMethod& builder = jobs::bvh_builder_method(m_config.builder);
        m_config.max_triangles_in_leaf
            = std::clamp(BVH::MAX_TRIANGLES_IN_LEAF, builder.min_leaf_size, builder.max_leaf_size);
    }
    const jobs::BvhBuilderMethod& builder = jobs::bvh_builder_method(m_config.builder);
    if (builder.min_leaf_size < builder.max_leaf_size)
        ImGui::SliderInt(
            "leaf size", &m_config.max_triangles_in_leaf, builder.min_leaf_size, std::min(builder.max_leaf_size, 32));
    int intersector = m_config.intersector == TriangleIntersector::Watertight ? 1 : 0;
    if (ImGui::Combo("intersector", &intersector, intersector_labels, 2))
        m_config.intersector = intersector == 1 ? TriangleIntersector::Watertight : TriangleIntersector::MollerTrumbore;
    method_choice("traversal", m_config.traversal, jobs::bvh_traversals());
    int threads = m_threads > 0 ? m_threads : cglib::thread_count();
    if (ImGui::SliderInt("threads", &threads, 1, std::max(1, int(std::thread::hardware_concurrency()))))
        m_threads = threads;
    ImGui::BeginDisabled(!is_heatmap(all_render_modes[m_selected]));
    ImGui::SliderFloat("heatmap exposure", &m_exposure, 0.1f, 10.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    m_exposure = std::clamp(m_exposure, 0.1f, 10.0f);
    ImGui::EndDisabled();

    ImGui::Separator();
    std::lock_guard<std::mutex> lock(m_mutex);
    ImGui::TextWrapped("%s", m_scene_path.c_str());
    if (m_soup)
        ImGui::Text("loaded in %.2f s", m_load_seconds);
    if (m_bvh) {
        const BvhStatistics& s = m_bvh_statistics;
        ImGui::Text("%d triangles, %d nodes, %d leaves", s.triangles, s.nodes, s.leaves);
        ImGui::Text("depth %d, SAH cost %.2f", s.depth, s.sah_cost);
        ImGui::Text("built in %.3f s, %.1f bytes per triangle", m_build_seconds, s.bytes_per_triangle);
    }
    if (m_last_render.rays > 0)
        ImGui::Text("last pass: %.3f s, %d thread(s), %.2f Mrays/s", m_last_render.seconds, m_last_render.threads,
            m_last_render.mrays_per_second());
    ImGui::Text("render %d x %d%s", m_wanted.width, m_wanted.height, m_fixed_width > 0 ? " (fixed)" : " (window)");
    // The trade-off of this setting, once the frame is complete (bvh_cost_panel.h).
    const bool frame_done = m_bvh && m_done_key && *m_done_key == m_wanted;
    m_cost_panel.draw(frame_done ? m_bvh : nullptr, m_bvh_config,
        frame_done ? std::optional<Camera>(Camera(m_done_key->camera, m_done_key->width, m_done_key->height))
                   : std::nullopt);
}

} // namespace cglib::gui
