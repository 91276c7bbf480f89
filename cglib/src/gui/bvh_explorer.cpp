// The BVH scene's explorer (see bvh_inspector.h): the boxes of the nodes it shows, the
// frame's box tests per node that colour them, the node a click selects, and its panel.
#include <cglib/gui/bvh_inspector.h>

#include "bvh_inspector_support.h"

#include <cglib/jobs/inspect_job.h>
#include <cglib/rt/triangle_intersection.h>

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace cglib::gui {
namespace {

const char* const show_labels[3] = { "nothing", "the nodes at one depth", "all leaves" };
const char* const colour_labels[3] = { "depth", "triangle count", "share of the frame's box tests" };
const char* const axis_names[3] = { "x", "y", "z" };
// The explorer draws at most this many boxes (a frame's worth of lines stays fast).
constexpr int max_drawn_boxes = 40000;
constexpr int max_drawn_leaves_by_share = 3000;

std::string vec_text(const glm::vec3& v)
{
    return jobs::format("(%.4g, %.4g, %.4g)", double(v.x), double(v.y), double(v.z));
}

} // namespace

// =========================================================================================
// What the explorer shows
// =========================================================================================

void BvhInspector::set_explorer(ExplorerShows shows, int depth, ExplorerColours colours)
{
    m_show = static_cast<int>(shows);
    m_depth = std::clamp(depth, 0, std::max(0, m_topology.max_depth()));
    m_colour_by = static_cast<int>(colours);
}

void BvhInspector::select_node(int node)
{
    m_selected = m_bvh && node >= 0 && node < static_cast<int>(m_bvh->nodes.size()) ? node : -1;
}

// =========================================================================================
// Frame counts
// =========================================================================================

void BvhInspector::update_counts()
{
    const std::optional<ViewKey> key = view_key();
    std::lock_guard<std::mutex> lock(m_counts_mutex);
    // A count of an earlier BVH is dropped (its nodes are not this tree's).
    if (m_new_counts && m_new_counts_key.bvh != m_bvh_generation)
        m_new_counts.reset();
    if (m_new_counts) {
        m_counts = std::move(m_new_counts);
        m_new_counts.reset();
        m_counts_key = m_new_counts_key;
        m_counting = false;
        ++m_counts_generation;
        // Sums over subtrees: children come before their parent in post order.
        m_subtree_box_tests = m_counts->box_tests;
        for (const int node : m_topology.post_order) {
            const BVH::Node& n = m_bvh->nodes[static_cast<std::size_t>(node)];
            if (n.left >= 0)
                m_subtree_box_tests[static_cast<std::size_t>(node)]
                    += m_subtree_box_tests[static_cast<std::size_t>(n.left)]
                    + m_subtree_box_tests[static_cast<std::size_t>(n.right)];
        }
    }
    const bool wanted = m_colour_by == 2 && (m_show != 0 || m_selected >= 0);
    if (m_counting && (!key || !(*m_counting_key == *key))) {
        m_counter.cancel(); // the view changed: that count is of no use
        m_counting = false;
    }
    // Counted after the render is complete, so that the two do not share the cores.
    if (!wanted || !key || m_counting || !m_scene->picture_complete() || (m_counts_key && *m_counts_key == *key))
        return;
    m_counting = true;
    m_counting_key = key;
    m_counts_error.clear();
    m_counts_stride = jobs::counting_stride(key->width, key->height);
    m_counter.submit([this, view = *key, bvh = m_bvh, stride = m_counts_stride](const std::atomic<bool>& cancelled) {
        std::shared_ptr<const NodeCounts> counts;
        std::string error;
        try {
            const Camera camera(view.camera, view.width, view.height);
            counts = std::make_shared<const NodeCounts>(
                jobs::frame_node_counts(*bvh, view.config, camera, stride, 0, &cancelled, &m_counts_progress));
        } catch (const std::exception& e) {
            error = e.what();
        }
        std::lock_guard<std::mutex> job_lock(m_counts_mutex);
        if (cancelled)
            return;
        if (!error.empty()) {
            m_counts_error = error;
            m_counts_key = view; // not tried again for this view
            m_counting = false;
            return;
        }
        m_new_counts = std::move(counts);
        m_new_counts_key = view;
    });
}

// =========================================================================================
// The explorer's boxes
// =========================================================================================

void BvhInspector::draw_explorer(const OverlayKey& key)
{
    m_explorer_layer.clear();
    m_shown_boxes = 0;
    if (!key.bvh)
        return;
    const Camera camera(key.camera, key.width, key.height);
    std::vector<int> nodes;
    if (m_show == 1 && m_depth < static_cast<int>(m_topology.levels.size()))
        nodes = m_topology.levels[static_cast<std::size_t>(m_depth)];
    if (m_show == 2)
        for (const int node : m_topology.post_order)
            if (m_bvh->nodes[static_cast<std::size_t>(node)].left < 0)
                nodes.push_back(node);
    // The scale of the colours: the largest value among the boxes shown.
    const auto value = [&](int node) -> double {
        if (m_colour_by == 1)
            return m_bvh->nodes[static_cast<std::size_t>(node)].num_triangles;
        if (m_colour_by == 2 && !m_subtree_box_tests.empty())
            return double(m_subtree_box_tests[static_cast<std::size_t>(node)]);
        return 0.0;
    };
    const bool by_share = m_colour_by == 2 && !m_subtree_box_tests.empty();
    // All leaves by their share: only those the frame's rays tested, the hottest first, so
    // that the few that cost most stand out of the many.
    const int most = m_show == 2 && by_share ? max_drawn_leaves_by_share : max_drawn_boxes;
    if (m_show == 2 && by_share)
        nodes.erase(std::remove_if(nodes.begin(), nodes.end(), [&](int n) { return value(n) <= 0.0; }), nodes.end());
    if (static_cast<int>(nodes.size()) > most) {
        // Too many to draw: those with the largest values (the hot ones).
        std::nth_element(
            nodes.begin(), nodes.begin() + most, nodes.end(), [&](int a, int b) { return value(a) > value(b); });
        nodes.resize(static_cast<std::size_t>(most));
    }
    double top = 0.0, least = std::numeric_limits<double>::infinity();
    for (const int node : nodes) {
        top = std::max(top, value(node));
        if (value(node) > 0.0)
            least = std::min(least, value(node));
    }
    const glm::vec3 unknown(0.3f);
    const auto colour = [&](int node) {
        if (m_colour_by == 0)
            return depth_colour(m_topology.depth[static_cast<std::size_t>(node)]);
        if (m_colour_by == 2 && !by_share)
            return unknown;
        if (!(top > 0.0))
            return scale_colour(0.0f);
        // Box tests spread over orders of magnitude: a logarithmic scale from the fewest to
        // the most among the boxes shown tells them apart.
        if (by_share)
            return scale_colour(value(node) <= 0.0 || !(top > least)
                    ? 0.0f
                    : float(std::log(value(node) / least) / std::log(top / least)));
        return scale_colour(float(value(node) / top));
    };
    m_shown_boxes = static_cast<int>(nodes.size());
    draw_nodes(m_explorer_layer, camera, *m_bvh, nodes, colour, m_selected);
}

// =========================================================================================
// Selecting a node
// =========================================================================================

void BvhInspector::select_node_at(glm::ivec2 pixel)
{
    const std::optional<ViewKey> key = view_key();
    if (!key || pixel.x < 0 || pixel.y < 0 || pixel.x >= key->width || pixel.y >= key->height)
        return;
    const Ray ray = jobs::pixel_ray(Camera(key->camera, key->width, key->height), pixel);
    // The surface under the pixel, found by testing every triangle, so that selecting works
    // whatever the traversal being studied does: its node at the depth shown, else its leaf.
    const WatertightRay watertight(ray);
    float nearest = ray.tmax;
    int position = -1;
    const std::vector<BVH::LeafTriangle>& triangles = m_bvh->leaf_triangles();
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        TriangleHit hit;
        if (intersect_watertight(
                watertight, triangles[i].v0, triangles[i].v1, triangles[i].v2, ray.tmin, nearest, &hit)) {
            nearest = hit.t;
            position = static_cast<int>(i);
        }
    }
    if (position >= 0) {
        int node = m_topology.leaf_of_position[static_cast<std::size_t>(position)];
        while (m_show == 1 && node >= 0 && m_topology.depth[static_cast<std::size_t>(node)] > m_depth)
            node = m_topology.parent[static_cast<std::size_t>(node)];
        m_selected = node;
        return;
    }
    // Nothing hit: the node at the depth shown whose box the ray enters first.
    if (m_depth >= static_cast<int>(m_topology.levels.size()))
        return;
    const RaySlabs slabs(ray);
    float first = std::numeric_limits<float>::infinity();
    for (const int node : m_topology.levels[static_cast<std::size_t>(m_depth)]) {
        float t = 0.0f;
        if (m_bvh->nodes[static_cast<std::size_t>(node)].aabb.intersect(slabs, ray.tmin, ray.tmax, &t) && t < first) {
            first = t;
            m_selected = node;
        }
    }
}

