// The shape of a built BVH and what the explorer shows about a node (see bvh_topology.h).
#include <cglib/rt/bvh_topology.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

namespace cglib {

BvhTopology::BvhTopology(const BVH& bvh)
{
    const std::size_t count = bvh.nodes.size();
    parent.assign(count, -1);
    depth.assign(count, 0);
    leaf_of_position.assign(bvh.triangle_indices.size(), -1);
    if (count == 0)
        return;
    post_order.reserve(count);
    // Depth first with an explicit stack (a student's tree may be deep); a node is written
    // to post_order when it is taken the second time, after its children.
    std::vector<std::pair<int, bool>> stack { { 0, false } };
    while (!stack.empty()) {
        const auto [index, children_done] = stack.back();
        stack.pop_back();
        const BVH::Node& node = bvh.nodes[static_cast<std::size_t>(index)];
        if (children_done || node.left < 0) {
            post_order.push_back(index);
            if (node.left < 0)
                for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i)
                    leaf_of_position[static_cast<std::size_t>(i)] = index;
            continue;
        }
        stack.emplace_back(index, true);
        for (const int child : { node.right, node.left }) {
            parent[static_cast<std::size_t>(child)] = index;
            depth[static_cast<std::size_t>(child)] = depth[static_cast<std::size_t>(index)] + 1;
            stack.emplace_back(child, false);
        }
    }
    int deepest = 0;
    for (const int d : depth)
        deepest = std::max(deepest, d);
    levels.assign(static_cast<std::size_t>(deepest) + 1, {});
    for (std::size_t i = 0; i < count; ++i)
        levels[static_cast<std::size_t>(depth[i])].push_back(static_cast<int>(i));
}

bool BvhTopology::is_ancestor_or_self(int ancestor, int node) const
{
    if (ancestor < 0 || node < 0)
        return false;
    const int target_depth = depth[static_cast<std::size_t>(ancestor)];
    while (node >= 0 && depth[static_cast<std::size_t>(node)] > target_depth)
        node = parent[static_cast<std::size_t>(node)];
    return node == ancestor;
}

namespace {

// The bounds of the centres of a node's triangles.
void centre_bounds(const BVH& bvh, const BVH::Node& node, glm::vec3* lo, glm::vec3* hi)
{
    *lo = glm::vec3(std::numeric_limits<float>::infinity());
    *hi = glm::vec3(-std::numeric_limits<float>::infinity());
    for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i) {
        const glm::vec3& c = bvh.triangle_center(bvh.triangle_indices[static_cast<std::size_t>(i)]);
        if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)))
            continue; // a triangle with a non-finite vertex has no place
        *lo = glm::min(*lo, c);
        *hi = glm::max(*hi, c);
    }
}

} // namespace

NodeSplit infer_split(const BVH& bvh, int node_index)
{
    NodeSplit split;
    const BVH::Node& node = bvh.nodes.at(static_cast<std::size_t>(node_index));
    if (node.left < 0)
        return split;
    split.inner = true;
    glm::vec3 left_lo, left_hi, right_lo, right_hi;
    centre_bounds(bvh, bvh.nodes[static_cast<std::size_t>(node.left)], &left_lo, &left_hi);
    centre_bounds(bvh, bvh.nodes[static_cast<std::size_t>(node.right)], &right_lo, &right_hi);
    const glm::vec3 extent = node.aabb.extent();

    double best_gap = -1.0;
    for (int a = 0; a < 3; ++a) {
        // Either child may lie first along the axis (a student's builder may swap them).
        const bool left_first = left_hi[a] <= right_lo[a];
        const bool right_first = right_hi[a] <= left_lo[a];
        if (!left_first && !right_first)
            continue;
        const double gap = left_first ? double(right_lo[a]) - left_hi[a] : double(left_lo[a]) - right_hi[a];
        const double relative = extent[a] > 0.0f ? gap / extent[a] : 0.0;
        if (relative > best_gap) {
            best_gap = relative;
            split.axis = a;
            split.clean = true;
            split.position
                = left_first ? 0.5f * left_hi[a] + 0.5f * right_lo[a] : 0.5f * right_hi[a] + 0.5f * left_lo[a];
        }
    }
    if (split.clean)
        return split;
    double best_distance = -1.0;
    for (int a = 0; a < 3; ++a) {
        const double left_centre = 0.5 * (double(left_lo[a]) + left_hi[a]);
        const double right_centre = 0.5 * (double(right_lo[a]) + right_hi[a]);
        const double distance = std::abs(left_centre - right_centre) / std::max(double(extent[a]), 1e-30);
        if (distance > best_distance) {
            best_distance = distance;
            split.axis = a;
            split.position = static_cast<float>(0.5 * (left_centre + right_centre));
        }
    }
    return split;
}

double subtree_sah_cost(const BVH& bvh, int node_index)
{
    const double area = bvh.nodes.at(static_cast<std::size_t>(node_index)).aabb.surface_area();
    if (!(area > 0.0))
        return 0.0;
    double cost = 0.0;
    // The subtree's nodes: those that have node_index on their path to the root.
    std::vector<int> stack { node_index };
    while (!stack.empty()) {
        const BVH::Node& node = bvh.nodes[static_cast<std::size_t>(stack.back())];
        stack.pop_back();
        const double ratio = node.aabb.surface_area() / area;
        if (node.left < 0) {
            cost += ratio * node.num_triangles;
        } else {
            cost += ratio;
            stack.push_back(node.left);
            stack.push_back(node.right);
        }
    }
    return cost;
}

} // namespace cglib
