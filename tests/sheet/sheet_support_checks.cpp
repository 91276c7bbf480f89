// The checks of the sheet's tests (sheet_support.h): images and transforms compared within
// their bounds, the invariants of task 2a, and the brute-force nearest hit of task 2b.
#include "sheet_support.h"

#include <cglib/rt/triangle_intersection.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

namespace sheet {

// =========================================================================================
// Task 1: comparing images
// =========================================================================================

::testing::AssertionResult image_matches(const std::string& what, const Image& actual, int width, int height,
    const PixelValue& expected, const PixelValue& tolerance)
{
    if (actual.width() != width || actual.height() != height)
        return ::testing::AssertionFailure() << what << ": the result is " << actual.width() << "x" << actual.height()
                                             << ", the image " << width << "x" << height;
    double worst = -1.0;
    int wx = 0, wy = 0, wc = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c) {
                const double d = std::abs(double(actual.pixel(x, y)[c]) - expected(x, y, c));
                const double excess = std::isnan(d) ? std::numeric_limits<double>::infinity() : d - tolerance(x, y, c);
                if (excess > 0.0 && excess > worst) {
                    worst = excess;
                    wx = x;
                    wy = y;
                    wc = c;
                }
            }
    if (worst < 0.0)
        return ::testing::AssertionSuccess();
    std::ostringstream out;
    out.precision(9);
    out << what << ": pixel (" << wx << ", " << wy << ") channel "
        << "rgba"[wc] << " is " << actual.pixel(wx, wy)[wc] << ", expected " << expected(wx, wy, wc)
        << " (float rounding allows " << tolerance(wx, wy, wc) << "; the pixel furthest beyond its tolerance)";
    return ::testing::AssertionFailure() << out.str();
}

::testing::AssertionResult image_matches(
    const std::string& what, const Image& actual, const Image& expected, double tolerance)
{
    return image_matches(
        what, actual, expected.width(), expected.height(),
        [&](int x, int y, int c) { return double(expected.pixel(x, y)[c]); }, [=](int, int, int) { return tolerance; });
}

double l1_norm(const std::vector<float>& weights)
{
    double sum = 0.0;
    for (float w : weights)
        sum += std::abs(double(w));
    return sum;
}

double max_abs(const Image& image)
{
    double largest = 0.0;
    for (const glm::vec4& p : image.pixels())
        for (int c = 0; c < 4; ++c)
            largest = std::max(largest, std::abs(double(p[c])));
    return largest;
}

// =========================================================================================
// Bonus: comparing transforms
// =========================================================================================

double l2_norm(const ComplexImage& image)
{
    double sum = 0.0;
    for (const std::complex<float>& z : image.values)
        sum += std::norm(std::complex<double>(z));
    return std::sqrt(sum);
}

::testing::AssertionResult complex_matches(const std::string& what, const ComplexImage& actual, int width, int height,
    const std::function<std::complex<double>(int x, int y)>& expected, double tolerance)
{
    if (actual.width != width || actual.height != height || actual.values.size() != size_t(width) * size_t(height))
        return ::testing::AssertionFailure()
            << what << ": the result is " << actual.width << "x" << actual.height << " with " << actual.values.size()
            << " values, the input " << width << "x" << height;
    double worst = -1.0;
    int wx = 0, wy = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double d = std::abs(std::complex<double>(actual.at(x, y)) - expected(x, y));
            const double excess = std::isnan(d) ? std::numeric_limits<double>::infinity() : d - tolerance;
            if (excess > 0.0 && excess > worst) {
                worst = excess;
                wx = x;
                wy = y;
            }
        }
    if (worst < 0.0)
        return ::testing::AssertionSuccess();
    std::ostringstream out;
    out.precision(9);
    out << what << ": coefficient (" << wx << ", " << wy << ") is " << actual.at(wx, wy) << ", expected "
        << expected(wx, wy) << ", " << std::abs(std::complex<double>(actual.at(wx, wy)) - expected(wx, wy))
        << " apart (float rounding allows " << tolerance << "; the coefficient furthest beyond it)";
    return ::testing::AssertionFailure() << out.str();
}

// =========================================================================================
// Task 2: invariants
// =========================================================================================

namespace {

using ::testing::AssertionFailure;
using ::testing::AssertionResult;
using ::testing::AssertionSuccess;

bool finite(const glm::vec3& p)
{
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

std::string node_name(size_t n)
{
    return "node " + std::to_string(n);
}

} // namespace

std::vector<int> node_depths(const BVH& bvh)
{
    std::vector<int> depth(bvh.nodes.size(), -1);
    std::vector<int> stack;
    if (!bvh.nodes.empty()) {
        depth[0] = 0;
        stack.push_back(0);
    }
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        const BVH::Node& node = bvh.nodes[size_t(n)];
        if (node.left >= 0 && size_t(node.left) < depth.size() && size_t(node.right) < depth.size()) {
            depth[size_t(node.left)] = depth[size_t(n)] + 1;
            depth[size_t(node.right)] = depth[size_t(n)] + 1;
            stack.push_back(node.left);
            stack.push_back(node.right);
        }
    }
    return depth;
}

