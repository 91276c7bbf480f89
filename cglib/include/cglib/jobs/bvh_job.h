/// \file
/// Task 2, the BVH, as a job: the choice of builder, leaf size, triangle test and traversal
/// (one struct with documented defaults, one entry point), the scene file and the camera,
/// and the batch job `cg --bvh`. The viewer's BVH scene renders the same pictures.
#pragma once

#include <cglib/jobs/batch.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/camera.h>
#include <cglib/rt/renderer.h>
#include <cglib/rt/scene_file.h>

#include <glm/vec2.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cglib::jobs {

/// How a BVH is built and queried, with the defaults of `cg --bvh` and the viewer: the
/// students' own builder and traversal. Builders and traversals are named as in the
/// registry (methods.h).
struct BvhConfig {
    std::string builder = "median";
    /// At most this many triangles per leaf, in the builder's range; the median builder
    /// follows the sheet and always uses `BVH::MAX_TRIANGLES_IN_LEAF`.
    int max_triangles_in_leaf = BVH::MAX_TRIANGLES_IN_LEAF;
    /// The ray-triangle test of every query.
    TriangleIntersector intersector = TriangleIntersector::Watertight;
    std::string traversal = "recursive";

    bool operator==(const BvhConfig& o) const
    {
        return builder == o.builder && max_triangles_in_leaf == o.max_triangles_in_leaf && intersector == o.intersector
            && traversal == o.traversal;
    }
    bool operator!=(const BvhConfig& o) const { return !(*this == o); }
};

/// Throws `std::invalid_argument` naming the setting for a builder or traversal the
/// registry does not have, or a leaf size outside the builder's range.
void check_bvh_config(const BvhConfig& config);

/// The names the command line takes and the report prints for the intersectors: "moller",
/// "watertight"; and the intersector of such a name (none for another).
const char* intersector_name(TriangleIntersector intersector);
std::optional<TriangleIntersector> parse_intersector(const std::string& name);

/// The builder of `config` (checked first).
BVH::Builder bvh_builder(const BvhConfig& config);
/// The queries a renderer runs for `config`: its traversal's nearest hit and any hit.
BvhQueries bvh_queries(const BvhConfig& config);
/// The nearest hit by the sheet's `intersect_recursive`, from the root, as a query.
bool intersect_by_recursion(const BVH& bvh, const Ray& ray, Intersection* isect);

/// Builds the BVH of `config` over `soup` (checked first).
std::shared_ptr<const BVH> build_bvh(std::shared_ptr<const TriangleSoup> soup, const BvhConfig& config);

/// The resolution of `cg --bvh` unless one is given.
constexpr int batch_width = 1024, batch_height = 768;
/// The largest width and height a render may have.
constexpr int max_resolution = 16384;

/// What `cg --bvh` and the viewer's BVH scene start from.
struct BvhOptions {
    std::string scene_file; ///< .glb or .gltf; empty: assets/scenes/hall.glb
    BvhConfig config;
    /// Render resolution; 0 x 0: the front end's own (batch_width x batch_height, or the
    /// viewer's picture area).
    int width = 0, height = 0;
    /// none: the scene file's camera, else one that frames the scene.
    std::optional<CameraView> camera;
    float exposure = 1.0f; ///< heatmap exposure, > 0
    int threads = 0; ///< render threads; 0: all
    /// A pixel (x to the right, y down) whose ray the inspector traces (jobs/inspect_job.h):
    /// `cg --bvh` then writes only the inspection; the viewer opens with it shown.
    std::optional<glm::ivec2> inspect;
};

/// Throws `std::invalid_argument` naming the setting for a configuration, resolution,
/// camera or exposure out of range (the checks below, and a negative thread count).
void check_bvh_options(const BvhOptions& options);
/// The parts of `check_bvh_options`: a resolution of 1 to `max_resolution` on each side
/// (or 0 x 0: the front end's own), a camera that `Camera` accepts, a finite exposure > 0.
void check_resolution(int width, int height);
void check_camera(const CameraView& camera);
void check_exposure(float exposure);
/// The scene file the options name, or the shipped hall.
std::string bvh_scene_file(const BvhOptions& options);

/// Loads a scene file to render: as `cglib::load_scene`, and throws `std::runtime_error`
/// naming the file if it holds no triangles.
SceneFile load_bvh_scene(const std::string& path);
/// The bounds of every vertex of `soup` (min > max for no vertex).
void soup_bounds(const TriangleSoup& soup, glm::vec3* lo, glm::vec3* hi);
/// The camera to render with: `given` (checked by `check_camera`), else the scene file's,
/// else one that frames the scene at the aspect of `width x height`. Throws
/// `std::runtime_error` naming `scene_path` if the scene's camera, or the one that frames
/// it, is one `Camera` refuses (e.g. a field of view of 180 degrees in float, or a scene so
/// large that the framing camera's position is not finite).
CameraView choose_camera(const std::optional<CameraView>& given, const SceneFile& scene, const std::string& scene_path,
    int width, int height);

/// The work of rendering `mode` at `width x height`, one primary ray per `pixel_block` x
/// `pixel_block` pixels, with a BVH of depth `tree_depth`, in work units (work_limit.h):
/// rays x (tree depth + 1), a shadow ray per primary ray in Shaded.
double render_work(int width, int height, RenderMode mode, int tree_depth, int pixel_block = 1);
/// Checks one render of `mode` before it starts: throws `WorkLimitError` for work above
/// `max_work()`, and `std::runtime_error` if its frame and picture would not fit in memory
/// (work_limit.h). `threads`: the render's threads, 0 for all.
void check_render(int width, int height, RenderMode mode, int tree_depth, int pixel_block = 1, int threads = 0);

/// `cg --bvh`: loads the scene, builds its BVH (reporting its statistics) and renders every
/// mode, or only `only_mode`, into `bvh_<mode>.png`; with `options.inspect`, only the
/// inspection of that pixel over `only_mode` (default Shaded), as `run_inspection` makes it.
/// Checks the work of every render and the memory of every picture after building the BVH,
/// before the first render (throwing as `check_render` does, naming the scene file), and
/// reports the estimate if it is a second or more. Once SIGINT has arrived, a render stops
/// after its tiles in flight and the job throws `Interrupted` (interrupt.h).
std::vector<Output> run_bvh(const BvhOptions& options, std::optional<RenderMode> only_mode, Report& report);

} // namespace cglib::jobs
