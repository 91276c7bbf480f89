// The registry of methods and batch jobs (see jobs/methods.h), with the sheet's methods.
#include <cglib/jobs/methods.h>

#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/jobs/work_limit.h>

#include <stdexcept>
#include <utility>

namespace cglib::jobs {
namespace {

std::vector<BvhBuilderMethod>& builders()
{
    static std::vector<BvhBuilderMethod> methods = { {
        "median",
        "the sheet's object median split, BVH::build_bvh (task 2a)",
        BVH::MAX_TRIANGLES_IN_LEAF,
        BVH::MAX_TRIANGLES_IN_LEAF,
        [](int) -> BVH::Builder { return [](BVH& bvh) { bvh.build_bvh(0, 0); }; },
    } };
    return methods;
}

std::vector<BvhTraversalMethod>& traversals()
{
    static std::vector<BvhTraversalMethod> methods = { {
        "recursive",
        "the sheet's BVH::intersect_recursive (task 2b)",
        { intersect_by_recursion, nullptr }, // shadow rays by it too
        // The hook records the sheet's traversal: its box and leaf calls report to the
        // recorder that trace_ray installs.
        [](const BVH& bvh, const Ray& ray, Intersection* isect, TraversalRecorder&) {
            return intersect_by_recursion(bvh, ray, isect);
        },
        nullptr,
    } };
    return methods;
}

std::vector<FourierTransformMethod>& transforms()
{
    static std::vector<FourierTransformMethod> methods = { {
        "dft",
        "the sheet's separable DFT, DiscreteFourier2D::transform (task 3)",
        [](const ComplexImage& spectrum) { return DiscreteFourier2D::transform(spectrum, DiscreteFourier2D::INVERSE); },
        [](int width, int height) {
            const double m = height, n = width;
            return m * n * (m + n) * dft_term_units;
        },
        false,
    } };
    return methods;
}

std::vector<BatchJob>& jobs()
{
    static std::vector<BatchJob> list;
    return list;
}

// A method's name, and a batch job's.
const std::string& name_of(const BvhBuilderMethod& m)
{
    return m.name;
}
const std::string& name_of(const BvhTraversalMethod& m)
{
    return m.name;
}
const std::string& name_of(const FourierTransformMethod& m)
{
    return m.name;
}
const std::string& name_of(const BatchJob& job)
{
    return job.flag;
}

template <class Entry> void add(std::vector<Entry>& entries, Entry entry, const char* kind)
{
    for (const Entry& e : entries)
        if (name_of(e) == name_of(entry))
            throw std::invalid_argument(std::string("there is a ") + kind + " named '" + name_of(entry) + "' already");
    entries.push_back(std::move(entry));
}

template <class Method>
const Method& find(const std::vector<Method>& methods, const std::string& name, const char* kind)
{
    std::string names;
    for (const Method& m : methods) {
        if (m.name == name)
            return m;
        names += (names.empty() ? "" : ", ") + m.name;
    }
    throw std::invalid_argument(std::string("there is no ") + kind + " '" + name + "' (there is: " + names + ")");
}

} // namespace

const std::vector<BvhBuilderMethod>& bvh_builders()
{
    return builders();
}

const std::vector<BvhTraversalMethod>& bvh_traversals()
{
    return traversals();
}

const std::vector<FourierTransformMethod>& fourier_methods()
{
    return transforms();
}

const std::vector<BatchJob>& batch_jobs()
{
    return jobs();
}

void add_bvh_builder(BvhBuilderMethod method)
{
    add(builders(), std::move(method), "builder");
}

void add_bvh_traversal(BvhTraversalMethod method)
{
    add(traversals(), std::move(method), "traversal");
}

void add_fourier_method(FourierTransformMethod method)
{
    add(transforms(), std::move(method), "Fourier method");
}

void add_batch_job(BatchJob job)
{
    add(jobs(), std::move(job), "batch job");
}

const BvhBuilderMethod& bvh_builder_method(const std::string& name)
{
    return find(builders(), name, "builder");
}

const BvhTraversalMethod& bvh_traversal_method(const std::string& name)
{
    return find(traversals(), name, "traversal");
}

const FourierTransformMethod& fourier_method(const std::string& name)
{
    return find(transforms(), name, "Fourier method");
}

} // namespace cglib::jobs
