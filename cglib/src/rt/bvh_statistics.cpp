// Counts, shape and SAH cost of a built BVH (see bvh_statistics.h).
#include <cglib/rt/bvh_statistics.h>

#include <algorithm>
#include <cstddef>
#include <utility>

namespace cglib {

BvhStatistics bvh_statistics(const BVH& bvh)
{
    BvhStatistics s;
    s.triangles = static_cast<int>(bvh.triangle_indices.size());
    s.nodes = static_cast<int>(bvh.nodes.size());
    const double root_area = bvh.nodes.empty() ? 0.0 : bvh.nodes[0].aabb.surface_area();
    // The BVH's constructor has checked the tree, so this walk needs no checks of its own.
    std::vector<std::pair<int, int>> stack; // (node, depth)
    if (!bvh.nodes.empty())
        stack.emplace_back(0, 0);
    while (!stack.empty()) {
        const auto [index, depth] = stack.back();
        stack.pop_back();
        const BVH::Node& node = bvh.nodes[static_cast<std::size_t>(index)];
        const double area_ratio = root_area > 0.0 ? node.aabb.surface_area() / root_area : 0.0;
        s.depth = std::max(s.depth, depth);
        if (node.left < 0) {
            ++s.leaves;
            const std::size_t size = static_cast<std::size_t>(node.num_triangles);
            if (size >= s.leaf_size_histogram.size())
                s.leaf_size_histogram.resize(size + 1, 0);
            ++s.leaf_size_histogram[size];
            s.sah_cost += area_ratio * node.num_triangles;
        } else {
            s.sah_cost += area_ratio;
            stack.emplace_back(node.left, depth + 1);
            stack.emplace_back(node.right, depth + 1);
        }
    }
    const std::size_t triangles = bvh.triangle_indices.size();
    const double bytes = double(bvh.nodes.size() * sizeof(BVH::Node)) + double(triangles * sizeof(int))
        + double(triangles * (sizeof(AABB) + sizeof(glm::vec3) + sizeof(BVH::LeafTriangle)));
    s.bytes_per_triangle = s.triangles > 0 ? bytes / s.triangles : 0.0;
    return s;
}

} // namespace cglib
