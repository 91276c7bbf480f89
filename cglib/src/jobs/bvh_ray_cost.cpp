// The cost of single rays through a BVH (see jobs/bvh_ray_cost.h).
#include <cglib/jobs/bvh_ray_cost.h>

#include <cglib/jobs/methods.h>
#include <cglib/rt/renderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace cglib::jobs {
namespace {

using Clock = std::chrono::steady_clock;

double mean(const std::vector<float>& values)
{
    return values.empty() ? 0.0 : std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
}

// The time two clock readings in a row take apart: the median of many, subtracted from
// every ray's time.
double clock_overhead_ns()
{
    std::vector<double> samples(255);
    for (double& s : samples) {
        const auto a = Clock::now();
        const auto b = Clock::now();
        s = std::chrono::duration<double, std::nano>(b - a).count();
    }
    std::nth_element(samples.begin(), samples.begin() + 127, samples.end());
    return samples[127];
}

} // namespace

double RayCosts::mean_nanoseconds() const
{
    return mean(nanoseconds);
}

double RayCosts::mean_box_tests() const
{
    return mean(box_tests);
}

std::vector<Ray> sample_primary_rays(const Camera& camera, int max_rays)
{
    const int w = camera.width(), h = camera.height();
    // A grid with the picture's aspect: step pixels apart in both directions.
    const double step = std::max(1.0, std::sqrt(double(w) * h / std::max(1, max_rays)));
    const int columns = std::max(1, int(w / step)), rows = std::max(1, int(h / step));
    std::vector<Ray> rays;
    rays.reserve(size_t(columns) * size_t(rows));
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            const int x = int((i + 0.5) * w / columns), y = int((j + 0.5) * h / rows);
            rays.push_back(camera.ray(float(x) + 0.5f, float(y) + 0.5f));
        }
    return rays;
}

RayCosts measure_ray_costs(
    const BVH& bvh, const BvhConfig& config, const std::vector<Ray>& rays, const std::atomic<bool>* cancelled)
{
    const BvhQueries queries = bvh_queries(config);
    const std::function<int(const BVH&, const Ray&)>& box_tests = bvh_traversal_method(config.traversal).box_tests;
    const double overhead = clock_overhead_ns();
    RayCosts costs;
    costs.box_test_label = box_tests ? "box tests of the " + config.traversal + " traversal" : "boxes the ray meets";
    costs.nanoseconds.reserve(rays.size());
    costs.box_tests.reserve(rays.size());
    for (const Ray& ray : rays) {
        if (cancelled && *cancelled)
            break;
        Intersection isect;
        const auto start = Clock::now();
        queries.nearest(bvh, ray, &isect);
        const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
        costs.nanoseconds.push_back(float(std::max(0.0, ns - overhead)));
        costs.box_tests.push_back(float(box_tests ? box_tests(bvh, ray) : count_aabb_intersections(bvh, ray)));
    }
    return costs;
}

} // namespace cglib::jobs
