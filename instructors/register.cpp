// The instructors' methods and batch job in the registry (cglib/jobs/methods.h): the SAH
// builder, the iterative traversal, the FFT and cg --tradeoffs. Each program that links the
// target cglib_instructors_registry gets them from this file's static object.
#include <cglib/jobs/methods.h>
#include <cglib/methods/bvh_sah_builder.h>
#include <cglib/methods/bvh_traversal.h>
#include <cglib/methods/fft.h>
#include <cglib/studies/tradeoffs_job.h>

#include <cmath>

namespace {

namespace jobs = cglib::jobs;

bool nearest_by_iteration(const BVH& bvh, const Ray& ray, Intersection* isect)
{
    return cglib::intersect_nearest(bvh, ray, isect);
}

void register_all()
{
    jobs::add_bvh_builder({
        "sah",
        "the framework's binned surface area heuristic",
        cglib::min_sah_leaf_size,
        cglib::max_sah_leaf_size,
        [](int max_triangles_in_leaf) { return cglib::sah_builder(max_triangles_in_leaf); },
    });
    jobs::add_bvh_traversal({
        "iterative",
        "the framework's, with an explicit stack",
        { nearest_by_iteration, cglib::intersect_any },
        [](const BVH& bvh, const Ray& ray, Intersection* isect, cglib::TraversalRecorder& recorder) {
            return cglib::intersect_nearest(bvh, ray, isect, recorder);
        },
        [](const BVH& bvh, const Ray& ray) {
            cglib::TraversalCounters counters;
            Intersection isect;
            cglib::intersect_nearest(bvh, ray, &isect, &counters);
            return counters.box_tests;
        },
    });
    jobs::add_fourier_method({
        "fft",
        "the framework's fast transform (fft.h)",
        [](const ComplexImage& spectrum) { return cglib::fft_2d(spectrum, DiscreteFourier2D::INVERSE); },
        [](int width, int height) {
            // Each line of n values: at most three transforms of 4n values (Bluestein), log2(4n) passes each.
            const double m = height, n = width;
            return m * n * 3.0 * (std::log2(4.0 * m) + std::log2(4.0 * n)) * jobs::dft_term_units;
        },
        true,
    });
    jobs::add_batch_job({
        "--tradeoffs",
        "measure the speed/accuracy trade of every setting: report.md, CSVs and plots in tradeoffs/",
        { { "--quick", "fewer sizes and repetitions (under a minute)" } },
        [](const std::set<std::string>& given, const std::string& folder, jobs::Report& report) {
            jobs::run_tradeoffs_job({ given.count("--quick") > 0 }, folder, report);
        },
    });
}

// Constructed before main: the registry holds these before cg reads its command line.
const struct Registration {
    Registration() { register_all(); }
} registration;

} // namespace
