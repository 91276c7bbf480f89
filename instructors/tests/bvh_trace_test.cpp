// The ray inspector's trace: the step lists of hand-made trees with known boxes, the
// sheet's traversal and the framework's iterative one giving the same steps, and the
// trace's counts equal to the AABB Intersection Count view and the traversal's counters.
#include "bvh_build.h"
#include "bvh_meshes.h"

#include <cglib/core/asset_paths.h>
#include <cglib/core/not_implemented.h>
#include <cglib/jobs/inspect_job.h>
#include <cglib/methods/bvh_traversal.h>
#include <cglib/rt/bvh_topology.h>
#include <cglib/rt/bvh_trace.h>
#include <cglib/rt/renderer.h>
#include <cglib/rt/scene_file.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace cglib_test;
using cglib::BvhTopology;
using cglib::BvhTrace;
using cglib::TraceStep;
using cglib::TraceStepKind;

namespace {

// A small triangle facing +z around the z axis at depth z (its box is about 2 x 2 x 0).
void add_plate(TriangleSoup& soup, float z, float x = 0.0f)
{
    add_triangle(soup, { x - 1.0f, -1.0f, z }, { x + 1.0f, -1.0f, z }, { x, 1.0f, z });
}

// A node of a hand-made tree: children, or a range of triangle_indices.
struct HandNode {
    int left, right, first, count;
};

// The BVH whose nodes are `nodes` over `order` (triangle_indices), each box the bounds of
// its triangles' boxes, as the sheet's build makes them.
BVH hand_made(const TriangleSoup& soup, const std::vector<HandNode>& nodes, const std::vector<int>& order)
{
    const auto build = [&](BVH& bvh) {
        bvh.triangle_indices = order;
        bvh.nodes.assign(nodes.size(), BVH::Node {});
        for (size_t i = 0; i < nodes.size(); ++i) {
            BVH::Node& n = bvh.nodes[i];
            n.left = nodes[i].left;
            n.right = nodes[i].right;
            n.triangle_idx = nodes[i].first;
            n.num_triangles = nodes[i].count;
            for (int k = n.triangle_idx; k < n.triangle_idx + n.num_triangles; ++k)
                n.aabb.extend(bvh.triangle_aabb(order[size_t(k)]));
        }
    };
    return BVH(std::make_shared<const TriangleSoup>(soup), build);
}

Ray down_the_z_axis()
{
    Ray ray;
    ray.origin = glm::vec3(0.0f);
    ray.direction = glm::vec3(0.0f, 0.0f, -1.0f);
    return ray;
}

BvhConfig with_traversal(std::string traversal)
{
    BvhConfig config;
    config.traversal = traversal;
    return config;
}

std::string kind_name(TraceStepKind kind)
{
    switch (kind) {
    case TraceStepKind::RootTest:
        return "RootTest";
    case TraceStepKind::Enter:
        return "Enter";
    case TraceStepKind::Children:
        return "Children";
    case TraceStepKind::Leaf:
        return "Leaf";
    case TraceStepKind::Hit:
        return "Hit";
    case TraceStepKind::Skip:
        return "Skip";
    case TraceStepKind::Unknown:
        return "Unknown";
    }
    return "?";
}

// The steps as "Kind node" words, for comparisons that show the whole list on failure.
std::string outline(const BvhTrace& trace, bool with_root_test = true)
{
    std::ostringstream out;
    for (const TraceStep& step : trace.steps)
        if (with_root_test || step.kind != TraceStepKind::RootTest)
            out << kind_name(step.kind) << " " << step.node << ", ";
    return out.str();
}

// The far pair of plates (z -8, -6) in node 1, the near pair (-4, -2) in node 2; leaves
// 3 (-4), 4 (-2), 5 (-8), 6 (-6). A ray down the z axis meets every box.
struct FourPlates {
    TriangleSoup soup;
    BVH bvh;
    BvhTopology topology;
};

FourPlates four_plates()
{
    TriangleSoup soup;
    for (const float z : { -8.0f, -6.0f, -4.0f, -2.0f })
        add_plate(soup, z);
    BVH bvh = hand_made(soup,
        { { 1, 2, 0, 4 }, { 5, 6, 0, 2 }, { 3, 4, 2, 2 }, { -1, -1, 2, 1 }, { -1, -1, 3, 1 }, { -1, -1, 0, 1 },
            { -1, -1, 1, 1 } },
        { 0, 1, 2, 3 });
    BvhTopology topology(bvh);
    return { std::move(soup), std::move(bvh), std::move(topology) };
}

} // namespace