// =========================================================================================
// Panel
// =========================================================================================

void BvhInspector::draw_explorer_panel()
{
    const BVH& bvh = *m_bvh;
    ImGui::Combo("show", &m_show, show_labels, 3);
    ImGui::BeginDisabled(m_show != 1);
    ImGui::SliderInt("depth", &m_depth, 0, std::max(0, m_topology.max_depth()));
    m_depth = std::clamp(m_depth, 0, std::max(0, m_topology.max_depth()));
    ImGui::EndDisabled();
    ImGui::Combo("colour by", &m_colour_by, colour_labels, 3);
    if (m_show != 0) {
        const std::size_t all = m_show == 1 && m_depth < int(m_topology.levels.size())
            ? m_topology.levels[std::size_t(m_depth)].size()
            : std::size_t(
                std::count_if(bvh.nodes.begin(), bvh.nodes.end(), [](const BVH::Node& n) { return n.left < 0; }));
        if (std::size_t(m_shown_boxes) < all)
            ImGui::Text("%d boxes drawn of %zu (those with the largest values)", m_shown_boxes, all);
        else
            ImGui::Text("%d boxes drawn", m_shown_boxes);
        if (m_colour_by == 2)
            ImGui::TextDisabled("colour: logarithmic from few (purple) to most (yellow) box tests");
    }

    std::shared_ptr<const NodeCounts> counts;
    {
        std::lock_guard<std::mutex> lock(m_counts_mutex);
        counts = m_counts;
        if (m_colour_by == 2) {
            if (m_counting)
                ImGui::Text("counting box tests: %.0f%%", m_counts_progress.fraction() * 100.0);
            else if (!m_counts_error.empty())
                ImGui::TextColored(error_colour, "cannot count: %s", m_counts_error.c_str());
            else if (!counts)
                ImGui::TextUnformatted("box tests are counted once the picture is complete");
        }
    }
    if (counts && !m_subtree_box_tests.empty())
        ImGui::TextWrapped("frame: %llu box tests and %llu triangle tests of %llu rays (every %d. pixel in x and y)",
            static_cast<unsigned long long>(counts->total_box_tests),
            static_cast<unsigned long long>(counts->total_triangle_tests),
            static_cast<unsigned long long>(counts->rays), m_counts_stride);

    if (m_selected < 0 || m_selected >= static_cast<int>(bvh.nodes.size())) {
        ImGui::TextWrapped("Select a node: a click on the picture (with \"selects a node\") picks the node of the "
                           "surface under it at the depth shown; Up goes to the parent, Left and Right to the "
                           "children.");
        if (ImGui::Button("select the root"))
            m_selected = 0;
    } else {
        const BVH::Node& node = bvh.nodes[static_cast<std::size_t>(m_selected)];
        const int depth = m_topology.depth[static_cast<std::size_t>(m_selected)];
        ImGui::TextColored(imgui_colour(depth_colour(depth)), "node %d, depth %d, %s", m_selected, depth,
            node.left < 0 ? "leaf" : "inner node");
        ImGui::Text("%d triangle%s%s", node.num_triangles, node.num_triangles == 1 ? "" : "s",
            node.left < 0 ? "" : " in its subtree");
        const double area = node.aabb.surface_area(), root = bvh.nodes[0].aabb.surface_area();
        ImGui::Text("surface area %.4g (%.2f%% of the root's)", area, root > 0.0 ? 100.0 * area / root : 0.0);
        ImGui::Text("SAH cost of its subtree %.3f", subtree_sah_cost(bvh, m_selected));
        const NodeSplit split = infer_split(bvh, m_selected);
        if (split.inner)
            ImGui::TextWrapped("split along %s at %.4g%s", axis_names[split.axis], double(split.position),
                split.clean ? "" : " (the children's triangle centres overlap)");
        ImGui::TextWrapped("box %s to %s", vec_text(node.aabb.min).c_str(), vec_text(node.aabb.max).c_str());
        if (counts && !m_subtree_box_tests.empty() && counts->total_box_tests > 0) {
            const double total = double(counts->total_box_tests);
            ImGui::Text("box tests: %.2f%% of the frame's its own, %.2f%% in its subtree",
                100.0 * double(counts->box_tests[std::size_t(m_selected)]) / total,
                100.0 * double(m_subtree_box_tests[std::size_t(m_selected)]) / total);
            if (node.left < 0 && counts->total_triangle_tests > 0)
                ImGui::Text("triangle tests: %.2f%% of the frame's",
                    100.0 * double(counts->triangle_tests[std::size_t(m_selected)])
                        / double(counts->total_triangle_tests));
        }
        const int parent = m_topology.parent[static_cast<std::size_t>(m_selected)];
        ImGui::BeginDisabled(parent < 0);
        if (ImGui::Button("parent"))
            m_selected = parent;
        ImGui::EndDisabled();
        ImGui::BeginDisabled(node.left < 0);
        ImGui::SameLine();
        if (ImGui::Button("left child"))
            m_selected = node.left;
        ImGui::SameLine();
        if (ImGui::Button("right child"))
            m_selected = node.right;
        ImGui::EndDisabled();
        ImGui::SameLine();
        if (ImGui::Button("deselect"))
            m_selected = -1;
        if (m_selected >= 0 && m_show == 1)
            m_depth = m_topology.depth[static_cast<std::size_t>(m_selected)];
    }

    // The leaves that cost the frame most box tests: where to look first.
    if (counts && counts->total_box_tests > 0 && ImGui::TreeNode("leaves with the most box tests")) {
        std::vector<int> leaves;
        for (int i = 0; i < static_cast<int>(bvh.nodes.size()); ++i)
            if (bvh.nodes[static_cast<std::size_t>(i)].left < 0)
                leaves.push_back(i);
        const std::size_t top = std::min<std::size_t>(10, leaves.size());
        std::partial_sort(leaves.begin(), leaves.begin() + std::ptrdiff_t(top), leaves.end(),
            [&](int a, int b) { return counts->box_tests[std::size_t(a)] > counts->box_tests[std::size_t(b)]; });
        for (std::size_t i = 0; i < top; ++i) {
            const int leaf = leaves[i];
            const std::string label = jobs::format("leaf %d: %.2f%% of the box tests, %d triangles", leaf,
                100.0 * double(counts->box_tests[std::size_t(leaf)]) / double(counts->total_box_tests),
                bvh.nodes[std::size_t(leaf)].num_triangles);
            if (ImGui::Selectable(label.c_str(), leaf == m_selected))
                m_selected = leaf;
        }
        ImGui::TreePop();
    }
}

} // namespace cglib::gui
