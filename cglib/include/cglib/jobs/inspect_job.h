/// \file
/// The ray inspector as a job: one pixel's primary ray traced with the BVH, builder,
/// traversal and intersector of a `BvhConfig`, every step recorded (rt/bvh_trace.h), and
/// the frame's per-node counts that the BVH explorer colours leaves by. `cg --bvh --inspect
/// X,Y` writes `inspect_X_Y.png` (the render with the trace drawn over it) and
/// `inspect_X_Y.txt` (the steps); the viewer's inspector shows the same.
#pragma once

#include <cglib/core/progress.h>
#include <cglib/jobs/batch.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/rt/bvh_topology.h>
#include <cglib/rt/bvh_trace.h>
#include <cglib/rt/camera.h>
#include <cglib/rt/renderer.h>

#include <glm/vec2.hpp>

#include <atomic>
#include <string>
#include <vector>

namespace cglib::jobs {

/// Throws `std::invalid_argument` naming --inspect unless pixel (x, y) lies in a
/// `width x height` picture.
void check_inspect_pixel(glm::ivec2 pixel, int width, int height);

/// The primary ray of `pixel`, as the renderer casts it (through the pixel's centre).
Ray pixel_ray(const Camera& camera, glm::ivec2 pixel);

/// `ray` traced with the traversal of `config`, every box and leaf test recorded: the
/// sheet's `intersect_recursive` through the hook of rt/traversal_hook.h, another
/// traversal of the registry through its own recording query (jobs/methods.h). What the
/// traversal throws (the skeleton's cglib::NotImplemented) is in the trace's `error`.
BvhTrace trace_query(const BVH& bvh, const BvhTopology& topology, const BvhConfig& config, const Ray& ray);

/// Microseconds the unrecorded query of `config` takes for `ray`, the least of `repeats`
/// runs: what the BVH Intersection Time view measures for the pixel. Negative if the
/// query throws.
double query_microseconds(const BVH& bvh, const BvhConfig& config, const Ray& ray, int repeats = 32);

/// Per-node counts of the primary rays of every `stride`-th pixel in both directions
/// (stride >= 1), traced with `config` on `threads` threads (0: all). Stops early, with
/// the rays counted so far, when `cancel` becomes true; adds one unit per row of rays to
/// `progress`. Rethrows what the traversal throws.
NodeCounts frame_node_counts(const BVH& bvh, const BvhConfig& config, const Camera& camera, int stride, int threads,
    const std::atomic<bool>* cancel = nullptr, ProgressReporter* progress = nullptr);

/// The stride for `frame_node_counts` that keeps a `width x height` frame under about
/// `max_rays` rays.
int counting_stride(int width, int height, int max_rays = 200000);

/// The inspection as text: `header` lines, then `describe_trace`, then the numbered steps.
std::string inspection_text(const BvhTrace& trace, const BVH& bvh, const std::vector<std::string>& header);

/// The name of the inspection's files without extension: "inspect_X_Y".
std::string inspection_name(glm::ivec2 pixel);

/// `cg --bvh --inspect`: renders `mode` with `camera`, draws the trace of `pixel` over it
/// (all steps) and returns `inspect_X_Y.png` and `inspect_X_Y.txt`. `scene` names the scene
/// in the text. Throws `std::invalid_argument` for a pixel outside the picture and
/// `std::runtime_error` if the render or the traversal fails (naming what is missing).
std::vector<Output> run_inspection(const BVH& bvh, const BvhOptions& options, const Camera& camera, RenderMode mode,
    const std::string& scene, Report& report);

} // namespace cglib::jobs