// The sheet's traversal enters the root without a box test, takes the nearer child at
// both levels, finds the plate at z -2 and skips the two boxes that begin behind it.
TEST(BvhTrace, StepsOfHandMadeTreeFollowTheNearerChildAndSkipBehindTheHit)
{
    const FourPlates scene = four_plates();
    const BvhTrace trace = cglib::jobs::trace_query(scene.bvh, scene.topology, BvhConfig {}, down_the_z_axis());
    ASSERT_TRUE(trace.error.empty()) << trace.error;
    EXPECT_EQ(outline(trace), "Enter 0, Children 0, Enter 2, Children 2, Enter 4, Leaf 4, Hit 4, Skip 3, Skip 1, ");
    ASSERT_EQ(trace.steps.size(), 9u);
    const std::vector<TraceStep>& s = trace.steps;
    EXPECT_TRUE(std::isnan(s[0].t_entry)) << "the root is entered without a box test";
    EXPECT_EQ(s[1].first, 2) << "the nearer child first";
    EXPECT_TRUE(s[1].left.hit && s[1].right.hit);
    EXPECT_NEAR(s[1].left.t_entry, 6.0f, 1e-4f);
    EXPECT_NEAR(s[1].right.t_entry, 2.0f, 1e-4f);
    EXPECT_EQ(s[2].depth, 1);
    EXPECT_NEAR(s[2].t_entry, 2.0f, 1e-4f);
    EXPECT_EQ(s[4].depth, 2);
    EXPECT_EQ(s[5].triangle_tests, 1);
    EXPECT_EQ(s[6].best_triangle, 3);
    EXPECT_FLOAT_EQ(s[6].best_t, 2.0f);
    EXPECT_TRUE(std::isinf(s[5].best_t)) << "no hit before the leaf's";
    EXPECT_TRUE(s[7].behind_hit && s[8].behind_hit);
    EXPECT_NEAR(s[7].t_entry, 4.0f, 1e-4f);
    EXPECT_NEAR(s[8].t_entry, 6.0f, 1e-4f);
    EXPECT_TRUE(trace.hit);
    EXPECT_EQ(trace.nearest.triangle, 3);
    EXPECT_TRUE(trace.notes.empty()) << trace.notes.front();

    const cglib::TraceCounts& c = trace.counts;
    EXPECT_EQ(c.box_tests, 4);
    EXPECT_EQ(c.boxes_hit, 4);
    EXPECT_EQ(c.nodes_entered, 3);
    EXPECT_EQ(c.leaves, 1);
    EXPECT_EQ(c.triangle_tests, 1);
    EXPECT_EQ(c.skipped, 2);
    // Every box lies on the ray: entered 0, 2, 4; tested, not entered 1, 3; untested 5, 6.
    EXPECT_EQ(trace.aabb_count.total, 7);
    EXPECT_EQ(trace.aabb_count.entered, 3);
    EXPECT_EQ(trace.aabb_count.passed, 2);
    EXPECT_EQ(trace.aabb_count.untested, 2);
    EXPECT_FALSE(cglib::traversal_recording_active()) << "the recorder is removed after the trace";
}