float centre_along(const TriangleSoup& soup, int triangle, int axis)
{
    const glm::vec3* v = &soup.vertices[3 * size_t(triangle)];
    if (!finite(v[0]) || !finite(v[1]) || !finite(v[2]))
        return std::numeric_limits<float>::infinity();
    const float lo = std::min({ v[0][axis], v[1][axis], v[2][axis] });
    const float hi = std::max({ v[0][axis], v[1][axis], v[2][axis] });
    return 0.5f * lo + 0.5f * hi;
}

AssertionResult split_where_due(const BVH& bvh, int leaf_limit)
{
    // A tree that was never split passes the structural invariants trivially.
    if (int(bvh.soup().num_triangles()) <= leaf_limit)
        return AssertionSuccess();
    for (const BVH::Node& node : bvh.nodes)
        if (node.left >= 0)
            return AssertionSuccess();
    return AssertionFailure() << bvh.soup().num_triangles()
                              << " triangles, but the root was never split (does build_bvh split at all?)";
}

AssertionResult boxes_are_smallest_padded(const BVH& bvh)
{
    const TriangleSoup& soup = bvh.soup();
    for (size_t n = 0; n < bvh.nodes.size(); ++n) {
        const BVH::Node& node = bvh.nodes[n];
        AABB expected; // the vertices padded by AABB::extend; non-finite triangles add nothing
        for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i) {
            const glm::vec3* v = &soup.vertices[3 * size_t(bvh.triangle_indices[size_t(i)])];
            if (finite(v[0]) && finite(v[1]) && finite(v[2]))
                for (int k = 0; k < 3; ++k)
                    expected.extend(v[k]);
        }
        for (int a = 0; a < 3; ++a)
            if (node.aabb.min[a] != expected.min[a] || node.aabb.max[a] != expected.max[a])
                return AssertionFailure()
                    << node_name(n) << " (" << node.num_triangles << " triangles from " << node.triangle_idx
                    << "): box [" << node.aabb.min[a] << ", " << node.aabb.max[a] << "] on axis "
                    << "XYZ"[a] << ", the padded box of its triangles is [" << expected.min[a] << ", "
                    << expected.max[a] << "]";
    }
    return AssertionSuccess();
}

AssertionResult inner_nodes_hold_their_childrens_triangles(const BVH& bvh)
{
    for (size_t n = 0; n < bvh.nodes.size(); ++n) {
        const BVH::Node& node = bvh.nodes[n];
        if (node.left < 0)
            continue;
        const BVH::Node& left = bvh.nodes[size_t(node.left)];
        const BVH::Node& right = bvh.nodes[size_t(node.right)];
        if (left.triangle_idx != node.triangle_idx)
            return AssertionFailure() << "the left child " << node.left << " of " << node_name(n) << " starts at "
                                      << left.triangle_idx << ", its parent at " << node.triangle_idx;
        if (right.triangle_idx != node.triangle_idx + left.num_triangles)
            return AssertionFailure() << "the right child " << node.right << " of " << node_name(n) << " starts at "
                                      << right.triangle_idx << ", not where the left child ends ("
                                      << node.triangle_idx + left.num_triangles << ")";
        if (left.num_triangles + right.num_triangles != node.num_triangles)
            return AssertionFailure() << "the children of " << node_name(n) << " hold " << left.num_triangles << " + "
                                      << right.num_triangles << " triangles, their parent " << node.num_triangles;
    }
    return AssertionSuccess();
}

AssertionResult root_holds_all_triangles(const BVH& bvh)
{
    const size_t triangles = bvh.soup().num_triangles();
    if (triangles == 0)
        return bvh.nodes.empty() ? AssertionSuccess()
                                 : AssertionFailure() << "no triangles, but " << bvh.nodes.size() << " nodes";
    if (bvh.nodes.empty())
        return AssertionFailure() << "no nodes";
    if (bvh.nodes[0].triangle_idx != 0 || size_t(bvh.nodes[0].num_triangles) != triangles)
        return AssertionFailure() << "the root holds " << bvh.nodes[0].num_triangles << " triangles from "
                                  << bvh.nodes[0].triangle_idx << ", the soup has " << triangles << " from 0";
    return AssertionSuccess();
}

