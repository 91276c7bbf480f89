/// \file
/// `cglib::SceneFile` and `cglib::load_scene`: a glTF 2.0 file (.gltf or .glb) as a
/// triangle soup and a camera.
#pragma once

#include <cglib/rt/camera.h>
#include <cglib/rt/triangle_soup.h>

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cglib {

/// What a scene file holds for rendering: every triangle in world space, the first
/// perspective camera met in the shown scene (depth first, children in file order), if
/// any, and warnings about what was skipped.
struct SceneFile {
    TriangleSoup soup;
    /// A glTF camera: its `target` is one unit in front of `eye`, `up` has unit length.
    std::optional<CameraView> camera;
    /// One line each, starting with the file's path, e.g.
    /// "hall.glb: skipped 3 triangles with NaN or infinite vertex positions".
    std::vector<std::string> warnings;
};

/// The largest number of triangles `load_scene` accepts, so that a small file that
/// instances a mesh very often cannot exhaust the memory.
constexpr std::size_t max_scene_triangles = 50'000'000;

/// The default of `SceneLoadOptions::max_bytes`: 2 GiB, far above the shipped scenes
/// (2 MB) and real ones, far below what would exhaust a machine's memory.
constexpr std::uint64_t default_max_scene_bytes = std::uint64_t(2) << 30;

/// How `load_scene` may load a file.
struct SceneLoadOptions {
    /// The most bytes a scene may make the loader read: the file itself and every external
    /// buffer it names (texture images are never read). Checked before reading, from the
    /// files' sizes and the buffers' declared byteLength. Unset: the environment variable
    /// CGLIB_MAX_SCENE_BYTES (a byte count such as 4294967296 or 4G) if set, otherwise
    /// `default_max_scene_bytes`.
    std::optional<std::uint64_t> max_bytes;
};

/// Loads a glTF 2.0 file (text `.gltf` or binary `.glb`, recognised by its content) with
/// tinygltf and flattens the default scene (scene 0 if the file names none; all root nodes
/// if it has no scenes) into world-space triangles:
/// - every TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN primitive (strips and fans become
///   triangles); POINTS and LINES primitives are skipped with a warning;
/// - the node hierarchy with matrix or TRS transforms; a mesh used by several nodes is
///   instanced once per node; a transform with negative determinant flips the winding;
/// - positions and normals of any component type (normalised integers included),
///   interleaved buffer views (byteStride), sparse accessors, indices of every unsigned
///   type, or none;
/// - normals from the file, transformed by the inverse transpose; flat normals where the
///   file has none or a normal is not usable;
/// - the base colour factor of each material (textures are never loaded); primitives
///   without a material get a default grey one.
///
/// Triangles with NaN or infinite positions, with vertex indices beyond the positions, or
/// with zero area are skipped and counted in `SceneFile::warnings`.
///
/// External files may only be named by relative URIs that stay inside the file's folder;
/// absolute paths, `file:` and other schemes, `..` above the folder and symbolic links
/// out of it are refused before any file is opened, and the working folder is never
/// searched. Only regular files are opened: the file itself or a buffer that is a named
/// pipe, a device or a folder is refused by name. Texture images are never opened. What
/// the file and its buffers come to is checked against `SceneLoadOptions::max_bytes`
/// before they are read. Every offset, stride and count is checked against its buffer
/// before a byte is read.
///
/// Throws `std::runtime_error` with the message "PATH: problem" (tinygltf's own error text
/// passed on) if the file cannot be read, is not a regular file, would make the loader
/// read more than `max_bytes`, is not valid glTF, nests its JSON more than 256
/// levels deep, requires an extension that changes geometry (Draco, meshopt, GPU
/// instancing), refers to missing or too short buffers, has accessors, buffer views,
/// meshes, nodes or scenes out of range, an unknown primitive mode, indices that are not
/// unsigned, a node graph with a cycle or a node with two parents, or would hold more than
/// `max_scene_triangles` triangles.
SceneFile load_scene(const std::string& path, const SceneLoadOptions& options = {});

} // namespace cglib