TEST(BvhTrace, IterativeTraversalTestsTheRootAndOtherwiseTakesTheSameSteps)
{
    const FourPlates scene = four_plates();
    const BvhTrace trace
        = cglib::jobs::trace_query(scene.bvh, scene.topology, with_traversal("iterative"), down_the_z_axis());
    ASSERT_TRUE(trace.error.empty()) << trace.error;
    EXPECT_EQ(outline(trace),
        "RootTest 0, Enter 0, Children 0, Enter 2, Children 2, Enter 4, Leaf 4, Hit 4, Skip 3, Skip 1, ");
    EXPECT_NEAR(trace.steps[1].t_entry, 2.0f, 1e-4f) << "the root's entry distance is known";
    EXPECT_EQ(trace.counts.box_tests, 5);
    EXPECT_EQ(trace.counts.nodes_entered, 3);
    EXPECT_EQ(trace.aabb_count.passed, 2);
}

// Overlapping children: the nearer child's box begins first but its hit lies behind the
// other child's box, which must be entered too.
TEST(BvhTrace, OverlappingChildrenAreBothEnteredWhenTheFartherBeginsBeforeTheHit)
{
    TriangleSoup soup;
    add_plate(soup, -10.0f); // 0: hit at t 10
    add_plate(soup, -1.0f, 6.0f); // 1: beside the ray, stretches node 1's box to z -1
    add_plate(soup, -3.0f); // 2: hit at t 3
    const BVH bvh = hand_made(soup, { { 1, 2, 0, 3 }, { -1, -1, 0, 2 }, { -1, -1, 2, 1 } }, { 0, 1, 2 });
    const BvhTopology topology(bvh);
    for (const std::string traversal : { "recursive", "iterative" }) {
        const BvhTrace trace = cglib::jobs::trace_query(bvh, topology, with_traversal(traversal), down_the_z_axis());
        ASSERT_TRUE(trace.error.empty()) << trace.error;
        EXPECT_EQ(outline(trace, false), "Enter 0, Children 0, Enter 1, Leaf 1, Hit 1, Enter 2, Leaf 2, Hit 2, ")
            << traversal;
        EXPECT_EQ(trace.steps.back().best_triangle, 2);
        EXPECT_EQ(trace.counts.skipped, 0);
        EXPECT_EQ(trace.counts.triangle_tests, 3);
    }
}

// A traversal of another shape than the sheet's: it tests a node's own box on entry and
// takes the children left to right. The steps follow from its box and leaf calls alone.
TEST(BvhTrace, StepsOfATraversalThatTestsEachBoxOnEntry)
{
    const FourPlates scene = four_plates();
    const BVH& bvh = scene.bvh;
    const Ray ray = down_the_z_axis();
    struct Walk {
        const BVH& bvh;
        const Ray& ray;
        bool operator()(Intersection* isect, int index) const
        {
            const BVH::Node& node = bvh.nodes[size_t(index)];
            float t = 0.0f;
            if (!node.aabb.intersect(ray, ray.tmin, std::min(ray.tmax, isect->t), &t))
                return false;
            if (node.left < 0)
                return bvh.intersect_leaf(node, ray, isect);
            const bool left = (*this)(isect, node.left);
            const bool right = (*this)(isect, node.right);
            return left || right;
        }
    };
    const BvhTrace trace
        = cglib::trace_ray(bvh, scene.topology, ray, [&](cglib::TraversalRecorder&, Intersection* isect) {
              return Walk { bvh, ray }(isect, 0);
          });
    EXPECT_EQ(outline(trace),
        "RootTest 0, Enter 0, Children 0, Enter 1, Children 1, Enter 5, Leaf 5, Hit 5, Enter 6, "
        "Leaf 6, Hit 6, Enter 2, Children 2, Enter 3, Leaf 3, Hit 3, Enter 4, Leaf 4, Hit 4, ");
    EXPECT_EQ(trace.steps.back().best_triangle, 3);
    EXPECT_EQ(trace.counts.box_tests, 7);
    EXPECT_EQ(trace.counts.nodes_entered, 7);
    // Node 0's Children step comes when node 1 is entered, before node 2's box is tested.
    EXPECT_TRUE(trace.steps[2].left.tested);
    EXPECT_FALSE(trace.steps[2].right.tested);
}

