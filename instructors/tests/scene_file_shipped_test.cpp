// The shipped scenes assets/scenes/hall.glb and small_room.glb: what they hold, and that
// make_scenes writes them again byte for byte.
#include "gltf_test_files.h"
#include "test_support.h"

#include <cglib/rt/scene_file.h>

#include <gtest/gtest.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

using namespace cglib_test;

// =========================================================================================
// Shipped scenes
// =========================================================================================

namespace {

struct Bounds {
    glm::dvec3 lo { std::numeric_limits<double>::infinity() };
    glm::dvec3 hi { -std::numeric_limits<double>::infinity() };
    bool contains_strictly(const glm::dvec3& p) const
    {
        return p.x > lo.x && p.y > lo.y && p.z > lo.z && p.x < hi.x && p.y < hi.y && p.z < hi.z;
    }
};

Bounds bounds_of(const TriangleSoup& soup)
{
    Bounds b;
    for (const glm::vec3& v : soup.vertices) {
        b.lo = glm::min(b.lo, glm::dvec3(v));
        b.hi = glm::max(b.hi, glm::dvec3(v));
    }
    return b;
}

double area(const TriangleSoup& soup, std::size_t t)
{
    const glm::dvec3 a(soup.vertices[3 * t]), b(soup.vertices[3 * t + 1]), c(soup.vertices[3 * t + 2]);
    return 0.5 * glm::length(glm::cross(b - a, c - a));
}

/// The triangles of the small room's box: the materials floor, walls and ceiling.
std::vector<std::size_t> room_box_triangles(const TriangleSoup& soup)
{
    std::vector<std::size_t> box;
    for (std::size_t t = 0; t < soup.num_triangles(); ++t) {
        const std::string& name = soup.materials[static_cast<std::size_t>(soup.material_ids[t])].name;
        if (name == "floor" || name == "walls" || name == "ceiling")
            box.push_back(t);
    }
    return box;
}

/// The ray's nearest hit distance with triangle t (double precision, edges included), or
/// infinity.
double hit_distance(const TriangleSoup& soup, std::size_t t, const glm::dvec3& origin, const glm::dvec3& direction)
{
    const glm::dvec3 a(soup.vertices[3 * t]), b(soup.vertices[3 * t + 1]), c(soup.vertices[3 * t + 2]);
    const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(direction, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0)
        return std::numeric_limits<double>::infinity();
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, p) / det;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(direction, q) / det;
    const double distance = glm::dot(e2, q) / det;
    if (u < 0 || v < 0 || u + v > 1 || distance <= 0)
        return std::numeric_limits<double>::infinity();
    return distance;
}

} // namespace

TEST(SceneFiles, HallHasItsTrianglesAndACameraLookingDownTheHall)
{
    const cglib::SceneFile hall = cglib::load_scene(shipped("hall.glb"));
    EXPECT_EQ(hall.soup.num_triangles(), 262020u);
    EXPECT_TRUE(hall.warnings.empty()) << hall.warnings.front();
    ASSERT_TRUE(hall.camera);
    const Bounds b = bounds_of(hall.soup);
    EXPECT_TRUE(b.contains_strictly(glm::dvec3(hall.camera->eye))) << "the camera stands outside the hall";
    const glm::dvec3 view = glm::normalize(glm::dvec3(hall.camera->target - hall.camera->eye));
    EXPECT_GT(std::abs(view.x), 0.95) << "the camera does not look along the hall's long (x) axis";
    EXPECT_GT(hall.camera->up.y, 0.95f);
    EXPECT_GT(hall.camera->vertical_fov_degrees, 30.0f);
    EXPECT_LT(hall.camera->vertical_fov_degrees, 90.0f);
}

TEST(SceneFiles, HallIsAboutTheSizeOfSponza)
{
    // Crytek Sponza spans about 36 m x 15 m x 22 m.
    const Bounds b = bounds_of(cglib::load_scene(shipped("hall.glb")).soup);
    const glm::dvec3 size = b.hi - b.lo;
    EXPECT_NEAR(size.x, 36.0, 6.0);
    EXPECT_NEAR(size.y, 15.0, 5.0);
    EXPECT_NEAR(size.z, 18.0, 6.0);
}

TEST(SceneFiles, HallHasVeryUnevenTriangleSizes)
{
    const TriangleSoup soup = cglib::load_scene(shipped("hall.glb")).soup;
    double smallest = std::numeric_limits<double>::infinity(), largest = 0;
    for (std::size_t t = 0; t < soup.num_triangles(); ++t) {
        smallest = std::min(smallest, area(soup, t));
        largest = std::max(largest, area(soup, t));
    }
    EXPECT_GT(smallest, 0.0);
    EXPECT_GT(largest / smallest, 1e4) << "areas from " << smallest << " to " << largest << " m^2";
}

TEST(SceneFiles, HallMaterialsAreAllUsedAndDistinct)
{
    const TriangleSoup soup = cglib::load_scene(shipped("hall.glb")).soup;
    EXPECT_GE(soup.materials.size(), 6u);
    std::set<int> used(soup.material_ids.begin(), soup.material_ids.end());
    EXPECT_EQ(used.size(), soup.materials.size());
    for (std::size_t i = 0; i < soup.materials.size(); ++i)
        for (std::size_t j = i + 1; j < soup.materials.size(); ++j)
            EXPECT_GT(glm::length(soup.materials[i].base_color - soup.materials[j].base_color), 0.05f)
                << soup.materials[i].name << " and " << soup.materials[j].name << " look alike";
}

