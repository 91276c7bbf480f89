// load_scene: a glTF 2.0 file through tinygltf into a world-space triangle soup. The loader's
// pieces (gltf_loader.h): reading within the budget, the policy for external URIs, the
// accessors, and the node graph with its primitives and camera.
#include "finite.h"
#include "gltf_loader.h"

#include <cglib/core/input_file.h>
#include <cglib/core/printable.h>
#include <cglib/rt/scene_file.h>

#include <tiny_gltf.h>

#include <glm/common.hpp>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cglib {
namespace gltf {

// =========================================================================================
// Errors and warnings
// =========================================================================================

[[noreturn]] void fail(const std::string& problem)
{
    throw BadFile(problem);
}

namespace {

/// tinygltf separates its messages by newlines; one line reads better in an error. Each
/// message quotes the file's text as it is, so it is escaped, and cut short, since
/// tinygltf quotes whole data URIs, which may be megabytes.
std::string one_line(const std::string& text)
{
    std::string line;
    std::istringstream lines(text);
    std::string part;
    while (std::getline(lines, part)) {
        if (part.empty())
            continue;
        if (!line.empty())
            line += "; ";
        line += printable(part);
    }
    return line;
}

// =========================================================================================
// load_scene
// =========================================================================================

std::vector<Material> convert_materials(const tinygltf::Model& model)
{
    std::vector<Material> materials;
    for (const tinygltf::Material& source : model.materials) {
        Material material;
        material.name = source.name;
        const std::vector<double>& factor = source.pbrMetallicRoughness.baseColorFactor;
        material.base_color = glm::vec3(1.0f); // glTF's default factor
        if (factor.size() >= 3) {
            const glm::vec3 color = to_float(glm::dvec3(factor[0], factor[1], factor[2]));
            if (is_finite(color))
                material.base_color = glm::clamp(color, 0.0f, 1.0f);
        }
        materials.push_back(material);
    }
    return materials;
}

/// Throws if the file requires an extension that changes geometry in a way cglib does not
/// read (compressed or GPU-instanced meshes, for example). Material, texture and light
/// extensions only change appearance beyond the base colour and are safe to ignore.
void check_required_extensions(const tinygltf::Model& model)
{
    for (const std::string& extension : model.extensionsRequired) {
        const bool supported = extension == "KHR_mesh_quantization" || extension == "KHR_lights_punctual"
            || extension.rfind("KHR_materials_", 0) == 0 || extension.rfind("KHR_texture_", 0) == 0
            || extension.rfind("EXT_texture_", 0) == 0;
        if (!supported)
            fail("the file requires the extension " + printable(extension) + ", which cglib does not support");
    }
}

void add_count_warning(std::vector<std::string>& warnings, std::size_t count, const std::string& text)
{
    if (count > 0)
        warnings.push_back(std::to_string(count) + " " + text);
}

/// tinygltf's warnings less those about the texture images `skipped` on purpose.
std::string without_skipped_images(const std::string& warn, const std::set<std::string>& skipped)
{
    std::string kept;
    std::istringstream lines(warn);
    std::string line;
    while (std::getline(lines, line)) {
        const std::string not_found = "File not found : ";
        const bool skipped_image = line.rfind("Failed to load external 'uri' for image[", 0) == 0
            || (line.rfind(not_found, 0) == 0 && skipped.count(line.substr(not_found.size())) > 0);
        if (!skipped_image)
            kept += line + "\n";
    }
    return kept;
}

/// The budget's limit: the option if given, else CGLIB_MAX_SCENE_BYTES if set, else the default.
std::uint64_t max_scene_bytes(const SceneLoadOptions& options)
{
    if (options.max_bytes)
        return *options.max_bytes;
    if (const char* text = std::getenv("CGLIB_MAX_SCENE_BYTES"); text && *text)
        return parse_byte_count("CGLIB_MAX_SCENE_BYTES", text);
    return default_max_scene_bytes;
}

SceneFile load(const std::string& path, const SceneLoadOptions& options)
{
    ReadBudget read_budget;
    read_budget.max_bytes = max_scene_bytes(options);
    const std::vector<unsigned char> bytes = read_file(path, read_budget);

    UriPolicy policy;
    policy.budget = &read_budget;
    std::error_code error;
    std::filesystem::path folder = std::filesystem::absolute(std::filesystem::path(path), error).parent_path();
    policy.base_dir = folder.lexically_normal().string();
    if (policy.base_dir.empty() || policy.base_dir.back() != '/')
        policy.base_dir += '/';
    policy.canonical_base_dir = std::filesystem::canonical(folder, error).string();
    if (policy.canonical_base_dir.empty() || policy.canonical_base_dir.back() != '/')
        policy.canonical_base_dir += '/';

    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    const auto [json_begin, json_end] = json_part(bytes, binary);
    if (json_nesting_depth(json_begin, json_end) > max_json_nesting)
        fail("the JSON nests arrays and objects more than " + std::to_string(max_json_nesting) + " levels deep");
    const std::vector<DeclaredBuffer> declared = external_buffers(json_begin, json_end);
    check_declared_bytes(declared, read_budget);
    for (const DeclaredBuffer& buffer : declared) {
        std::set<std::uint64_t>& lengths = policy.buffer_lengths[buffer.uri];
        if (buffer.byte_length)
            lengths.insert(*buffer.byte_length);
    }

    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(&skip_image, nullptr);
    gltf.SetFsCallbacks({ &file_exists, &expand_file_path, &read_whole_file, &refuse_writing, &policy });

    tinygltf::Model model;
    std::string err;
    std::string warn;
    bool loaded = false;
    if (binary) {
        loaded = gltf.LoadBinaryFromMemory(
            &model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()), policy.base_dir);
    } else {
        // tinygltf's JSON parser needs at least one byte to look at.
        if (bytes.empty())
            fail("the file is empty");
        loaded = gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
            static_cast<unsigned int>(bytes.size()), policy.base_dir);
    }
    if (!policy.refused_uri.empty() && !loaded)
        fail("refused the external URI '" + printable(policy.refused_uri) + "': " + policy.refusal);
    // tinygltf's message would quote the URI with its newlines, which separate its messages.
    if (!policy.missing_uri.empty() && !loaded)
        fail("cannot load the external buffer '" + printable(policy.missing_uri)
            + "': no such file in the scene file's folder");
    if (!loaded)
        fail(err.empty() ? std::string("tinygltf could not load the file") : one_line(err));

