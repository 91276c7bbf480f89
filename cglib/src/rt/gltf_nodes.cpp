// The glTF loader's scene: the node graph in world space, the primitives of its meshes decoded
// and instanced into the triangle soup, and the first camera.
#include "finite.h"
#include "gltf_loader.h"

#include <cglib/core/printable.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cglib::gltf {

// =========================================================================================
// Node graph
// =========================================================================================

namespace {

/// The node's transform relative to its parent: `matrix` (column-major) if given, else
/// translation * rotation * scale.
glm::dmat4 local_transform(const tinygltf::Node& node, int index)
{
    const std::string name = "node " + std::to_string(index);
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16)
            fail(name + ": matrix has " + std::to_string(node.matrix.size()) + " numbers instead of 16");
        return glm::make_mat4(node.matrix.data());
    }
    glm::dmat4 transform(1.0);
    if (!node.translation.empty()) {
        if (node.translation.size() != 3)
            fail(name + ": translation has " + std::to_string(node.translation.size()) + " numbers instead of 3");
        transform
            = glm::translate(transform, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4)
            fail(name + ": rotation has " + std::to_string(node.rotation.size()) + " numbers instead of 4");
        // glTF stores (x, y, z, w); glm's constructor takes w first.
        const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        const double length = glm::length(q);
        if (!(length > 0.0) || !std::isfinite(length))
            fail(name + ": rotation is not a unit quaternion");
        transform = transform * glm::mat4_cast(q / length);
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3)
            fail(name + ": scale has " + std::to_string(node.scale.size()) + " numbers instead of 3");
        transform = glm::scale(transform, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    return transform;
}

} // namespace

/// The nodes of the scene to show in depth-first order (parents before children, children
/// in file order), each with its world transform. Throws on indices out of range, on a
/// cycle and on a node reached twice (glTF nodes form disjoint trees; allowing a node twice
/// would let a small file instance a subtree exponentially often).
std::vector<NodeInstance> scene_nodes(const tinygltf::Model& model)
{
    const std::size_t node_count = model.nodes.size();
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        int scene = model.defaultScene;
        if (scene < 0)
            scene = 0; // a file without a default scene shows scene 0
        if (static_cast<std::size_t>(scene) >= model.scenes.size())
            fail("the default scene " + std::to_string(scene) + " does not exist (the file has "
                + std::to_string(model.scenes.size()) + ")");
        roots = model.scenes[static_cast<std::size_t>(scene)].nodes;
        for (int root : roots)
            if (root < 0 || static_cast<std::size_t>(root) >= node_count)
                fail("scene " + std::to_string(scene) + " names node " + std::to_string(root)
                    + ", which does not exist");
    } else {
        // No scenes at all: show every node that is no other node's child.
        std::vector<char> is_child(node_count, 0);
        for (const tinygltf::Node& node : model.nodes)
            for (int child : node.children)
                if (child >= 0 && static_cast<std::size_t>(child) < node_count)
                    is_child[static_cast<std::size_t>(child)] = 1;
        for (std::size_t n = 0; n < node_count; ++n)
            if (!is_child[n])
                roots.push_back(static_cast<int>(n));
    }

    std::vector<int> parent_of(node_count, -1);
    std::vector<char> reached(node_count, 0);
    std::vector<std::size_t> instance_of(node_count, 0);
    std::vector<NodeInstance> instances;
    struct Pending {
        int node;
        int parent;
    };
    std::vector<Pending> stack;
    for (auto root = roots.rbegin(); root != roots.rend(); ++root)
        stack.push_back({ *root, -1 });
    while (!stack.empty()) {
        const Pending pending = stack.back();
        stack.pop_back();
        const auto n = static_cast<std::size_t>(pending.node);
        if (reached[n]) {
            for (int ancestor = pending.parent; ancestor != -1;
                 ancestor = parent_of[static_cast<std::size_t>(ancestor)])
                if (ancestor == pending.node)
                    fail("the node graph has a cycle through node " + std::to_string(pending.node));
            fail("node " + std::to_string(pending.node) + " is reached twice (glTF nodes must form trees)");
        }
        reached[n] = 1;
        parent_of[n] = pending.parent;
        const tinygltf::Node& node = model.nodes[n];
        const glm::dmat4 local = local_transform(node, pending.node);
        const glm::dmat4 world = pending.parent < 0
            ? local
            : instances[instance_of[static_cast<std::size_t>(pending.parent)]].world * local;
        instance_of[n] = instances.size();
        instances.push_back({ pending.node, world });
        for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) {
            if (*child < 0 || static_cast<std::size_t>(*child) >= node_count)
                fail("node " + std::to_string(pending.node) + " has child " + std::to_string(*child)
                    + ", which does not exist");
            stack.push_back({ *child, pending.node });
        }
    }
    return instances;
}

