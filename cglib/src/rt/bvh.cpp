// BVH: the triangles' boxes and centres that builders read, the check of what a builder
// made, and the leaf test of the sheet's traversal. The builders and the other queries
// have files of their own (see bvh.h).
#include "finite.h"

#include <cglib/rt/bvh.h>
#include <cglib/rt/bvh_trace.h>
#include <cglib/rt/triangle_intersection.h>

#include <climits>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

using cglib::is_finite;

BVH::BVH(std::shared_ptr<const TriangleSoup> soup, const Builder& build, cglib::TriangleIntersector intersector)
    : m_soup(std::move(soup))
    , m_intersector(intersector)
{
    if (!m_soup)
        throw std::invalid_argument("BVH: no triangle soup");
    if (m_soup->num_triangles() > static_cast<std::size_t>(INT_MAX))
        throw std::invalid_argument("BVH: more than 2^31 - 1 triangles");

    prepare_triangles();
    const int count = static_cast<int>(m_soup->num_triangles());
    triangle_indices.resize(static_cast<std::size_t>(count));
    std::iota(triangle_indices.begin(), triangle_indices.end(), 0);
    if (count > 0) {
        // No room is reserved: `nodes` grows as the builder pushes, as in the sheet's own
        // framework, so a builder that keeps a reference across push_back is caught (by
        // AddressSanitizer) instead of working by luck.
        Node root;
        root.triangle_idx = 0;
        root.num_triangles = count;
        nodes.push_back(root);
        build(*this);
    }
    check_tree();

    m_leaf_triangles.reserve(triangle_indices.size());
    for (const int index : triangle_indices) {
        const std::size_t t = static_cast<std::size_t>(index);
        m_leaf_triangles.push_back(
            { m_soup->vertices[3 * t], m_soup->vertices[3 * t + 1], m_soup->vertices[3 * t + 2] });
    }
}

void BVH::throw_not_a_triangle(int triangle) const
{
    throw std::out_of_range("BVH: " + std::to_string(triangle) + " is not a triangle number (the soup has "
        + std::to_string(m_triangle_centers.size()) + " triangles)");
}

void BVH::prepare_triangles()
{
    const std::size_t count = m_soup->num_triangles();
    m_triangle_boxes.reserve(count);
    m_triangle_centers.reserve(count);
    for (std::size_t t = 0; t < count; ++t) {
        const glm::vec3* v = &m_soup->vertices[3 * t];
        if (!is_finite(v[0]) || !is_finite(v[1]) || !is_finite(v[2])) {
            m_triangle_boxes.emplace_back();
            m_triangle_centers.emplace_back(std::numeric_limits<float>::infinity());
            continue;
        }
        // Padding is monotone, so the padded box of the three vertices is the padded box of
        // their exact bounds: two extends instead of three.
        const glm::vec3 lo = glm::min(glm::min(v[0], v[1]), v[2]);
        const glm::vec3 hi = glm::max(glm::max(v[0], v[1]), v[2]);
        AABB box;
        box.extend(lo);
        box.extend(hi);
        m_triangle_boxes.push_back(box);
        // The centre of the exact bounds: the padding is not quite symmetric, and the order
        // should not depend on it.
        m_triangle_centers.push_back(0.5f * lo + 0.5f * hi);
    }
}

// A builder (the sheet's build_bvh, a student's code) must leave a tree that the queries can
// walk without reading out of bounds or looping; anything else is reported here, with the
// node or entry named, instead of crashing a query later.
void BVH::check_tree() const
{
    const std::size_t count = m_soup->num_triangles();
    if (triangle_indices.size() != count)
        throw std::logic_error("BVH: triangle_indices holds " + std::to_string(triangle_indices.size())
            + " entries after the build, the soup has " + std::to_string(count) + " triangles");
    std::vector<bool> seen(count, false);
    for (std::size_t i = 0; i < count; ++i) {
        const int t = triangle_indices[i];
        if (t < 0 || static_cast<std::size_t>(t) >= count)
            throw std::logic_error("BVH: triangle_indices[" + std::to_string(i) + "] = " + std::to_string(t)
                + " is not a triangle number (0 to " + std::to_string(count - 1) + ")");
        if (seen[static_cast<std::size_t>(t)])
            throw std::logic_error("BVH: triangle " + std::to_string(t)
                + " appears twice in triangle_indices (again at " + std::to_string(i) + ")");
        seen[static_cast<std::size_t>(t)] = true;
    }
    if (count > 0 && nodes.empty())
        throw std::logic_error("BVH: the build left no nodes");

    const int node_count = static_cast<int>(nodes.size());
    std::vector<char> reached(nodes.size(), 0);
    std::vector<std::pair<int, int>> stack; // (node, depth)
    if (!nodes.empty())
        stack.emplace_back(0, 0);
    while (!stack.empty()) {
        const auto [index, depth] = stack.back();
        stack.pop_back();
        const Node& node = nodes[static_cast<std::size_t>(index)];
        const std::string name = "BVH: node " + std::to_string(index);
        if (reached[static_cast<std::size_t>(index)]++)
            throw std::logic_error(name + " is reached twice (the nodes do not form a tree)");
        if ((node.left < 0) != (node.right < 0))
            throw std::logic_error(name + " has one child (left " + std::to_string(node.left) + ", right "
                + std::to_string(node.right) + ")");
        if (node.left >= node_count || node.right >= node_count || (node.left < 0 && node.left != -1)
            || (node.right < 0 && node.right != -1))
            throw std::logic_error(name + " has a child index outside [0, " + std::to_string(node_count) + ")");
        if (node.triangle_idx < 0 || node.num_triangles < 0
            || node.triangle_idx > static_cast<int>(triangle_indices.size()) - node.num_triangles)
            throw std::logic_error(name + " has the triangle range outside triangle_indices");
        if (depth >= max_depth)
            throw std::logic_error(name + " is deeper than " + std::to_string(max_depth) + " levels");
        if (node.left >= 0) {
            stack.emplace_back(node.left, depth + 1);
            stack.emplace_back(node.right, depth + 1);
        }
    }
    for (int i = 0; i < node_count; ++i)
        if (!reached[static_cast<std::size_t>(i)])
            throw std::logic_error("BVH: node " + std::to_string(i) + " is not reachable from the root");
}

bool BVH::intersect_leaf(const Node& leaf, const Ray& ray, Intersection* isect) const
{
    const float t_max = std::fmin(ray.tmax, isect->t);
    bool found = false;
    cglib::TriangleHit hit;
    const cglib::WatertightRay watertight(ray);
    const bool use_watertight = m_intersector == cglib::TriangleIntersector::Watertight;
    for (int i = leaf.triangle_idx; i < leaf.triangle_idx + leaf.num_triangles; ++i) {
        const LeafTriangle& tri = m_leaf_triangles[static_cast<std::size_t>(i)];
        const float limit = found ? isect->t : t_max;
        const bool hits = use_watertight
            ? cglib::intersect_watertight(watertight, tri.v0, tri.v1, tri.v2, ray.tmin, limit, &hit)
            : cglib::intersect_moller_trumbore(ray, tri.v0, tri.v1, tri.v2, ray.tmin, limit, &hit);
        if (hits) {
            found = true;
            *isect = { hit.t, triangle_indices[static_cast<std::size_t>(i)], hit.u, hit.v };
        }
    }
    // The ray inspector records the sheet's traversal here and in AABB::intersect.
    if (cglib::detail::TraversalRecord* record = cglib::detail::thread_record; CGLIB_UNLIKELY(record))
        cglib::detail::record_leaf_test(*record, leaf, found, *isect);
    return found;
}
