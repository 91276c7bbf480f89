// The ray inspector and the BVH explorer's counts on the students' skeleton, whose
// functions throw cglib::NotImplemented: they say which task is missing instead of
// crashing. This program links the skeleton instead of the solution.
#include "bvh_meshes.h"

#include <cglib/core/not_implemented.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/jobs/inspect_job.h>
#include <cglib/rt/bvh_topology.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>

using namespace cglib_test;

namespace {

// The skeleton cannot build a tree, so this test builds one itself: halves by triangle
// number down to leaves of at most eight.
void split(BVH& bvh, int index)
{
    BVH::Node& node = bvh.nodes[size_t(index)];
    for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i)
        node.aabb.extend(bvh.triangle_aabb(bvh.triangle_indices[size_t(i)]));
    if (node.num_triangles <= BVH::MAX_TRIANGLES_IN_LEAF)
        return;
    BVH::Node left, right;
    left.triangle_idx = node.triangle_idx;
    left.num_triangles = node.num_triangles / 2;
    right.triangle_idx = left.triangle_idx + left.num_triangles;
    right.num_triangles = node.num_triangles - left.num_triangles;
    const int first = int(bvh.nodes.size());
    bvh.nodes[size_t(index)].left = first;
    bvh.nodes[size_t(index)].right = first + 1;
    bvh.nodes.push_back(left);
    bvh.nodes.push_back(right);
    split(bvh, first);
    split(bvh, first + 1);
}

Ray towards_the_soup()
{
    Ray ray;
    ray.origin = glm::vec3(0.0f, 0.0f, 5.0f);
    ray.direction = glm::vec3(0.0f, 0.0f, -1.0f);
    return ray;
}

} // namespace

TEST(InspectorOnSkeleton, UnbuiltTreeSaysTask2aIsMissing)
{
    const auto soup = std::make_shared<const TriangleSoup>(random_triangles(40, 1));
    try {
        cglib::jobs::build_bvh(soup, cglib::jobs::BvhConfig {});
        FAIL() << "the skeleton's build_bvh should throw";
    } catch (const cglib::NotImplemented& error) {
        EXPECT_EQ(error.task(), "2a");
    }
}

TEST(InspectorOnSkeleton, TraceOfTheUnimplementedTraversalSaysTask2bIsMissing)
{
    const BVH bvh(std::make_shared<const TriangleSoup>(random_triangles(100, 2)), [](BVH& b) { split(b, 0); });
    const cglib::BvhTopology topology(bvh);
    const cglib::BvhTrace trace
        = cglib::jobs::trace_query(bvh, topology, cglib::jobs::BvhConfig {}, towards_the_soup());
    EXPECT_EQ(trace.error, "task 2b: BVH::intersect_recursive is not implemented yet");
    EXPECT_EQ(cglib::describe_trace(trace).front(), "the traversal threw: " + trace.error);
    EXPECT_FALSE(cglib::traversal_recording_active());
}

TEST(InspectorOnSkeleton, OneLeafTreeIsTracedByTheGivenLeafCode)
{
    // intersect_recursive's given first lines handle a leaf root with intersect_leaf.
    const BVH bvh(std::make_shared<const TriangleSoup>(random_triangles(30, 3)), [](BVH& b) {
        for (const int t : b.triangle_indices)
            b.nodes[0].aabb.extend(b.triangle_aabb(t));
    });
    const cglib::BvhTopology topology(bvh);
    const cglib::BvhTrace trace
        = cglib::jobs::trace_query(bvh, topology, cglib::jobs::BvhConfig {}, towards_the_soup());
    EXPECT_TRUE(trace.error.empty()) << trace.error;
    ASSERT_EQ(trace.counts.leaves, 1);
    EXPECT_EQ(trace.counts.triangle_tests, 30);
}

TEST(InspectorOnSkeleton, FrameCountsRethrowWhatIsMissing)
{
    const BVH bvh(std::make_shared<const TriangleSoup>(random_triangles(100, 4)), [](BVH& b) { split(b, 0); });
    const cglib::Camera camera({ 0.0f, 0.0f, 5.0f }, { 0.0f, 0.0f, 0.0f }, { 0.0f, 1.0f, 0.0f }, 60.0f, 16, 12);
    try {
        cglib::jobs::frame_node_counts(bvh, cglib::jobs::BvhConfig {}, camera, 1, 2);
        FAIL() << "the skeleton's traversal should throw";
    } catch (const cglib::NotImplemented& error) {
        EXPECT_EQ(error.task(), "2b");
    }
    EXPECT_FALSE(cglib::traversal_recording_active());
}
