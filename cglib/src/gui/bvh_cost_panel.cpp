// The BVH panel's live trade-off (see gui/bvh_cost_panel.h).
#include <cglib/gui/bvh_cost_panel.h>

#include <cglib/jobs/methods.h>
#include <cglib/rt/bvh_statistics.h>

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>

namespace cglib::gui {
namespace {

constexpr int bins = 32;
// Rays per measurement: a grid over the frame. Without a traversal's own count, the boxes a
// ray meets are counted by testing every node, which costs more per ray.
int sampled_rays(const jobs::BvhConfig& config)
{
    return jobs::bvh_traversal_method(config.traversal).box_tests ? 4096 : 1024;
}

// The value below which 99% of `values` lie: the histograms' right end, so that a few
// preempted rays do not squeeze all others into the first bin.
float percentile_99(std::vector<float> values)
{
    if (values.empty())
        return 0.0f;
    const size_t k = size_t(0.99 * double(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
    return values[k];
}

bool same_tree(const std::weak_ptr<const BVH>& a, const std::shared_ptr<const BVH>& b)
{
    return !a.owner_before(b) && !b.owner_before(a);
}

} // namespace

std::vector<float> histogram(const std::vector<float>& values, int bin_count, float largest)
{
    std::vector<float> heights(size_t(std::max(1, bin_count)), 0.0f);
    for (float v : values) {
        const double position = largest > 0.0f ? double(v) / double(largest) * double(heights.size()) : 0.0;
        // Below 0 counts as 0; beyond the end, and NaN, as the last bin.
        const size_t bin = position < 0.0       ? 0
            : position < double(heights.size()) ? size_t(position)
                                                : heights.size() - 1;
        heights[bin] += 1.0f;
    }
    return heights;
}

jobs::BvhConfig other_builder(const jobs::BvhConfig& config)
{
    const std::vector<jobs::BvhBuilderMethod>& builders = jobs::bvh_builders();
    std::size_t next = 0;
    for (std::size_t i = 0; i < builders.size(); ++i)
        if (builders[i].name == config.builder)
            next = (i + 1) % builders.size();
    jobs::BvhConfig other = config;
    other.builder = builders[next].name;
    other.max_triangles_in_leaf = BVH::MAX_TRIANGLES_IN_LEAF;
    return other;
}

BvhCostPanel::BvhCostPanel(std::function<void()> wake)
    : m_wake(wake)
    , m_worker(wake)
{
}

BvhCostPanel::~BvhCostPanel() = default;

std::size_t BvhCostPanel::memory_bytes() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_other_tree)
        return 0;
    const BvhStatistics s = bvh_statistics(*m_other_tree);
    return std::size_t(s.bytes_per_triangle * s.triangles);
}

void BvhCostPanel::measure(const std::shared_ptr<const BVH>& bvh, const jobs::BvhConfig& config, const Camera& camera,
    bool compare, const std::atomic<bool>& cancelled)
{
    const std::vector<Ray> rays = jobs::sample_primary_rays(camera, sampled_rays(config));
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_activity = "measuring this frame's rays";
    }
    Measured here { config.builder + " (this frame)", jobs::measure_ray_costs(*bvh, config, rays, &cancelled), 0.0 };
    if (cancelled)
        return;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_this = std::move(here);
        m_activity.clear();
    }
    m_wake();
    if (!compare || jobs::bvh_builders().size() < 2)
        return;

    const jobs::BvhConfig other = other_builder(config);
    std::shared_ptr<const BVH> tree;
    double build_seconds = 0.0;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_other_tree && m_other_soup == &bvh->soup() && m_other_config == other)
            tree = m_other_tree;
        else
            m_other_tree.reset(); // its memory goes before the new one is built
        m_activity
            = tree ? "measuring the other builder's rays" : "building the other builder's tree (" + other.builder + ")";
    }
    if (!tree) {
        try {
            const auto start = std::chrono::steady_clock::now();
            tree = jobs::build_bvh(bvh->shared_soup(), other);
            build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        } catch (const std::exception& e) {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_error = std::string("cannot build the other tree: ") + e.what();
            m_activity.clear();
            return;
        }
        std::lock_guard<std::mutex> lock(m_mutex);
        m_other_tree = tree;
        m_other_soup = &bvh->soup();
        m_other_config = other;
    }
    if (cancelled)
        return;
    Measured there { other.builder + " (other builder)", jobs::measure_ray_costs(*tree, other, rays, &cancelled),
        build_seconds };
    if (cancelled)
        return;
    std::lock_guard<std::mutex> lock(m_mutex);
    if (there.build_seconds == 0.0 && m_other)
        there.build_seconds = m_other->build_seconds; // the same tree as before
    m_other = std::move(there);
    m_activity.clear();
}

