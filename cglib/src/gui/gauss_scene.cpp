#include <cglib/gui/gauss_scene.h>

#include <cglib/core/kernel_arguments.h>

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace cglib::gui {
namespace {

using jobs::GaussMethod;
using jobs::GaussSetting;

// The sheet's two settings (as `cg --gauss` writes them) are settings 0 and 1.
constexpr int custom_setting = 2;
const char* const wrap_labels[3] = { "zero", "clamp", "repeat" };
// The custom entry's sigma when the command line gives none.
constexpr float default_custom_sigma = 2.0f;
// Results kept besides the one on screen: each is two images of the original's size.
constexpr size_t cached_results = 4;
// The panel's limits for the custom setting; larger 2D kernels take minutes. The command
// line may ask for more.
constexpr float panel_max_sigma = 16.0f;
constexpr int panel_max_kernel_size = 99;

std::size_t image_bytes(const Image* image)
{
    return image ? image->pixels().size() * sizeof(glm::vec4) : 0;
}

} // namespace

std::vector<std::string> GaussScene::image_ids()
{
    std::vector<std::string> ids = { "original" };
    for (const GaussSetting& s : jobs::sheet_gauss_settings())
        for (GaussMethod method : jobs::gauss_methods)
            ids.push_back(jobs::setting_id(s) + "_" + jobs::method_id(method));
    for (GaussMethod method : jobs::gauss_methods)
        ids.push_back(std::string("custom_") + jobs::method_id(method));
    return ids;
}

GaussScene::GaussScene(const jobs::GaussOptions& options, const SceneContext& context)
    : m_context(context)
    , m_image_path(jobs::gauss_image_file(options))
    , m_custom_sigma(options.sigma.value_or(default_custom_sigma))
    , m_custom_kernel_size(options.kernel_size.value_or(0))
    , m_wrap(options.wrap)
    , m_worker(context.wake)
{
    jobs::check_gauss_options(options);
}

GaussScene::~GaussScene() = default;

int GaussScene::setting_of(int image) const
{
    return image <= 0 ? -1 : (image - 1) / 2;
}

int GaussScene::method_of(int image) const
{
    return image <= 0 ? 0 : (image - 1) % 2;
}

int GaussScene::custom_kernel_size() const
{
    return m_custom_kernel_size > 0 ? m_custom_kernel_size : cglib::gaussian_kernel_size(m_custom_sigma);
}

GaussScene::Key GaussScene::key_of(int setting) const
{
    if (setting == custom_setting)
        return { m_custom_sigma, custom_kernel_size(), m_wrap };
    const GaussSetting s = jobs::sheet_gauss_settings()[static_cast<size_t>(setting)];
    return { s.sigma, s.kernel_size, m_wrap };
}

std::vector<ImageChoice> GaussScene::images() const
{
    const std::vector<std::string> ids = image_ids();
    std::vector<ImageChoice> choices;
    for (size_t i = 0; i < ids.size(); ++i) {
        const int setting = setting_of(int(i));
        std::string label = "original";
        if (setting >= 0) {
            const Key key = key_of(setting);
            label = std::string(jobs::method_label(jobs::gauss_methods[method_of(int(i))])) + ": "
                + jobs::setting_label({ key.sigma, key.kernel_size }) + (setting == custom_setting ? " (custom)" : "");
        }
        choices.push_back({ ids[i], label });
    }
    return choices;
}

void GaussScene::select_image(int index)
{
    if (index >= 0 && index < int(image_ids().size()))
        m_selected = index;
}

void GaussScene::update()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_wanted_setting = setting_of(m_selected);
    m_wanted_method = method_of(m_selected);
    std::shared_ptr<const Image> wanted;
    bool failed = !m_load_error.empty();
    if (m_wanted_setting < 0) {
        wanted = m_original;
    } else {
        m_wanted_key = key_of(m_wanted_setting);
        if (const auto found = m_results.find(m_wanted_key); found != m_results.end()) {
            found->second.last_used = ++m_use_counter;
            wanted = found->second.filtered[m_wanted_method];
            failed = failed || !found->second.error.empty();
        }
    }
    // Work is left while the original is missing or, for a filter setting, either method
    // (the other one is needed for the comparison in the panel).
    bool work_left = !m_original;
    if (m_wanted_setting >= 0) {
        const auto found = m_results.find(m_wanted_key);
        work_left = work_left || found == m_results.end() || !found->second.filtered[0] || !found->second.filtered[1];
    }
    if (work_left && !failed && !m_pump_active) {
        m_pump_active = true;
        m_worker.submit([this](const std::atomic<bool>& cancelled) { pump(cancelled); });
    }
    // While the wanted picture is computed, the previous one stays on screen.
    if (wanted && wanted != m_shown) {
        m_shown = wanted;
        ++m_shown_version;
    }
    m_complete = wanted && wanted == m_shown;
}

