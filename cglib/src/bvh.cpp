// BVH: construction (driving the configured builder), leaf tests, statistics and the
// all-nodes box count. The median builder is the sheet's (04_bvh/exercise_04.cpp), the SAH
// builder is in bvh_sah.cpp, the traversals in bvh_traversal.cpp.
#include "finite.h"

#include <cglib/core/huge_pages.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/triangle_intersection.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace {

using cglib::is_finite;

// Reserves room for `count` elements of a fresh vector and advises huge pages for the
// whole 2 MiB pages inside it (see huge_pages.h). For the public arrays, whose type the
// sheet fixes as std::vector; the private ones use HugePageAllocator, which also covers
// the ends.
template <class T>
void reserve_on_huge_pages(std::vector<T>& v, size_t count)
{
    v.reserve(count);
    cglib::advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

} // namespace

BVH::BVH(const TriangleSoup& soup, const BvhConfig& config) : m_soup(&soup), m_config(config)
{
    if (config.max_triangles_in_leaf < 1 || config.max_triangles_in_leaf > 255)
        throw std::invalid_argument("BvhConfig::max_triangles_in_leaf must be in [1, 255], got " +
                                    std::to_string(config.max_triangles_in_leaf));
    if (config.builder == BvhBuilder::Median && config.max_triangles_in_leaf != MAX_TRIANGLES_IN_LEAF)
        throw std::invalid_argument("the median builder uses the sheet's BVH::MAX_TRIANGLES_IN_LEAF = " +
                                    std::to_string(MAX_TRIANGLES_IN_LEAF) + "; max_triangles_in_leaf " +
                                    std::to_string(config.max_triangles_in_leaf) + " needs the SAH builder");
    if (soup.num_triangles() > static_cast<size_t>(INT_MAX))
        throw std::invalid_argument("BVH: more than 2^31 - 1 triangles");

    const auto start = std::chrono::steady_clock::now();
    prepare_triangles();
    const int count = static_cast<int>(soup.num_triangles());
    reserve_on_huge_pages(triangle_indices, static_cast<size_t>(count));
    triangle_indices.resize(static_cast<size_t>(count));
    std::iota(triangle_indices.begin(), triangle_indices.end(), 0);
    if (count > 0) {
        // About 2 n / 6 nodes for leaves of 4 to 8 triangles; SAH may need more.
        reserve_on_huge_pages(nodes, static_cast<size_t>(count) / 2 + 1);
        Node root;
        root.triangle_idx = 0;
        root.num_triangles = count;
        nodes.push_back(root);
        if (config.builder == BvhBuilder::Median)
            build_bvh(0, 0);
        else
            build_sah(0, 0);
    }
    check_triangle_indices();
    m_leaf_triangles.reserve(triangle_indices.size());
    for (const int index : triangle_indices) {
        const size_t t = static_cast<size_t>(index);
        m_leaf_triangles.push_back({soup.vertices[3 * t], soup.vertices[3 * t + 1], soup.vertices[3 * t + 2]});
    }
    m_statistics.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    compute_statistics();
}

// The build (the sheet's build_bvh, a student's code) must leave triangle_indices a
// permutation of the triangle numbers; anything else would be read out of bounds below.
void BVH::check_triangle_indices() const
{
    const size_t count = m_soup->num_triangles();
    if (triangle_indices.size() != count)
        throw std::logic_error("BVH: triangle_indices holds " + std::to_string(triangle_indices.size()) +
                               " entries after the build, the soup has " + std::to_string(count) + " triangles");
    std::vector<bool> seen(count, false);
    for (size_t i = 0; i < count; ++i) {
        const int t = triangle_indices[i];
        if (t < 0 || static_cast<size_t>(t) >= count)
            throw std::logic_error("BVH: triangle_indices[" + std::to_string(i) + "] = " + std::to_string(t) +
                                   " is not a triangle number (0 to " + std::to_string(count - 1) + ")");
        if (seen[static_cast<size_t>(t)])
            throw std::logic_error("BVH: triangle " + std::to_string(t) + " appears twice in triangle_indices (again at " +
                                   std::to_string(i) + ")");
        seen[static_cast<size_t>(t)] = true;
    }
}

void BVH::throw_not_a_triangle(int triangle) const
{
    throw std::out_of_range("BVH: " + std::to_string(triangle) + " is not a triangle number (the soup has " +
                            std::to_string(m_triangle_centers.size()) + " triangles)");
}