void BvhCostPanel::draw_column(const Measured& m, float largest_ns, float largest_tests)
{
    const float width = ImGui::GetContentRegionAvail().x;
    ImGui::TextUnformatted(m.label.c_str());
    const std::vector<float> time = histogram(m.costs.nanoseconds, bins, largest_ns);
    const std::string time_text = jobs::format("%.0f ns per ray", m.costs.mean_nanoseconds());
    ImGui::PlotHistogram(
        "##time", time.data(), int(time.size()), 0, time_text.c_str(), 0.0f, FLT_MAX, ImVec2(width, 60.0f));
    const std::vector<float> tests = histogram(m.costs.box_tests, bins, largest_tests);
    const std::string tests_text = jobs::format("%.1f boxes per ray", m.costs.mean_box_tests());
    ImGui::PlotHistogram(
        "##tests", tests.data(), int(tests.size()), 0, tests_text.c_str(), 0.0f, FLT_MAX, ImVec2(width, 60.0f));
    if (m.build_seconds > 0.0)
        ImGui::Text("built in %.2f s", m.build_seconds);
}

void BvhCostPanel::draw(
    const std::shared_ptr<const BVH>& bvh, const jobs::BvhConfig& config, const std::optional<Camera>& camera)
{
    ImGui::Separator();
    ImGui::TextUnformatted("Trade-off of this setting, frame just drawn");
    if (jobs::bvh_builders().size() > 1)
        ImGui::Checkbox("compare with the other builder", &m_compare);
    // A new frame (or the comparison switched on) is measured; the last numbers stay
    // until then.
    if (bvh && camera
        && (!same_tree(m_asked_bvh, bvh) || !m_asked_camera || *m_asked_camera != camera->view()
            || m_compare != m_asked_compare)) {
        m_asked_bvh = bvh;
        m_asked_camera = camera->view();
        m_asked_compare = m_compare;
        m_worker.cancel();
        const bool compare = m_compare;
        const Camera frame = *camera;
        const jobs::BvhConfig frame_config = config;
        m_worker.submit([this, bvh, frame_config, frame, compare](const std::atomic<bool>& cancelled) {
            measure(bvh, frame_config, frame, compare, cancelled);
        });
    }
    if (!m_compare) {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_other.reset();
        m_other_tree.reset();
    }

    std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_activity.empty())
        ImGui::TextDisabled("%s ...", m_activity.c_str());
    if (!m_error.empty())
        ImGui::TextWrapped("%s", m_error.c_str());
    if (!m_this) {
        ImGui::TextDisabled("(after the first complete frame)");
        return;
    }
    // One scale for both trees: the 99th percentile of either.
    std::vector<float> ns = m_this->costs.nanoseconds, tests = m_this->costs.box_tests;
    if (m_other) {
        ns.insert(ns.end(), m_other->costs.nanoseconds.begin(), m_other->costs.nanoseconds.end());
        tests.insert(tests.end(), m_other->costs.box_tests.begin(), m_other->costs.box_tests.end());
    }
    const float largest_ns = std::max(1.0f, percentile_99(ns)), largest_tests = std::max(1.0f, percentile_99(tests));
    ImGui::TextWrapped("%zu primary rays; histograms from 0 to %.0f ns per ray (top) and 0 to %.0f %s (bottom)",
        m_this->costs.nanoseconds.size(), double(largest_ns), double(largest_tests),
        m_this->costs.box_test_label.c_str());
    if (ImGui::BeginTable("##costs", m_other ? 2 : 1, ImGuiTableFlags_SizingStretchSame)) {
        ImGui::TableNextColumn();
        draw_column(*m_this, largest_ns, largest_tests);
        if (m_other) {
            ImGui::TableNextColumn();
            draw_column(*m_other, largest_ns, largest_tests);
        }
        ImGui::EndTable();
    }
    if (m_other)
        ImGui::Text("other / this: %.2fx the time, %.2fx the box tests",
            m_other->costs.mean_nanoseconds() / std::max(1e-9, m_this->costs.mean_nanoseconds()),
            m_other->costs.mean_box_tests() / std::max(1e-9, m_this->costs.mean_box_tests()));
}

} // namespace cglib::gui
