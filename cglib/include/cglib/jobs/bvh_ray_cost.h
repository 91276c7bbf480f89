/// \file
/// The cost of single rays through a BVH: the time each nearest-hit query takes and the
/// ray-box tests it makes, as the viewer's BVH panel plots them for the frame just drawn.
#pragma once

#include <cglib/jobs/bvh_job.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/camera.h>
#include <cglib/rt/ray.h>

#include <atomic>
#include <string>
#include <vector>

namespace cglib::jobs {

/// What `measure_ray_costs` found, one entry per ray.
struct RayCosts {
    /// The nearest-hit query's time in nanoseconds, the clock's own overhead removed.
    std::vector<float> nanoseconds;
    /// Ray-box tests: the traversal's own count where it has one (methods.h), else the boxes
    /// of the whole tree the ray meets (`count_aabb_intersections`, the sheet's AABB
    /// Intersection Count).
    std::vector<float> box_tests;
    /// Which of the two `box_tests` holds, for a label: "box tests of the NAME traversal" or
    /// "boxes the ray meets".
    std::string box_test_label;

    double mean_nanoseconds() const;
    double mean_box_tests() const;
};

/// The primary rays of `camera` through the centres of a grid of at most `max_rays` (>= 1)
/// pixels spread evenly over the picture: the same rays for every tree of the same view.
std::vector<Ray> sample_primary_rays(const Camera& camera, int max_rays);

/// Times `config`'s nearest-hit query on each ray, on the calling thread, and counts its
/// box tests. Stops early, with the rays measured so far, once `cancelled` (if given)
/// turns true.
RayCosts measure_ray_costs(const BVH& bvh, const BvhConfig& config, const std::vector<Ray>& rays,
    const std::atomic<bool>* cancelled = nullptr);

} // namespace cglib::jobs
