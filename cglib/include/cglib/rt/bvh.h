/// \file
/// `BVH`: the bounding volume hierarchy of exercise sheet 4, task 2. CONTRACT DRAFT: the
/// declarations below are what the renderer and the viewer rely on; the BVH work fills in
/// the documentation, the AABB and the implementation and may add, but not rename.
#pragma once

#include <cglib/rt/aabb.h>
#include <cglib/rt/ray.h>
#include <cglib/rt/triangle_soup.h>

#include <vector>

/// How the hierarchy is built.
enum class BvhBuilder {
    Median, ///< the sheet's object median split, axes X, Y, Z by depth
    SAH,    ///< binned surface area heuristic
};

/// Which ray-triangle test leaf nodes use.
enum class TriangleIntersector {
    MollerTrumbore, ///< Moller and Trumbore 1997: fast, may miss rays through shared edges
    Watertight,     ///< Woop, Benthin and Wald 2013: no ray slips between neighbours
};

/// Options of a build, with their defaults.
struct BvhConfig {
    BvhBuilder builder = BvhBuilder::Median;
    int max_triangles_in_leaf = 8;
    TriangleIntersector intersector = TriangleIntersector::Watertight;
};

/// Counts that describe a built hierarchy.
struct BvhStatistics {
    int triangles = 0, nodes = 0, leaves = 0, depth = 0;
    std::vector<int> leaf_size_histogram; ///< [n] = number of leaves with n triangles
    double sah_cost = 0.0;                ///< expected cost, traversal step 1, triangle test 1
    double build_seconds = 0.0;
    double bytes_per_triangle = 0.0;
};

class BVH
{
public:
    static constexpr int MAX_TRIANGLES_IN_LEAF = 8;

    struct Node {
        AABB aabb;
        int left = -1;
        int right = -1;
        int triangle_idx = 0;
        int num_triangles = 0;
    };

    std::vector<Node> nodes;
    std::vector<int> triangle_indices;

    /// Builds the hierarchy over `soup`, which must outlive the BVH.
    explicit BVH(const TriangleSoup& soup, const BvhConfig& config = {});

    /// Nearest hit in [ray.tmin, ray.tmax] (iterative traversal); false if none.
    bool intersect(const Ray& ray, Intersection* isect) const;
    /// True if anything is hit in [ray.tmin, ray.tmax] (any-hit, for shadow rays).
    bool occluded(const Ray& ray) const;
    /// The sheet's "AABB Intersection Count": the number of node boxes of the whole
    /// hierarchy that the ray intersects, testing every node.
    int count_aabb_intersections(const Ray& ray) const;

    const BvhStatistics& statistics() const;
    const BvhConfig& config() const;
    const TriangleSoup& soup() const;

    // The sheet's functions (bodies of the first three in 04_bvh/exercise_04.cpp).
    void build_bvh(int node_idx, int depth);
    int reorder_triangles_median(int first_triangle_idx, int num_triangles, int split_axis);
    bool intersect_recursive(const Ray& ray, Intersection* isect, int node_idx) const;
};
