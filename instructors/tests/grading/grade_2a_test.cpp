// Instructors only, not shipped. Task 2a at the sheet's scale: the median build of the
// shipped hall (262k triangles, the size of Sponza) within the sheet's 2 minutes, with every
// invariant, and a build of 25,000 random triangles whose node vector reallocates many
// times: a build_bvh that keeps a Node& across push_back writes through a dangling
// reference, which AddressSanitizer (the grader's build) reports. The grader runs the two
// hall tests in the plain build, the other under AddressSanitizer.
//
// CGLIB_GRADE_BUILD_SECONDS sets the time limit (default 120, the sheet's);
// CGLIB_GRADE_BUILD_TIME_FILE, when set, names the file the build's seconds are written to.
#include "sheet_support.h"

#include <cglib/rt/bvh.h>
#include <cglib/rt/scene_file.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>

using namespace sheet;

namespace {

double build_limit_seconds()
{
    const char* text = std::getenv("CGLIB_GRADE_BUILD_SECONDS");
    if (!text || !*text)
        return 120.0;
    char* end = nullptr;
    const double seconds = std::strtod(text, &end);
    if (*end != '\0' || !(seconds > 0.0))
        throw std::invalid_argument(std::string("CGLIB_GRADE_BUILD_SECONDS: '") + text + "' is not a positive number");
    return seconds;
}

const BVH::Builder median = [](BVH& bvh) { bvh.build_bvh(0, 0); };

std::shared_ptr<const TriangleSoup> hall()
{
    static const auto soup = std::make_shared<const TriangleSoup>(
        cglib::load_scene(std::string(CGLIB_GRADING_ASSETS_DIR) + "/scenes/hall.glb").soup);
    return soup;
}

// The hall's build, made once (by BuildsTheHallInTime when it runs first).
const BuildResult& hall_build()
{
    static const BuildResult build = try_build(hall(), median);
    return build;
}

} // namespace

TEST(Grade2a, BuildsTheHallInTime)
{
    // Timed in the process's CPU time, not on the wall clock: the rule is about the build,
    // not about what else the machine runs (the grader grades several submissions at once).
    const double limit = build_limit_seconds();
    const auto soup = hall();
    const std::clock_t start = std::clock();
    const BuildResult& build = hall_build();
    const double seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
    if (!build.bvh) {
        FAIL() << "hall.glb (" << soup->num_triangles() << " triangles): the build threw: " << build.error;
    }
    // The time goes to the grader's file, never into a failure message: a report says the
    // same for the same file whenever it is graded.
    if (const char* file = std::getenv("CGLIB_GRADE_BUILD_TIME_FILE"))
        std::ofstream(file) << seconds << "\n";
    EXPECT_LE(seconds, limit) << "hall.glb (" << soup->num_triangles()
                              << " triangles): the median build took longer than the limit of " << limit << " s";
    if (seconds <= limit)
        std::printf("hall.glb: %zu triangles built in %.3f s (limit %.0f s)\n", soup->num_triangles(), seconds, limit);
}

TEST(Grade2a, HallTreeKeepsEveryInvariant)
{
    const BuildResult& build = hall_build();
    if (!build.bvh) {
        FAIL() << "hall.glb: the build threw: " << build.error;
    }
    EXPECT_TRUE(all_invariants(*build.bvh, BVH::MAX_TRIANGLES_IN_LEAF, true)) << "hall.glb";
}

TEST(Grade2a, NodeReferencesSurvivePushBack)
{
    // Some 8,000 nodes: the vector (nothing reserved) moves 13 times during the build.
    // Small enough that a slow but correct build stays far from the time limit of the
    // sanitized run this test is made for.
    const auto soup = std::make_shared<const TriangleSoup>(cglib_test::random_triangles(25000, 12));
    const BuildResult build = try_build(soup, median);
    if (!build.bvh) {
        FAIL() << "25,000 random triangles: the build threw: " << build.error;
    }
    EXPECT_GT(build.bvh->nodes.size(), 4096u) << "25,000 random triangles";
    EXPECT_TRUE(all_invariants(*build.bvh, BVH::MAX_TRIANGLES_IN_LEAF, true)) << "25,000 random triangles";
}