// =========================================================================================
// Primitives
// =========================================================================================

DecodedPrimitive decode_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
    const std::string& name, SkipCounts& skipped, DecodeBudget& budget)
{
    DecodedPrimitive decoded;
    decoded.material = primitive.material;
    switch (primitive.mode) {
    case TINYGLTF_MODE_TRIANGLES:
    case TINYGLTF_MODE_TRIANGLE_STRIP:
    case TINYGLTF_MODE_TRIANGLE_FAN:
        break;
    case TINYGLTF_MODE_POINTS:
    case TINYGLTF_MODE_LINE:
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP:
        ++skipped.non_triangle_primitives;
        return decoded;
    default:
        fail(name + ": unsupported primitive mode " + std::to_string(primitive.mode));
    }

    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) {
        ++skipped.primitives_without_positions;
        return decoded;
    }
    decoded.positions = read_vec3s(model, position->second, name + " POSITION", budget);

    const auto normal = primitive.attributes.find("NORMAL");
    if (normal != primitive.attributes.end()) {
        const tinygltf::Accessor& accessor = accessor_at(model, normal->second, name + " NORMAL");
        if (accessor.type == TINYGLTF_TYPE_VEC3 && accessor.count == decoded.positions.size())
            decoded.normals = read_vec3s(model, normal->second, name + " NORMAL", budget);
        else
            ++skipped.unusable_normal_accessors;
    }

    std::vector<std::uint32_t> indices;
    if (primitive.indices >= 0) {
        indices = read_indices(model, primitive.indices, name + " indices", budget);
    } else {
        indices.resize(decoded.positions.size());
        for (std::size_t i = 0; i < indices.size(); ++i)
            indices[i] = static_cast<std::uint32_t>(i);
    }

    const std::size_t n = indices.size();
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const std::size_t vertex_count = decoded.positions.size();
        if (a >= vertex_count || b >= vertex_count || c >= vertex_count)
            ++decoded.index_out_of_range;
        else
            decoded.triangles.push_back({ a, b, c });
    };
    if (primitive.mode == TINYGLTF_MODE_TRIANGLES) {
        decoded.triangles.reserve(n / 3);
        for (std::size_t i = 0; i + 2 < n; i += 3)
            add(indices[i], indices[i + 1], indices[i + 2]);
        decoded.trailing_indices = n % 3;
    } else if (n < 3) {
        decoded.trailing_indices = n;
    } else if (primitive.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        // Every second triangle of a strip is reversed so that all keep the same winding.
        for (std::size_t i = 0; i + 2 < n; ++i)
            if (i % 2 == 0)
                add(indices[i], indices[i + 1], indices[i + 2]);
            else
                add(indices[i + 1], indices[i], indices[i + 2]);
    } else {
        for (std::size_t i = 1; i + 1 < n; ++i)
            add(indices[i], indices[i + 1], indices[0]);
    }
    return decoded;
}