void BVH::prepare_triangles()
{
    const size_t count = m_soup->num_triangles();
    m_triangle_boxes.reserve(count);
    m_triangle_centers.reserve(count);
    for (size_t t = 0; t < count; ++t) {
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

bool BVH::intersect_leaf(const Node& leaf, const Ray& ray, Intersection* isect) const
{
    const float t_max = std::fmin(ray.tmax, isect->t);
    bool found = false;
    cglib::TriangleHit hit;
    const cglib::WatertightRay watertight(ray);
    for (int i = leaf.triangle_idx; i < leaf.triangle_idx + leaf.num_triangles; ++i) {
        const LeafTriangle& tri = m_leaf_triangles[static_cast<size_t>(i)];
        const float limit = found ? isect->t : t_max;
        const bool hits = m_config.intersector == TriangleIntersector::Watertight
                              ? cglib::intersect_watertight(watertight, tri.v0, tri.v1, tri.v2, ray.tmin, limit, &hit)
                              : cglib::intersect_moller_trumbore(ray, tri.v0, tri.v1, tri.v2, ray.tmin, limit, &hit);
        if (hits) {
            found = true;
            *isect = {hit.t, triangle_indices[static_cast<size_t>(i)], hit.u, hit.v};
        }
    }
    return found;
}

int BVH::count_aabb_intersections(const Ray& ray) const
{
    const RaySlabs slabs(ray);
    int count = 0;
    float t_entry = 0.0f;
    for (const Node& node : nodes)
        count += node.aabb.intersect(slabs, ray.tmin, ray.tmax, &t_entry) ? 1 : 0;
    return count;
}

void BVH::compute_statistics()
{
    BvhStatistics& s = m_statistics;
    s.triangles = static_cast<int>(triangle_indices.size());
    s.nodes = static_cast<int>(nodes.size());
    s.leaves = 0;
    s.depth = 0;
    s.leaf_size_histogram.assign(static_cast<size_t>(m_config.max_triangles_in_leaf) + 1, 0);
    s.sah_cost = 0.0;
    const double root_area = nodes.empty() ? 0.0 : nodes[0].aabb.surface_area();
    // The walk also checks the shape the traversals rely on, so that a broken build (the
    // students' build_bvh) fails here with the node named instead of crashing a query.
    const int node_count = static_cast<int>(nodes.size());
    std::vector<char> reached(nodes.size(), 0);
    std::vector<std::pair<int, int>> stack; // (node, depth)
    if (!nodes.empty())
        stack.emplace_back(0, 0);
    while (!stack.empty()) {
        const auto [index, depth] = stack.back();
        stack.pop_back();
        const Node& node = nodes[static_cast<size_t>(index)];
        const std::string name = "BVH: node " + std::to_string(index);
        if (reached[static_cast<size_t>(index)]++)
            throw std::logic_error(name + " is reached twice (the nodes do not form a tree)");
        if ((node.left < 0) != (node.right < 0))
            throw std::logic_error(name + " has one child (left " + std::to_string(node.left) + ", right " +
                                   std::to_string(node.right) + ")");
        if (node.left >= node_count || node.right >= node_count || (node.left < 0 && node.left != -1) ||
            (node.right < 0 && node.right != -1))
            throw std::logic_error(name + " has a child index outside [0, " + std::to_string(node_count) + ")");
        if (node.triangle_idx < 0 || node.num_triangles < 0 ||
            node.triangle_idx > static_cast<int>(triangle_indices.size()) - node.num_triangles)
            throw std::logic_error(name + " has the triangle range outside triangle_indices");
        if (depth >= max_depth)
            throw std::logic_error(name + " is deeper than " + std::to_string(max_depth) + " levels");
        const double area_ratio = root_area > 0.0 ? node.aabb.surface_area() / root_area : 0.0;
        s.depth = std::max(s.depth, depth);
        if (node.left < 0) {
            ++s.leaves;
            const size_t size = static_cast<size_t>(node.num_triangles);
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
    for (int i = 0; i < node_count; ++i)
        if (!reached[static_cast<size_t>(i)])
            throw std::logic_error("BVH: node " + std::to_string(i) + " is not reachable from the root");
    const double bytes = double(nodes.size() * sizeof(Node)) + double(triangle_indices.size() * sizeof(int)) +
                         double(m_leaf_triangles.size() * sizeof(LeafTriangle)) +
                         double(m_triangle_boxes.size() * sizeof(AABB)) +
                         double(m_triangle_centers.size() * sizeof(glm::vec3));
    s.bytes_per_triangle = s.triangles > 0 ? bytes / s.triangles : 0.0;
}