void GaussScene::pump(const std::atomic<bool>& cancelled)
{
    std::unique_lock<std::mutex> lock(m_mutex);
    while (!cancelled) {
        if (!m_original) {
            m_activity = "loading " + m_image_path;
            lock.unlock();
            std::shared_ptr<const Image> original;
            std::string error;
            try {
                original = std::make_shared<const Image>(Image::load(m_image_path));
            } catch (const std::exception& e) {
                error = e.what();
            }
            lock.lock();
            m_original = original;
            m_load_error = error;
            if (!error.empty())
                break;
            m_context.wake();
            continue;
        }
        if (m_wanted_setting < 0)
            break;

        // The wanted method first, then the other one for the comparison.
        const Key key = m_wanted_key;
        Result& result = m_results[key];
        result.last_used = ++m_use_counter;
        int method = -1;
        if (!result.filtered[m_wanted_method])
            method = m_wanted_method;
        else if (!result.filtered[1 - m_wanted_method])
            method = 1 - m_wanted_method;
        if (method < 0 || !result.error.empty())
            break;

        m_activity = std::string("filtering ") + jobs::method_label(jobs::gauss_methods[method]) + ", "
            + jobs::setting_label({ key.sigma, key.kernel_size }) + ", " + wrap_labels[key.wrap];
        const std::shared_ptr<const Image> original = m_original;
        evict_old_results();
        lock.unlock();
        std::shared_ptr<const Image> filtered;
        double seconds = 0.0;
        std::string error;
        try {
            const auto start = std::chrono::steady_clock::now();
            filtered = std::make_shared<const Image>(
                jobs::gauss_filter(*original, { key.sigma, key.kernel_size }, key.wrap, jobs::gauss_methods[method]));
            seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        } catch (const std::exception& e) {
            error = std::string(jobs::method_label(jobs::gauss_methods[method])) + " filter failed: " + e.what();
        }
        lock.lock();
        Result& stored = m_results[key]; // evict_old_results never removes the wanted key
        stored.error = error;
        stored.filtered[method] = filtered;
        stored.seconds[method] = seconds;
        stored.last_method = method;
        if (stored.filtered[0] && stored.filtered[1])
            stored.max_difference = jobs::max_abs_difference(*stored.filtered[0], *stored.filtered[1]);
        m_context.wake();
    }
    m_activity.clear();
    m_pump_active = false;
}

void GaussScene::evict_old_results()
{
    while (m_results.size() > cached_results + 1) {
        auto oldest = m_results.end();
        for (auto it = m_results.begin(); it != m_results.end(); ++it)
            if (!(!(it->first < m_wanted_key) && !(m_wanted_key < it->first))
                && (oldest == m_results.end() || it->second.last_used < oldest->second.last_used))
                oldest = it;
        if (oldest == m_results.end())
            return;
        m_results.erase(oldest);
    }
}

bool GaussScene::picture_complete() const
{
    return m_complete;
}

SceneStatus GaussScene::status() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    SceneStatus status;
    status.busy = m_pump_active;
    status.activity = m_activity;
    status.error = m_load_error;
    if (status.error.empty() && m_wanted_setting >= 0)
        if (const auto found = m_results.find(m_wanted_key); found != m_results.end())
            status.error = found->second.error;
    return status;
}

std::size_t GaussScene::memory_bytes() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    std::size_t bytes = image_bytes(m_original.get());
    for (const auto& [key, result] : m_results)
        bytes += image_bytes(result.filtered[0].get()) + image_bytes(result.filtered[1].get());
    return bytes;
}

