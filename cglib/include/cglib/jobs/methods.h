/// \file
/// The methods the jobs offer by name, and the batch jobs `cg` runs besides the sheet's: the
/// registry that `cg`'s options, its help and the viewer's choices are made from. Each kind
/// starts with the sheet's own method, its default: the median builder (task 2a), the
/// recursive traversal (task 2b) and the separable DFT (task 3). A program may add more
/// before it starts (an extension folder does so from a static object in its own sources),
/// and everything that lists or checks a method's name asks here.
#pragma once

#include <cglib/core/complex_image.h>
#include <cglib/jobs/batch.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/renderer.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

namespace cglib {
class TraversalRecorder;
}

namespace cglib::jobs {

/// A way to build a BVH.
struct BvhBuilderMethod {
    std::string name; ///< as the command line takes it: "median"
    std::string description; ///< one line for the help
    /// The leaf sizes it takes (`BvhConfig::max_triangles_in_leaf`).
    int min_leaf_size = BVH::MAX_TRIANGLES_IN_LEAF, max_leaf_size = BVH::MAX_TRIANGLES_IN_LEAF;
    /// The builder for a leaf size in that range.
    std::function<BVH::Builder(int max_triangles_in_leaf)> make;
};

/// A way to answer the nearest-hit queries of a built BVH.
struct BvhTraversalMethod {
    std::string name; ///< "recursive"
    std::string description;
    /// What a renderer runs: the nearest hit, and the any hit of shadow rays.
    BvhQueries queries;
    /// The nearest hit, telling `recorder` (the ray inspector's, bvh_trace.h) each box test
    /// and leaf test in order.
    std::function<bool(const BVH&, const Ray&, Intersection*, TraversalRecorder& recorder)> recorded;
    /// The ray-box tests of one nearest-hit query, for the cost plots; none: the boxes of the
    /// whole tree that the ray meets (`count_aabb_intersections`).
    std::function<int(const BVH&, const Ray&)> box_tests;
};

/// A way to compute the inverse transform (2) of a spectrum.
struct FourierTransformMethod {
    std::string name; ///< "dft"
    std::string description;
    std::function<ComplexImage(const ComplexImage& spectrum)> inverse;
    /// Its work for `width x height` values, in work units (work_limit.h).
    std::function<double(int width, int height)> work;
    /// True if it runs on `thread_count()` threads; else it runs on the calling thread,
    /// which the work watch measures while it runs (work_watch.h).
    bool parallel = false;
};

/// A batch job besides the sheet's three: its flag, and the flags that only it reads.
struct BatchJob {
    std::string flag; ///< "--name"
    std::string description;
    struct Modifier {
        std::string flag, description;
    };
    std::vector<Modifier> modifiers;
    /// Runs the job, writing its own files into `folder`; `given` holds the modifiers given.
    std::function<void(const std::set<std::string>& given, const std::string& folder, Report& report)> run;
};

/// Every method of a kind, the sheet's first.
const std::vector<BvhBuilderMethod>& bvh_builders();
const std::vector<BvhTraversalMethod>& bvh_traversals();
const std::vector<FourierTransformMethod>& fourier_methods();
const std::vector<BatchJob>& batch_jobs();

/// Adds a method or a job. Throws `std::invalid_argument` for a name already taken.
void add_bvh_builder(BvhBuilderMethod method);
void add_bvh_traversal(BvhTraversalMethod method);
void add_fourier_method(FourierTransformMethod method);
void add_batch_job(BatchJob job);

/// The method of that name. Throws `std::invalid_argument` for another, naming the names
/// there are.
const BvhBuilderMethod& bvh_builder_method(const std::string& name);
const BvhTraversalMethod& bvh_traversal_method(const std::string& name);
const FourierTransformMethod& fourier_method(const std::string& name);

} // namespace cglib::jobs