TEST(SceneFiles, ShadingNormalsAgreeWithTheWinding)
{
    for (const char* name : { "hall.glb", "small_room.glb" }) {
        const TriangleSoup soup = cglib::load_scene(shipped(name)).soup;
        std::size_t disagreeing = 0, first = 0;
        for (std::size_t t = 0; t < soup.num_triangles(); ++t) {
            const glm::dvec3 face = face_normal(soup, t);
            for (int k = 0; k < 3; ++k)
                if (!(glm::dot(face, glm::dvec3(soup.normals[3 * t + k])) > 0.0) && disagreeing++ == 0)
                    first = t;
        }
        EXPECT_EQ(disagreeing, 0u) << name << ": " << disagreeing << " corners, first in triangle " << first;
    }
}

TEST(SceneFiles, SmallRoomHasAFewHundredTrianglesAndACameraInside)
{
    const cglib::SceneFile room = cglib::load_scene(shipped("small_room.glb"));
    EXPECT_EQ(room.soup.num_triangles(), 364u);
    EXPECT_TRUE(room.warnings.empty());
    ASSERT_TRUE(room.camera);
    const Bounds b = bounds_of(room.soup);
    EXPECT_TRUE(b.contains_strictly(glm::dvec3(room.camera->eye)));
    EXPECT_TRUE(b.contains_strictly(glm::dvec3(room.camera->target)));
}

TEST(SceneFiles, SmallRoomIsClosed)
{
    // Every edge of the box, by exact vertex positions, is used once in each direction:
    // the box is closed, with no crack or T-junction, and consistently oriented.
    const TriangleSoup soup = cglib::load_scene(shipped("small_room.glb")).soup;
    using Point = std::tuple<float, float, float>;
    std::map<std::pair<Point, Point>, int> directed;
    const std::vector<std::size_t> box = room_box_triangles(soup);
    ASSERT_EQ(box.size(), 6u * 32u);
    for (std::size_t t : box)
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 a = soup.vertices[3 * t + k], b = soup.vertices[3 * t + (k + 1) % 3];
            ++directed[{ { a.x, a.y, a.z }, { b.x, b.y, b.z } }];
        }
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({ edge.second, edge.first });
        const auto [ax, ay, az] = edge.first;
        const auto [bx, by, bz] = edge.second;
        EXPECT_EQ(count, 1) << "edge (" << ax << "," << ay << "," << az << ")-(" << bx << "," << by << "," << bz << ")";
        EXPECT_TRUE(reverse != directed.end() && reverse->second == 1)
            << "edge (" << ax << "," << ay << "," << az << ")-(" << bx << "," << by << "," << bz << ") has no opposite";
    }
}

TEST(SceneFiles, SmallRoomShowsTheCameraItsFronts)
{
    const cglib::SceneFile room = cglib::load_scene(shipped("small_room.glb"));
    ASSERT_TRUE(room.camera);
    const glm::dvec3 eye(room.camera->eye);
    for (std::size_t t : room_box_triangles(room.soup))
        EXPECT_GT(glm::dot(face_normal(room.soup, t), eye - glm::dvec3(room.soup.vertices[3 * t])), 0.0)
            << "triangle " << t << " of the room's box turns its back to the camera";
}

TEST(SceneFiles, EveryRayFromTheSmallRoomsCameraHitsTheRoom)
{
    const cglib::SceneFile room = cglib::load_scene(shipped("small_room.glb"));
    ASSERT_TRUE(room.camera);
    const glm::dvec3 eye(room.camera->eye);
    const std::vector<std::size_t> box = room_box_triangles(room.soup);
    std::mt19937 random(4);
    std::normal_distribution<double> gauss;
    for (int r = 0; r < 10000; ++r) {
        const glm::dvec3 direction = glm::normalize(glm::dvec3(gauss(random), gauss(random), gauss(random)));
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t t : box)
            nearest = std::min(nearest, hit_distance(room.soup, t, eye, direction));
        ASSERT_TRUE(std::isfinite(nearest)) << "ray " << r << " in direction (" << direction.x << ", " << direction.y
                                            << ", " << direction.z << ") leaves the room";
    }
}

TEST(SceneFiles, ShippedFilesAreUnderTenMegabytes)
{
    for (const char* name : { "hall.glb", "small_room.glb" })
        EXPECT_LT(std::filesystem::file_size(shipped(name)), 10u * 1000u * 1000u) << name;
}

TEST(SceneFiles, RegeneratingGivesTheCommittedBytes)
{
    const auto dir = cglib_test::scratch_dir();
    const std::string command = std::string("'") + CGLIB_MAKE_SCENES_PATH + "' '" + dir.string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    auto bytes = [](const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    };
    for (const char* name : { "hall.glb", "small_room.glb" }) {
        const std::string made = bytes((dir / name).string());
        EXPECT_FALSE(made.empty()) << name;
        EXPECT_TRUE(made == bytes(shipped(name)))
            << name
            << " differs from the committed file: run build/<preset>/instructors/tools/make_scenes assets/scenes";
    }
}
