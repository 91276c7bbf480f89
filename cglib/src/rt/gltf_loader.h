// Internal to the glTF loader (scene_file.cpp and the gltf_*.cpp beside it): what its
// pieces share, each under the file that defines it.
#pragma once

#include <cglib/rt/scene_file.h>

#include <tiny_gltf.h>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cglib::gltf {

// ---- Errors and warnings (scene_file.cpp) ---------------------------------------------------

/// A problem with the file; `load_scene` prefixes the path.
struct BadFile : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Throws `BadFile(problem)`.
[[noreturn]] void fail(const std::string& problem);

/// Counts of what was skipped, turned into warnings at the end.
struct SkipCounts {
    std::size_t non_finite = 0;
    std::size_t index_out_of_range = 0;
    std::size_t degenerate = 0;
    std::size_t trailing_indices = 0;
    std::size_t non_triangle_primitives = 0;
    std::size_t primitives_without_positions = 0;
    std::size_t missing_materials = 0;
    std::size_t unusable_normal_accessors = 0;
};

/// `v` in single precision. A double beyond the float range becomes an infinity of its
/// sign (a plain conversion would be undefined behaviour), so such values are caught as
/// non-finite like any infinity in the file.
inline glm::vec3 to_float(const glm::dvec3& v)
{
    auto narrow = [](double x) {
        constexpr double largest = std::numeric_limits<float>::max();
        if (x > largest)
            return std::numeric_limits<float>::infinity();
        if (x < -largest)
            return -std::numeric_limits<float>::infinity();
        return static_cast<float>(x); // NaN stays NaN
    };
    return glm::vec3(narrow(v.x), narrow(v.y), narrow(v.z));
}

// ---- Reading the file and the buffers the JSON declares (gltf_read_budget.cpp) -------------

/// How much a scene may make the loader read, and how much it has read.
struct ReadBudget {
    std::uint64_t max_bytes = default_max_scene_bytes;
    std::uint64_t bytes_read = 0;
};

constexpr std::size_t max_json_nesting = 256;

/// An external buffer as the JSON declares it: its URI as tinygltf looks the file up (JSON
/// escapes and percent-encoding decoded) and its byteLength, if that is a plain integer.
struct DeclaredBuffer {
    std::string uri;
    std::optional<std::uint64_t> byte_length;
};

std::vector<unsigned char> read_file(const std::string& path, ReadBudget& budget);
std::size_t json_nesting_depth(const unsigned char* begin, const unsigned char* end);
std::pair<const unsigned char*, const unsigned char*> json_part(const std::vector<unsigned char>& bytes, bool binary);
/// The external buffers of the JSON in [begin, end), in file order.
std::vector<DeclaredBuffer> external_buffers(const unsigned char* begin, const unsigned char* end);
void check_declared_bytes(const std::vector<DeclaredBuffer>& buffers, const ReadBudget& budget);

// ---- External URIs (gltf_uri_policy.cpp) ----------------------------------------------------

struct UriPolicy {
    std::string base_dir; ///< the glTF file's folder, absolute, ending in '/'
    std::string canonical_base_dir; ///< the same with symbolic links resolved, ending in '/'
    /// The external buffers' URIs (decoded) with the byteLengths declared for them; no
    /// other file is opened.
    std::map<std::string, std::set<std::uint64_t>> buffer_lengths;
    std::set<std::string> skipped_images; ///< URIs of other files (textures), never opened
    ReadBudget* budget = nullptr;
    std::string refused_uri; ///< the first URI refused, if any
    std::string refusal; ///< why it was refused, with file text already escaped
    std::string missing_uri; ///< the first buffer URI that names no file, if any

    void refuse(const std::string& uri, const std::string& reason)
    {
        if (refused_uri.empty()) {
            refused_uri = uri;
            refusal = reason;
        }
    }
};

// tinygltf's file-system callbacks, each given the UriPolicy as `user_data`, and its image
// loader.
std::string expand_file_path(const std::string& joined, void* user_data);
bool file_exists(const std::string& path, void* user_data);
bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user_data);
bool refuse_writing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*);
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*);

// ---- Accessors (gltf_accessors.cpp) ---------------------------------------------------------

/// The most accessor elements one file may make cglib decode in all. Many accessors (or
/// meshes) may name the same bytes, so a small file could otherwise demand any amount of
/// memory; the shipped hall decodes about 0.6 million.
constexpr std::size_t max_decoded_elements = std::size_t(1) << 27;

/// How many accessor elements may still be decoded.
struct DecodeBudget {
    std::size_t elements_left = max_decoded_elements;
};

const tinygltf::Accessor& accessor_at(const tinygltf::Model& model, int index, const std::string& what);
std::vector<glm::vec3> read_vec3s(
    const tinygltf::Model& model, int accessor_index, const std::string& what, DecodeBudget& budget);
std::vector<std::uint32_t> read_indices(
    const tinygltf::Model& model, int accessor_index, const std::string& what, DecodeBudget& budget);

// ---- Node graph, primitives and camera (gltf_nodes.cpp) -------------------------------------

/// A node reached by the traversal, with its world transform.
struct NodeInstance {
    int node;
    glm::dmat4 world;
};

/// A primitive decoded once from its accessors and then instanced by every node that uses
/// its mesh.
struct DecodedPrimitive {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; ///< empty: flat normals are computed
    std::vector<std::array<std::uint32_t, 3>> triangles;
    int material = -1; ///< index into the file's materials, -1 for none
    std::size_t index_out_of_range = 0;
    std::size_t trailing_indices = 0;
};

std::vector<NodeInstance> scene_nodes(const tinygltf::Model& model);
DecodedPrimitive decode_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
    const std::string& name, SkipCounts& skipped, DecodeBudget& budget);
void instance_primitive(const DecodedPrimitive& primitive, const glm::dmat4& world, int material_id, TriangleSoup& soup,
    SkipCounts& skipped);
std::optional<CameraView> node_camera(
    const tinygltf::Model& model, const NodeInstance& instance, std::vector<std::string>& warnings);

} // namespace cglib::gltf