    check_required_extensions(model);

    SceneFile scene;
    std::vector<std::string>& warnings = scene.warnings;
    if (!policy.refused_uri.empty())
        warnings.push_back("refused the external URI '" + printable(policy.refused_uri) + "': " + policy.refusal);
    if (!err.empty())
        warnings.push_back("tinygltf: " + one_line(err));
    warn = without_skipped_images(warn, policy.skipped_images);
    if (!warn.empty())
        warnings.push_back("tinygltf: " + one_line(warn));

    TriangleSoup& soup = scene.soup;
    soup.materials = convert_materials(model);
    int default_material = -1; // appended when a primitive needs it

    SkipCounts skipped;

    // First pass: decode every mesh the scene uses (once, however often it is instanced),
    // find the camera, and count the triangles before any is built.
    const std::vector<NodeInstance> instances = scene_nodes(model);
    std::vector<std::vector<DecodedPrimitive>> decoded_meshes(model.meshes.size());
    std::vector<char> is_decoded(model.meshes.size(), 0);
    std::size_t candidate_triangles = 0;
    DecodeBudget budget;
    for (const NodeInstance& instance : instances) {
        const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(instance.node)];
        if (node.camera >= 0 && !scene.camera)
            scene.camera = node_camera(model, instance, warnings);
        if (node.mesh < 0)
            continue;
        const auto mesh_index = static_cast<std::size_t>(node.mesh);
        if (mesh_index >= model.meshes.size())
            fail("node " + std::to_string(instance.node) + " uses mesh " + std::to_string(node.mesh)
                + ", which does not exist");
        if (!is_decoded[mesh_index]) {
            const tinygltf::Mesh& mesh = model.meshes[mesh_index];
            for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
                decoded_meshes[mesh_index].push_back(decode_primitive(model, mesh.primitives[p],
                    "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p), skipped, budget));
            is_decoded[mesh_index] = 1;
        }
        for (const DecodedPrimitive& primitive : decoded_meshes[mesh_index]) {
            if (primitive.triangles.size() > max_scene_triangles - candidate_triangles)
                fail("the scene has more than " + std::to_string(max_scene_triangles)
                    + " triangles, more than cglib accepts");
            candidate_triangles += primitive.triangles.size();
        }
    }

    // Second pass: the triangles in world space.
    soup.vertices.reserve(3 * candidate_triangles);
    soup.normals.reserve(3 * candidate_triangles);
    soup.material_ids.reserve(candidate_triangles);
    for (const NodeInstance& instance : instances) {
        const int mesh = model.nodes[static_cast<std::size_t>(instance.node)].mesh;
        if (mesh < 0)
            continue;
        for (const DecodedPrimitive& primitive : decoded_meshes[static_cast<std::size_t>(mesh)]) {
            int material_id = primitive.material;
            if (material_id < 0 || static_cast<std::size_t>(material_id) >= model.materials.size()) {
                if (material_id >= 0)
                    ++skipped.missing_materials;
                if (default_material < 0) {
                    default_material = static_cast<int>(soup.materials.size());
                    soup.materials.push_back(Material { "default", glm::vec3(0.8f) });
                }
                material_id = default_material;
            }
            instance_primitive(primitive, instance.world, material_id, soup, skipped);
        }
    }

    add_count_warning(warnings, skipped.non_finite, "triangles with NaN or infinite vertex positions skipped");
    add_count_warning(
        warnings, skipped.index_out_of_range, "triangles with vertex indices beyond the positions skipped");
    add_count_warning(warnings, skipped.degenerate, "triangles with zero area skipped");
    add_count_warning(warnings, skipped.trailing_indices, "indices after the last whole triangle ignored");
    add_count_warning(
        warnings, skipped.non_triangle_primitives, "point or line primitives skipped (only triangles are kept)");
    add_count_warning(warnings, skipped.primitives_without_positions, "primitives without POSITION skipped");
    add_count_warning(warnings, skipped.missing_materials,
        "primitive instances name a material that does not exist; they use the default material");
    add_count_warning(warnings, skipped.unusable_normal_accessors,
        "primitives have NORMAL data that does not match their positions; flat normals used");
    for (std::string& warning : warnings)
        warning = path + ": " + warning;
    return scene;
}

} // namespace
} // namespace gltf

SceneFile load_scene(const std::string& path, const SceneLoadOptions& options)
{
    try {
        return gltf::load(path, options);
    } catch (const gltf::BadFile& e) {
        throw std::runtime_error(path + ": " + e.what());
    } catch (const std::bad_alloc&) {
        throw std::runtime_error(path + ": not enough memory to load the file");
    } catch (const std::runtime_error&) {
        throw;
    } catch (const std::exception& e) {
        // tinygltf's JSON parser may throw its own exceptions, which quote what it read.
        throw std::runtime_error(path + ": " + printable(e.what(), 4 * max_printable_length));
    }
}

} // namespace cglib