AssertionResult children_both_valid_or_both_minus_one(const BVH& bvh)
{
    const int count = int(bvh.nodes.size());
    std::vector<int> parents(bvh.nodes.size(), 0);
    for (int n = 0; n < count; ++n) {
        const BVH::Node& node = bvh.nodes[size_t(n)];
        if (node.left == -1 && node.right == -1)
            continue;
        if (!(node.left > 0 && node.left < count && node.right > 0 && node.right < count))
            return AssertionFailure() << node_name(size_t(n)) << " has the children " << node.left << " and "
                                      << node.right << " (both -1, or both in 1 to " << count - 1 << ")";
        if (node.left == node.right)
            return AssertionFailure() << node_name(size_t(n)) << " has node " << node.left << " as both children";
        ++parents[size_t(node.left)];
        ++parents[size_t(node.right)];
    }
    for (int n = 1; n < count; ++n)
        if (parents[size_t(n)] != 1)
            return AssertionFailure() << node_name(size_t(n)) << " has " << parents[size_t(n)] << " parents";
    return AssertionSuccess();
}

AssertionResult ranges_are_contiguous_and_leaves_tile_the_indices(const BVH& bvh)
{
    const long long size = static_cast<long long>(bvh.triangle_indices.size());
    for (size_t n = 0; n < bvh.nodes.size(); ++n) {
        const BVH::Node& node = bvh.nodes[n];
        if (node.triangle_idx < 0 || node.num_triangles < 0 || node.triangle_idx + 0LL + node.num_triangles > size)
            return AssertionFailure() << node_name(n) << " holds " << node.num_triangles << " triangles from "
                                      << node.triangle_idx << ", outside triangle_indices (" << size << " entries)";
    }
    // Every position of triangle_indices belongs to exactly one leaf.
    std::vector<int> owners(bvh.triangle_indices.size(), 0);
    for (const BVH::Node& node : bvh.nodes)
        if (node.left < 0)
            for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i)
                ++owners[size_t(i)];
    for (size_t i = 0; i < owners.size(); ++i)
        if (owners[i] != 1)
            return AssertionFailure() << "triangle_indices[" << i << "] is in " << owners[i] << " leaves";
    return AssertionSuccess();
}

AssertionResult leaves_hold_at_most(const BVH& bvh, int leaf_limit)
{
    for (size_t n = 0; n < bvh.nodes.size(); ++n)
        if (bvh.nodes[n].left < 0 && bvh.nodes[n].num_triangles > leaf_limit)
            return AssertionFailure() << "the leaf " << node_name(n) << " holds " << bvh.nodes[n].num_triangles
                                      << " triangles, more than " << leaf_limit;
    return AssertionSuccess();
}

AssertionResult leaves_hold_at_least_one(const BVH& bvh)
{
    for (size_t n = 0; n < bvh.nodes.size(); ++n)
        if (bvh.nodes[n].left < 0 && bvh.nodes[n].num_triangles < 1)
            return AssertionFailure() << "the leaf " << node_name(n) << " holds " << bvh.nodes[n].num_triangles
                                      << " triangles";
    return AssertionSuccess();
}

AssertionResult indices_are_a_permutation(const BVH& bvh)
{
    const size_t count = bvh.soup().num_triangles();
    if (bvh.triangle_indices.size() != count)
        return AssertionFailure() << "triangle_indices holds " << bvh.triangle_indices.size() << " entries, the soup "
                                  << count << " triangles";
    std::vector<char> seen(count, 0);
    for (size_t i = 0; i < count; ++i) {
        const int t = bvh.triangle_indices[i];
        if (t < 0 || size_t(t) >= count)
            return AssertionFailure() << "triangle_indices[" << i << "] = " << t << " is not a triangle number";
        if (seen[size_t(t)])
            return AssertionFailure() << "triangle " << t << " appears twice in triangle_indices (again at " << i
                                      << ")";
        seen[size_t(t)] = 1;
    }
    return AssertionSuccess();
}

AssertionResult split_along_xyz_by_depth(const BVH& bvh)
{
    const std::vector<int> depth = node_depths(bvh);
    for (size_t n = 0; n < bvh.nodes.size(); ++n) {
        const BVH::Node& node = bvh.nodes[n];
        if (node.left < 0)
            continue;
        const int axis = depth[n] % 3;
        const BVH::Node& left = bvh.nodes[size_t(node.left)];
        float left_max = -std::numeric_limits<float>::infinity(), right_min = std::numeric_limits<float>::infinity();
        int left_triangle = -1, right_triangle = -1;
        for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i) {
            const int t = bvh.triangle_indices[size_t(i)];
            const float c = centre_along(bvh.soup(), t, axis);
            if (i < left.triangle_idx + left.num_triangles) {
                if (c >= left_max) {
                    left_max = c;
                    left_triangle = t;
                }
            } else if (c <= right_min) {
                right_min = c;
                right_triangle = t;
            }
        }
        if (!(left_max <= right_min))
            return AssertionFailure() << node_name(n) << " at depth " << depth[n] << " is not split along "
                                      << "XYZ"[axis] << ": triangle " << left_triangle
                                      << " of its left child has the centre " << left_max << ", triangle "
                                      << right_triangle << " of its right child " << right_min;
    }
    return AssertionSuccess();
}