// The skeleton's partial solutions: a tree of one leaf (a build that never splits) and a
// traversal that is not implemented give a trace that says so, without crashing.
TEST(BvhTrace, OneLeafTreeAndUnimplementedTraversalAreTracedWithoutCrashing)
{
    const TriangleSoup soup = random_triangles(50, 5);
    const BVH one_leaf(std::make_shared<const TriangleSoup>(soup), [](BVH& bvh) {
        for (const int t : bvh.triangle_indices)
            bvh.nodes[0].aabb.extend(bvh.triangle_aabb(t));
    });
    const BvhTopology topology(one_leaf);
    Ray ray;
    ray.origin = glm::vec3(0.1f, 0.2f, 5.0f);
    ray.direction = glm::normalize(glm::vec3(-0.02f, -0.04f, -1.0f));
    const BvhTrace leaf_trace = cglib::jobs::trace_query(one_leaf, topology, BvhConfig {}, ray);
    EXPECT_TRUE(leaf_trace.error.empty()) << leaf_trace.error;
    ASSERT_GE(leaf_trace.steps.size(), 2u);
    EXPECT_EQ(leaf_trace.steps[0].kind, TraceStepKind::Enter);
    EXPECT_EQ(leaf_trace.steps[1].kind, TraceStepKind::Leaf);
    EXPECT_EQ(leaf_trace.steps[1].triangle_tests, 50);
    EXPECT_EQ(leaf_trace.counts.box_tests, 0);

    const BvhTrace thrown
        = cglib::trace_ray(one_leaf, topology, ray, [](cglib::TraversalRecorder&, Intersection*) -> bool {
              throw cglib::NotImplemented("2b", "BVH::intersect_recursive");
          });
    EXPECT_EQ(thrown.error, "task 2b: BVH::intersect_recursive is not implemented yet");
    EXPECT_TRUE(thrown.steps.empty());
    EXPECT_FALSE(cglib::traversal_recording_active()) << "the recorder is removed after a throw too";
    const std::vector<std::string> lines = cglib::describe_trace(thrown);
    EXPECT_NE(lines.front().find("not implemented"), std::string::npos) << lines.front();
}

// On meshes and rays of every kind, the sheet's recursion and the framework's iteration
// take the same steps. The iteration adds its test of the root's box; when that misses, it
// stops, where the recursion enters the root and finds both children missed.
TEST(BvhTrace, RecursiveAndIterativeTracesAgreeOnMeshes)
{
    for (const TriangleSoup& soup : { random_triangles(400, 11), sphere(10, 20), grid(10) }) {
        const BVH bvh = make_bvh(soup);
        const BvhTopology topology(bvh);
        const std::vector<TestRay> rays = test_rays(soup, 400, 3);
        for (size_t r = 0; r < rays.size(); ++r) {
            const BvhTrace recursive = cglib::jobs::trace_query(bvh, topology, BvhConfig {}, rays[r].ray);
            const BvhTrace iterative
                = cglib::jobs::trace_query(bvh, topology, with_traversal("iterative"), rays[r].ray);
            ASSERT_FALSE(iterative.steps.empty()) << "ray " << r;
            if (!iterative.steps[0].box.hit) {
                ASSERT_EQ(outline(recursive), "Enter 0, Children 0, ") << "ray " << r << " (" << rays[r].kind << ")";
                ASSERT_FALSE(recursive.steps[1].left.hit || recursive.steps[1].right.hit) << "ray " << r;
                continue;
            }
            ASSERT_EQ(outline(recursive), outline(iterative, false)) << "ray " << r << " (" << rays[r].kind << ")";
            ASSERT_EQ(recursive.hit, iterative.hit) << "ray " << r;
            if (recursive.hit) {
                ASSERT_EQ(recursive.nearest.triangle, iterative.nearest.triangle) << "ray " << r;
            }
            ASSERT_TRUE(recursive.notes.empty()) << "ray " << r << ": " << recursive.notes.front();
        }
    }
}