/// Appends the triangles of one primitive, transformed by `world`, to the soup.
void instance_primitive(const DecodedPrimitive& primitive, const glm::dmat4& world, int material_id, TriangleSoup& soup,
    SkipCounts& skipped)
{
    const glm::dmat3 linear(world);
    const double determinant = glm::determinant(linear);
    const bool flip = determinant < 0.0; // a mirror: keep counter-clockwise seen from the front
    const bool invertible = determinant != 0.0 && std::isfinite(determinant);
    const glm::dmat3 normal_matrix = invertible ? glm::transpose(glm::inverse(linear)) : glm::dmat3(0.0);

    // Each vertex is transformed once (in double), however many triangles share it.
    const std::size_t vertex_count = primitive.positions.size();
    std::vector<glm::vec3> positions(vertex_count);
    std::vector<char> finite(vertex_count);
    for (std::size_t v = 0; v < vertex_count; ++v) {
        positions[v] = to_float(glm::dvec3(world * glm::dvec4(glm::dvec3(primitive.positions[v]), 1.0)));
        finite[v] = is_finite(positions[v]);
    }
    // A normal that the transform makes zero or not finite is marked by (0, 0, 0) and
    // replaced by the flat normal below.
    std::vector<glm::vec3> normals;
    if (!primitive.normals.empty() && invertible) {
        normals.resize(vertex_count);
        for (std::size_t v = 0; v < vertex_count; ++v) {
            const glm::dvec3 transformed = normal_matrix * glm::dvec3(primitive.normals[v]);
            const double length = glm::length(transformed);
            normals[v] = length > 0.0 && std::isfinite(length) ? to_float(transformed / length) : glm::vec3(0.0f);
        }
    }

    skipped.index_out_of_range += primitive.index_out_of_range;
    skipped.trailing_indices += primitive.trailing_indices;
    for (const auto& corners : primitive.triangles) {
        std::array<std::uint32_t, 3> c = corners;
        if (flip)
            std::swap(c[1], c[2]);
        if (!finite[c[0]] || !finite[c[1]] || !finite[c[2]]) {
            ++skipped.non_finite;
            continue;
        }
        // The face normal of the float vertices that are stored, computed in double.
        const glm::dvec3 p0(positions[c[0]]);
        const glm::dvec3 face = glm::cross(glm::dvec3(positions[c[1]]) - p0, glm::dvec3(positions[c[2]]) - p0);
        const double face_length = glm::length(face);
        if (!(face_length > 0.0) || !std::isfinite(face_length)) {
            ++skipped.degenerate;
            continue;
        }
        const glm::vec3 flat = to_float(face / face_length);
        for (std::uint32_t corner : c) {
            soup.vertices.push_back(positions[corner]);
            const bool usable = !normals.empty() && normals[corner] != glm::vec3(0.0f);
            soup.normals.push_back(usable ? normals[corner] : flat);
        }
        soup.material_ids.push_back(material_id);
    }
}

// =========================================================================================
// Camera
// =========================================================================================

/// The camera of a node, or nothing (with a warning) if it cannot be used.
std::optional<CameraView> node_camera(
    const tinygltf::Model& model, const NodeInstance& instance, std::vector<std::string>& warnings)
{
    const int index = model.nodes[static_cast<std::size_t>(instance.node)].camera;
    const std::string name = "camera " + std::to_string(index) + " of node " + std::to_string(instance.node);
    if (static_cast<std::size_t>(index) >= model.cameras.size()) {
        warnings.push_back(name + " does not exist; ignored");
        return std::nullopt;
    }
    const tinygltf::Camera& camera = model.cameras[static_cast<std::size_t>(index)];
    if (camera.type != "perspective") {
        warnings.push_back(name + " is " + (camera.type.empty() ? "of no type" : printable(camera.type))
            + ", only perspective cameras are used; ignored");
        return std::nullopt;
    }
    const double yfov = camera.perspective.yfov;
    if (!(yfov > 0.0 && yfov < glm::pi<double>())) {
        warnings.push_back(
            name + " has a vertical field of view of " + std::to_string(yfov) + " radians, outside (0, pi); ignored");
        return std::nullopt;
    }
    // glTF cameras look down their local -Z with +Y up.
    const glm::dvec3 eye(instance.world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    const glm::dmat3 linear(instance.world);
    const glm::dvec3 forward = linear * glm::dvec3(0.0, 0.0, -1.0);
    const glm::dvec3 up_hint = linear * glm::dvec3(0.0, 1.0, 0.0);
    const double forward_length = glm::length(forward);
    const glm::dvec3 direction = forward / forward_length;
    const glm::dvec3 up_orthogonal = up_hint - glm::dot(up_hint, direction) * direction;
    const double up_length = glm::length(up_orthogonal);
    const glm::vec3 eye_f = to_float(eye);
    const glm::vec3 target_f = to_float(eye + direction);
    const glm::vec3 up_f = to_float(up_orthogonal / up_length);
    if (!(forward_length > 0.0) || !(up_length > 1e-9 * forward_length) || !is_finite(eye_f) || !is_finite(target_f)
        || !is_finite(up_f)) {
        warnings.push_back(name + " has a degenerate or non-finite transform; ignored");
        return std::nullopt;
    }
    return CameraView { eye_f, target_f, up_f, static_cast<float>(glm::degrees(yfov)) };
}

} // namespace cglib::gltf
