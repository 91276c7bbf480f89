// Internal to the tests: small triangle soups built in code, whose answers are known.
#pragma once

#include <cglib/rt/triangle_soup.h>

#include <glm/glm.hpp>

#include <cmath>

namespace cglib_test {

/// Appends triangle (a, b, c) with its flat normal and material `material`.
inline void add_triangle(
    TriangleSoup& soup, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, int material = 0)
{
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    for (const glm::vec3& v : { a, b, c }) {
        soup.vertices.push_back(v);
        soup.normals.push_back(n);
    }
    soup.material_ids.push_back(material);
}

/// Appends the quad a, b, c, d (counter-clockwise seen from the front) as two triangles.
inline void add_quad(TriangleSoup& soup, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
    int material = 0)
{
    add_triangle(soup, a, b, c, material);
    add_triangle(soup, a, c, d, material);
}

/// Appends the six faces of the box [lo, hi], facing outwards.
inline void add_box(TriangleSoup& soup, const glm::vec3& lo, const glm::vec3& hi, int material = 0)
{
    const glm::vec3 p[8] = { { lo.x, lo.y, lo.z }, { hi.x, lo.y, lo.z }, { hi.x, hi.y, lo.z }, { lo.x, hi.y, lo.z },
        { lo.x, lo.y, hi.z }, { hi.x, lo.y, hi.z }, { hi.x, hi.y, hi.z }, { lo.x, hi.y, hi.z } };
    add_quad(soup, p[0], p[3], p[2], p[1], material); // -z
    add_quad(soup, p[4], p[5], p[6], p[7], material); // +z
    add_quad(soup, p[0], p[4], p[7], p[3], material); // -x
    add_quad(soup, p[1], p[2], p[6], p[5], material); // +x
    add_quad(soup, p[0], p[1], p[5], p[4], material); // -y
    add_quad(soup, p[3], p[7], p[6], p[2], material); // +y
}

/// A closed "cube sphere" of radius `radius` around `centre`: each cube face split into
/// n x n quads whose corners are pushed onto the sphere, so thousands of triangles share
/// edges in every direction (where a non-watertight test lets rays slip through).
/// Every vertex is computed once per face grid, so neighbours share exactly equal corners.
inline TriangleSoup cube_sphere(int n, float radius, const glm::vec3& centre)
{
    TriangleSoup soup;
    soup.materials.push_back({ "grey", glm::vec3(0.7f) });
    auto point = [&](int face, int i, int j) {
        // Integer grid coordinates make the shared cube edges bit-identical between faces.
        const float a = 2.0f * static_cast<float>(i) / static_cast<float>(n) - 1.0f;
        const float b = 2.0f * static_cast<float>(j) / static_cast<float>(n) - 1.0f;
        glm::vec3 c;
        switch (face) {
        case 0:
            c = { 1.0f, a, b };
            break;
        case 1:
            c = { -1.0f, b, a };
            break;
        case 2:
            c = { b, 1.0f, a };
            break;
        case 3:
            c = { a, -1.0f, b };
            break;
        case 4:
            c = { a, b, 1.0f };
            break;
        default:
            c = { b, a, -1.0f };
            break;
        }
        return centre + radius * glm::normalize(c);
    };
    for (int face = 0; face < 6; ++face)
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                add_quad(
                    soup, point(face, i, j), point(face, i + 1, j), point(face, i + 1, j + 1), point(face, i, j + 1));
    return soup;
}

} // namespace cglib_test
