// The binned surface area heuristic builder (see bvh_sah_builder.h).
#include <cglib/methods/bvh_sah_builder.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cglib {
namespace {

constexpr int bin_count = 16;
// Below this depth every split is a median split, which bounds the depth by 64 + 31.
constexpr int sah_depth_limit = 64;
// Cost of one traversal step (two box tests) relative to one triangle test. Measured on
// the hall's primary rays: 1 gave leaves of 1 to 2 triangles and 2.6 Mrays/s per thread,
// 2 gives 3.4 Mrays/s and 4 gives 3.3.
constexpr double traversal_cost = 2.0;

struct Bin {
    AABB box;
    int count = 0;
};

// The bin of centre coordinate c, for bins of width 1 / scale starting at lo. Written so
// that NaN, infinities and rounding past the last bin all land in a valid bin without
// undefined behaviour; the builder only needs the mapping to be monotone and repeatable.
int bin_of(float c, float lo, float scale)
{
    const float f = (c - lo) * scale;
    if (!(f >= 0.0f))
        return 0;
    return f < float(bin_count) ? static_cast<int>(f) : bin_count - 1;
}

void build_node(BVH& bvh, int max_leaf, int node_idx, int depth)
{
    std::vector<BVH::Node>& nodes = bvh.nodes;
    const int first = nodes[static_cast<size_t>(node_idx)].triangle_idx;
    const int count = nodes[static_cast<size_t>(node_idx)].num_triangles;
    const auto begin = bvh.triangle_indices.begin() + first;
    const auto end = begin + count;

    AABB box;
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
    for (auto it = begin; it != end; ++it) {
        box.extend(bvh.triangle_aabb(*it));
        const glm::vec3& c = bvh.triangle_center(*it);
        if (std::isfinite(c.x)) { // centres are finite on all axes or +inf on all
            lo = glm::min(lo, c);
            hi = glm::max(hi, c);
        }
    }
    nodes[static_cast<size_t>(node_idx)].aabb = box;
    if (count == 1)
        return;

    // The best plane: axis and the last bin of the left part.
    double best_cost = std::numeric_limits<double>::infinity();
    int best_axis = -1, best_bin = -1;
    const double node_area = box.surface_area();
    if (depth < sah_depth_limit && node_area > 0.0) {
        for (int axis = 0; axis < 3; ++axis) {
            const float extent = hi[axis] - lo[axis];
            if (!(extent > 0.0f))
                continue;
            const float scale = bin_count / extent;
            std::array<Bin, bin_count> bins;
            for (auto it = begin; it != end; ++it) {
                Bin& bin = bins[static_cast<size_t>(bin_of(bvh.triangle_center(*it)[axis], lo[axis], scale))];
                bin.box.extend(bvh.triangle_aabb(*it));
                ++bin.count;
            }
            // right_cost[i]: area times count of bins i+1 .. end.
            std::array<double, bin_count> right_cost {};
            AABB right;
            int right_count = 0;
            for (int i = bin_count - 1; i > 0; --i) {
                right.extend(bins[static_cast<size_t>(i)].box);
                right_count += bins[static_cast<size_t>(i)].count;
                right_cost[static_cast<size_t>(i - 1)] = right.surface_area() * right_count;
            }
            AABB left;
            int left_count = 0;
            for (int i = 0; i < bin_count - 1; ++i) {
                left.extend(bins[static_cast<size_t>(i)].box);
                left_count += bins[static_cast<size_t>(i)].count;
                if (left_count == 0 || left_count == count)
                    continue;
                const double cost = traversal_cost
                    + (left.surface_area() * left_count + right_cost[static_cast<size_t>(i)]) / node_area;
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = axis;
                    best_bin = i;
                }
            }
        }
    }

    if (count <= max_leaf && double(count) <= best_cost)
        return; // a leaf is cheaper than any split

    int left_count = 0;
    if (best_axis >= 0) {
        const float lo_axis = lo[best_axis];
        const float scale = bin_count / (hi[best_axis] - lo[best_axis]);
        const auto middle = std::partition(
            begin, end, [&](int t) { return bin_of(bvh.triangle_center(t)[best_axis], lo_axis, scale) <= best_bin; });
        left_count = static_cast<int>(middle - begin);
    }
    if (left_count == 0 || left_count == count) {
        // No plane separates the centres (all equal, or too deep): split at the object
        // median along the widest axis of the centres, which always makes progress.
        const glm::vec3 extent = hi - lo;
        const int axis = !(extent.x >= extent.y && extent.x >= extent.z) ? (extent.y >= extent.z ? 1 : 2) : 0;
        left_count = count / 2;
        std::nth_element(begin, begin + left_count, end,
            [&](int a, int b) { return bvh.triangle_center(a)[axis] < bvh.triangle_center(b)[axis]; });
    }

    const int left = static_cast<int>(nodes.size());
    BVH::Node left_node, right_node;
    left_node.triangle_idx = first;
    left_node.num_triangles = left_count;
    right_node.triangle_idx = first + left_count;
    right_node.num_triangles = count - left_count;
    nodes.push_back(left_node);
    nodes.push_back(right_node);
    nodes[static_cast<size_t>(node_idx)].left = left;
    nodes[static_cast<size_t>(node_idx)].right = left + 1;
    build_node(bvh, max_leaf, left, depth + 1);
    build_node(bvh, max_leaf, left + 1, depth + 1);
}

void check_leaf_size(int max_triangles_in_leaf)
{
    if (max_triangles_in_leaf < min_sah_leaf_size || max_triangles_in_leaf > max_sah_leaf_size)
        throw std::invalid_argument("SAH builder: the leaf size must be in [" + std::to_string(min_sah_leaf_size) + ", "
            + std::to_string(max_sah_leaf_size) + "], got " + std::to_string(max_triangles_in_leaf));
}

} // namespace

void build_sah(BVH& bvh, int max_triangles_in_leaf)
{
    check_leaf_size(max_triangles_in_leaf);
    if (!bvh.nodes.empty())
        build_node(bvh, max_triangles_in_leaf, 0, 0);
}

BVH::Builder sah_builder(int max_triangles_in_leaf)
{
    check_leaf_size(max_triangles_in_leaf);
    return [max_triangles_in_leaf](BVH& bvh) { build_sah(bvh, max_triangles_in_leaf); };
}

} // namespace cglib
