/// \file
/// `TriangleSoup`: unconnected triangles with what shading needs, nothing more.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <string>
#include <vector>

/// A surface material: only the base colour (linear RGB) of a glTF material is kept.
struct Material {
    std::string name;
    glm::vec3 base_color { 0.8f };
};

/// Triangles stored one after another: triangle `t` has the vertices
/// `vertices[3t], vertices[3t+1], vertices[3t+2]` (counter-clockwise seen from the front),
/// the shading normals `normals[3t..3t+2]` (unit length), and the material
/// `materials[material_ids[t]]`.
struct TriangleSoup {
    std::vector<glm::vec3> vertices;
    std::vector<glm::vec3> normals;
    std::vector<int> material_ids;
    std::vector<Material> materials;

    std::size_t num_triangles() const { return vertices.size() / 3; }
};