// Every pixel of a small render of the shipped room: the trace's share of the AABB
// Intersection Count equals what that view shows for the pixel, and the counts of the
// iterative trace equal the traversal's own counters.
TEST(BvhTrace, CountsEqualTheDebugViewAndTheTraversalCounters)
{
    cglib::SceneFile scene = cglib::load_scene(cglib::asset_path("scenes/small_room.glb"));
    const BvhConfig config;
    const auto bvh = cglib::jobs::build_bvh(std::make_shared<const TriangleSoup>(std::move(scene.soup)), config);
    const BvhTopology topology(*bvh);
    const cglib::Camera camera(*scene.camera, 48, 36);
    cglib::RenderSettings settings;
    settings.mode = cglib::RenderMode::AabbIntersectionCount;
    cglib::Frame frame;
    cglib::Renderer(*bvh, cglib::jobs::bvh_queries(config), settings).render(camera, frame);
    long total_nodes = 0;
    for (int y = 0; y < camera.height(); ++y)
        for (int x = 0; x < camera.width(); ++x) {
            const Ray ray = cglib::jobs::pixel_ray(camera, { x, y });
            for (const std::string traversal : { "recursive", "iterative" }) {
                const BvhTrace trace = cglib::jobs::trace_query(*bvh, topology, with_traversal(traversal), ray);
                const cglib::AabbCountParts& parts = trace.aabb_count;
                ASSERT_EQ(parts.total, int(frame.heat[size_t(y) * 48 + size_t(x)]))
                    << "pixel (" << x << ", " << y << ") " << traversal;
                ASSERT_EQ(parts.entered + parts.passed + parts.untested, parts.total) << x << ", " << y;
                ASSERT_EQ(parts.entered, trace.counts.nodes_entered) << x << ", " << y;
                total_nodes += trace.counts.nodes_entered;
                if (traversal == "recursive")
                    continue;
                cglib::TraversalCounters counters;
                Intersection isect;
                cglib::intersect_nearest(*bvh, ray, &isect, &counters);
                ASSERT_EQ(trace.counts.box_tests, counters.box_tests) << "pixel (" << x << ", " << y << ")";
                ASSERT_EQ(trace.counts.nodes_entered, counters.nodes_visited) << "pixel (" << x << ", " << y << ")";
                ASSERT_EQ(trace.counts.triangle_tests, counters.triangle_tests) << "pixel (" << x << ", " << y << ")";
            }
        }
    EXPECT_GT(total_nodes, 48 * 36 * 2 * 5) << "the rays should enter many nodes";
}

// A frame's per-node counts add up to the counts of its rays' traces.
TEST(BvhTrace, FrameNodeCountsAddUpTheTracesOfItsRays)
{
    const TriangleSoup soup = sphere(16, 32);
    const BVH bvh = make_bvh(soup);
    const BvhTopology topology(bvh);
    const cglib::Camera camera({ 0.3f, 0.5f, 3.0f }, { 0.0f, 0.0f, 0.0f }, { 0.0f, 1.0f, 0.0f }, 50.0f, 40, 30);
    for (const std::string traversal : { "recursive", "iterative" }) {
        const BvhConfig config = with_traversal(traversal);
        const cglib::NodeCounts counts = cglib::jobs::frame_node_counts(bvh, config, camera, 3, 2);
        std::vector<std::uint64_t> expected(bvh.nodes.size(), 0);
        std::uint64_t rays = 0, triangles = 0;
        for (int y = 0; y < 30; y += 3)
            for (int x = 0; x < 40; x += 3) {
                ++rays;
                const BvhTrace trace
                    = cglib::jobs::trace_query(bvh, topology, config, cglib::jobs::pixel_ray(camera, { x, y }));
                for (const cglib::TraceEvent& event : trace.events)
                    if (event.kind == cglib::TraceEvent::Kind::BoxTest)
                        ++expected[size_t(event.node)];
                triangles += std::uint64_t(trace.counts.triangle_tests);
            }
        EXPECT_EQ(counts.rays, rays);
        EXPECT_EQ(counts.box_tests, expected) << traversal;
        EXPECT_EQ(counts.total_triangle_tests, triangles);
    }
}