void GaussScene::draw_panel()
{
    int setting = setting_of(m_selected);
    int method = method_of(m_selected);
    const int old_setting = setting, old_method = method;

    ImGui::TextUnformatted("Setting");
    ImGui::RadioButton("original##setting", &setting, -1);
    const std::vector<GaussSetting> sheet_settings = jobs::sheet_gauss_settings();
    for (int s = 0; s < int(sheet_settings.size()); ++s) {
        const std::string label = "sheet: " + jobs::setting_label(sheet_settings[static_cast<size_t>(s)]);
        ImGui::RadioButton(label.c_str(), &setting, s);
    }
    ImGui::RadioButton("custom", &setting, custom_setting);

    ImGui::Indent();
    bool custom_changed = false;
    float sigma = m_custom_sigma;
    if (ImGui::SliderFloat("sigma", &sigma, 0.0f, panel_max_sigma, "%.2f px")) {
        m_custom_sigma = std::clamp(sigma, 0.0f, std::max(panel_max_sigma, m_custom_sigma));
        custom_changed = true;
    }
    bool automatic = m_custom_kernel_size == 0;
    if (ImGui::Checkbox("automatic kernel size, 2 ceil(3 sigma) + 1", &automatic)) {
        m_custom_kernel_size = automatic ? 0 : custom_kernel_size();
        custom_changed = true;
    }
    if (!automatic) {
        int size = m_custom_kernel_size;
        if (ImGui::InputInt("kernel size", &size, 2, 10)) {
            // Odd sizes only: an even step from an odd size stays odd; a typed even one goes up.
            size = std::clamp(size | 1, 1, std::max(panel_max_kernel_size, m_custom_kernel_size));
            m_custom_kernel_size = size;
            custom_changed = true;
        }
    } else {
        ImGui::Text("kernel size: %d", custom_kernel_size());
    }
    ImGui::Unindent();
    if (custom_changed)
        setting = custom_setting;

    ImGui::TextUnformatted("Method");
    ImGui::BeginDisabled(setting < 0);
    ImGui::RadioButton("2D (Image::filter)", &method, 0);
    ImGui::RadioButton("separable (Image::filter_separable)", &method, 1);
    ImGui::EndDisabled();

    int wrap = int(m_wrap);
    if (ImGui::Combo("wrap mode", &wrap, wrap_labels, 3))
        m_wrap = Image::WrapMode(wrap);

    if (setting != old_setting || method != old_method)
        m_selected = setting < 0 ? 0 : 1 + 2 * setting + method;

    ImGui::Separator();
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_original)
        ImGui::Text("%s\n%d x %d pixels", m_image_path.c_str(), m_original->width(), m_original->height());
    if (setting >= 0) {
        const Key key = key_of(setting);
        ImGui::Text(
            "Results for %s, %s", jobs::setting_label({ key.sigma, key.kernel_size }).c_str(), wrap_labels[key.wrap]);
        const auto found = m_results.find(key);
        // The trade of this setting: the last filter's time and its error against the other.
        if (found != m_results.end() && found->second.last_method >= 0) {
            const Result& r = found->second;
            const int last = r.last_method;
            ImGui::Text(
                "  last filter: %s, %.2f ms", jobs::method_label(jobs::gauss_methods[last]), r.seconds[last] * 1e3);
            if (r.max_difference >= 0.0f)
                ImGui::TextWrapped("  its largest error against %s: %.3g (%.2g 8-bit levels)",
                    jobs::method_label(jobs::gauss_methods[1 - last]), double(r.max_difference),
                    double(r.max_difference) * 255.0);
        }
        for (int m = 0; m < 2; ++m) {
            if (found != m_results.end() && found->second.filtered[m])
                ImGui::Text(
                    "  %-10s %10.2f ms", jobs::method_label(jobs::gauss_methods[m]), found->second.seconds[m] * 1e3);
            else
                ImGui::Text("  %-10s %10s", jobs::method_label(jobs::gauss_methods[m]), "...");
        }
        if (found != m_results.end() && found->second.max_difference >= 0.0f)
            ImGui::Text("  max |2D - separable| = %.3g", double(found->second.max_difference));
        else
            ImGui::TextUnformatted("  max |2D - separable| = ...");
    }
}

} // namespace cglib::gui