AssertionResult left_child_holds_half(const BVH& bvh)
{
    for (size_t n = 0; n < bvh.nodes.size(); ++n) {
        const BVH::Node& node = bvh.nodes[n];
        if (node.left < 0)
            continue;
        const int l = bvh.nodes[size_t(node.left)].num_triangles;
        const int r = bvh.nodes[size_t(node.right)].num_triangles;
        if (l != node.num_triangles / 2)
            return AssertionFailure() << node_name(n) << " splits its " << node.num_triangles << " triangles into " << l
                                      << " and " << r << ", not " << node.num_triangles / 2 << " and "
                                      << node.num_triangles - node.num_triangles / 2;
    }
    return AssertionSuccess();
}

AssertionResult all_invariants(const BVH& bvh, int leaf_limit, bool median)
{
    // The structure first: the later checks follow child indices.
    for (const AssertionResult& result : { indices_are_a_permutation(bvh), root_holds_all_triangles(bvh),
             children_both_valid_or_both_minus_one(bvh), ranges_are_contiguous_and_leaves_tile_the_indices(bvh) })
        if (!result)
            return result;
    for (const AssertionResult& result :
        { split_where_due(bvh, leaf_limit), inner_nodes_hold_their_childrens_triangles(bvh),
            boxes_are_smallest_padded(bvh), leaves_hold_at_most(bvh, leaf_limit), leaves_hold_at_least_one(bvh) })
        if (!result)
            return result;
    if (median)
        for (const AssertionResult& result : { split_along_xyz_by_depth(bvh), left_child_holds_half(bvh) })
            if (!result)
                return result;
    return AssertionSuccess();
}

::testing::AssertionResult same_hit(const TriangleSoup& soup, cglib::TriangleIntersector intersector, const Ray& ray,
    bool expected_hit, const Intersection& expected, bool hit, const Intersection& isect)
{
    if (hit != expected_hit) {
        if (hit)
            return AssertionFailure() << "a hit of triangle " << isect.triangle << " at t " << isect.t
                                      << ", but the ray hits no triangle (or none nearer than the given limit)";
        return AssertionFailure() << "no hit, but the ray hits triangle " << expected.triangle << " at t "
                                  << expected.t;
    }
    if (!hit)
        return AssertionSuccess();
    if (isect.triangle < 0 || size_t(isect.triangle) >= soup.num_triangles())
        return AssertionFailure() << "the hit names triangle " << isect.triangle << ", not a triangle of the soup";
    if (isect.triangle == expected.triangle) {
        if (isect.t != expected.t || isect.u != expected.u || isect.v != expected.v)
            return AssertionFailure() << "triangle " << isect.triangle << " at t " << isect.t << " with (u, v) = ("
                                      << isect.u << ", " << isect.v << "), its own test gives t " << expected.t
                                      << " and (" << expected.u << ", " << expected.v << ")";
        return AssertionSuccess();
    }
    // Another triangle: a tie, if its own test hits it at the reported t, no nearer and not
    // farther than tie_margin from the nearest hit.
    Intersection own;
    const std::vector<int> only = { isect.triangle };
    if (!brute_force(soup, ray, intersector, &own, std::numeric_limits<float>::infinity(), &only) || own.t != isect.t)
        return AssertionFailure() << "triangle " << isect.triangle << " at t " << isect.t
                                  << ", but that triangle's own test does not hit it there";
    if (isect.t < expected.t || isect.t - expected.t > tie_margin * expected.t)
        return AssertionFailure() << "triangle " << isect.triangle << " at t " << isect.t
                                  << ", but the nearest hit is triangle " << expected.triangle << " at t "
                                  << expected.t;
    return AssertionSuccess();
}

std::string describe(const cglib_test::TestRay& test, int index)
{
    std::ostringstream out;
    out.precision(9);
    out << test.kind << " ray " << index << " origin (" << test.ray.origin.x << ", " << test.ray.origin.y << ", "
        << test.ray.origin.z << ") direction (" << test.ray.direction.x << ", " << test.ray.direction.y << ", "
        << test.ray.direction.z << ") t in [" << test.ray.tmin << ", " << test.ray.tmax << "]";
    return out.str();
}

LeafCounting::LeafCounting(const BVH& bvh)
    : m_recorder(bvh, cglib::TraversalRecorder::Mode::NodeCounts)
    , m_scope(m_recorder)
{
}

long long LeafCounting::leaves() const
{
    long long count = 0;
    for (const std::uint64_t tests : m_recorder.counts().triangle_tests)
        count += tests > 0;
    return count;
}

} // namespace sheet
