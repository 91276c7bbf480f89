// The Gauss extremes (see jobs/extremes.h): the students' kernels and filters where float
// breaks, against references in long double and double.
#include "extremes_cases.h"

#include <cglib/oracles/filter.h>
#include <cglib/oracles/gaussian.h>

#include <cglib/core/image.h>
#include <cglib/jobs/batch.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace cglib::jobs {
namespace {

constexpr double unit_roundoff = 0x1p-24; // half an ulp of 1 in float
const Image::WrapMode wraps[] = { Image::ZERO, Image::CLAMP, Image::REPEAT };
const char* const wrap_names[] = { "zero", "clamp", "repeat" };

// Sigmas from 1e-30 to 1e30, every decade, and the float extremes.
std::vector<float> extreme_sigmas()
{
    std::vector<float> sigmas = { 0.0f, std::numeric_limits<float>::denorm_min(), FLT_MIN, FLT_MAX };
    for (int e = -30; e <= 30; ++e)
        sigmas.push_back(static_cast<float>(std::pow(10.0, e)));
    return sigmas;
}

Image random_image(int w, int h, float lo, float hi, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> value(lo, hi);
    Image image(w, h);
    for (glm::vec4& p : image.pixels())
        for (int c = 0; c < 4; ++c)
            p[c] = value(random);
    return image;
}

struct Worst {
    double error = 0.0;
    std::string where;
    void add(double e, const std::string& at)
    {
        if (!(e <= error)) { // NaN counts as the worst
            error = std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
            where = at;
        }
    }
};

// Both filters of `image` with (size, sigma) against the float64 reference, in every wrap
// mode, in units of the float sums' error bound: a float sum of n products is off by at
// most n rounding errors, `per_tap` each (u max|in| for normal numbers), and the weights'
// own rounding adds about 3 more. So (taps + 3) per_tap, with k^2 taps for 2D and 2 k
// (two passes) for separable, bounds |out - reference|, and the result is at most 1.
Worst filter_error(const Image& image, int size, float sigma, double per_tap, const std::string& name)
{
    Worst worst;
    const double bound_2d = (double(size) * size + 3.0) * per_tap, bound_separable = (2.0 * size + 3.0) * per_tap;
    const std::vector<double> weights = oracles::gaussian_kernel<double>(size, sigma);
    for (int m = 0; m < 3; ++m) {
        const std::vector<glm::dvec4> reference = oracles::filter_separable(image, weights, wraps[m]);
        const Image two_d = image.filter(Image::create_gaussian_kernel_2d(size, sigma), size, wraps[m]);
        const Image separable = image.filter_separable(Image::create_gaussian_kernel_1d(size, sigma), wraps[m]);
        for (size_t i = 0; i < reference.size(); ++i)
            for (int c = 0; c < 4; ++c) {
                const std::string at = format("%s, %s, pixel (%d, %d) channel %d", name.c_str(), wrap_names[m],
                    int(i) % image.width(), int(i) / image.width(), c);
                worst.add(std::abs(double(two_d.pixels()[i][c]) - reference[i][c]) / bound_2d, at + ", 2D");
                worst.add(
                    std::abs(double(separable.pixels()[i][c]) - reference[i][c]) / bound_separable, at + ", separable");
            }
    }
    return worst;
}

ExtremeResult result(const Extreme& extreme, const Worst& worst)
{
    return { extreme, worst.error, worst.where };
}

} // namespace

std::vector<ExtremeCase> gauss_extreme_cases()
{
    std::vector<ExtremeCase> cases;
    {
        const Extreme e { "GaussExtremes.SigmaFromTinyToHugeMatchesTheGaussian", "Gauss",
            "sigma 0, denormal, FLT_MIN, 1e-30 to 1e30 by decades, FLT_MAX; sizes 1 to 201",
            "largest |weight - long double Gaussian| (1D and 2D)", 3.0 * unit_roundoff };
        cases.push_back(
            { e, [e] {
                 Worst worst;
                 for (float sigma : extreme_sigmas())
                     for (int size : { 1, 3, 9, 49, 201 }) {
                         const std::vector<long double> exact = oracles::gaussian_kernel<long double>(size, sigma);
                         const std::vector<float> k1 = Image::create_gaussian_kernel_1d(size, sigma);
                         const std::vector<float> k2 = Image::create_gaussian_kernel_2d(size, sigma);
                         for (int i = 0; i < size; ++i) {
                             worst.add(std::abs(double(k1[size_t(i)] - exact[size_t(i)])),
                                 format("1D, size %d, sigma %g, weight %d", size, double(sigma), i));
                             for (int j = 0; j < size; ++j)
                                 worst.add(
                                     std::abs(double(k2[size_t(j * size + i)] - exact[size_t(i)] * exact[size_t(j)])),
                                     format("2D, size %d, sigma %g, weight (%d, %d)", size, double(sigma), i, j));
                         }
                     }
                 return result(e, worst);
             } });
    }
    {
        // Weights normalised in double and rounded to float once each are off by at most
        // half an ulp of themselves: their exact sum is 1 within u (and the double
        // arithmetic's 1e-11). Products of rounded 1D weights would be off by up to 3 u.
        const Extreme e { "GaussExtremes.TwoDimensionalWeightsSumToOneWithinFloatRounding", "Gauss",
            "every odd size 1 to 201, sigma 0.3, 1, 5, 10, 100, 1e30",
            "|sum of the 2D weights - 1|, summed exactly (in long double)", unit_roundoff + 1e-11 };
        cases.push_back(
            { e, [e] {
                 Worst worst;
                 for (float sigma : { 0.3f, 1.0f, 5.0f, 10.0f, 100.0f, 1e30f })
                     for (int size = 1; size <= 201; size += 2) {
                         long double sum = 0.0L;
                         for (float w : Image::create_gaussian_kernel_2d(size, sigma))
                             sum += w;
                         worst.add(double(std::abs(sum - 1.0L)), format("size %d, sigma %g", size, double(sigma)));
                     }
                 return result(e, worst);
             } });
    }
    {
        // The filters sum k^2 (2D) or 2 k (separable, two passes) products in float; a float
        // sum of n terms is off by at most n half-ulps of the sum.
        const Extreme e { "GaussExtremes.ConstantImageStaysConstantWithinTheFloatSums", "Gauss",
            "a 64x64 image of ones, clamp; the sheet's sigma 5 / 9x9 and sigma 10 / 49x49",
            "largest |out - 1| / (taps x half an ulp of 1): 1 is the float sums' worst case", 1.0 };
        cases.push_back(
            { e, [e] {
                 Worst worst;
                 Image ones(64, 64);
                 for (glm::vec4& p : ones.pixels())
                     p = glm::vec4(1.0f);
                 std::string detail;
                 for (const auto& [sigma, size] : { std::pair<float, int> { 5.0f, 9 }, { 10.0f, 49 } }) {
                     const Image a = ones.filter(Image::create_gaussian_kernel_2d(size, sigma), size, Image::CLAMP);
                     const Image b = ones.filter_separable(Image::create_gaussian_kernel_1d(size, sigma), Image::CLAMP);
                     double da = 0.0, db = 0.0;
                     for (size_t i = 0; i < a.pixels().size(); ++i)
                         for (int c = 0; c < 4; ++c) {
                             da = std::max(da, std::abs(double(a.pixels()[i][c]) - 1.0));
                             db = std::max(db, std::abs(double(b.pixels()[i][c]) - 1.0));
                         }
                     worst.add(da / (double(size) * size * unit_roundoff), format("%dx%d, 2D", size, size));
                     worst.add(db / (2.0 * size * unit_roundoff), format("%dx%d, separable", size, size));
                     detail += format("%s%dx%d: 2D gives 1%+.2g, separable 1%+.2g", detail.empty() ? "" : "; ", size,
                         size, double(a.pixel(32, 32).r) - 1.0, double(b.pixel(32, 32).r) - 1.0);
                 }
                 ExtremeResult r = result(e, worst);
                 r.detail += " (" + detail + ")";
                 return r;
             } });
    }
    {
        const Extreme e { "GaussExtremes.KernelWiderThanTheImageMatchesTheReference", "Gauss",
            "images 1x1, 2x3, 5x7 (values in [0, 1]) with sigma 10 / 49x49, every wrap mode",
            "largest |out - float64 reference| / ((taps + 3) u), 1 is the float sums' bound", 1.0 };
        cases.push_back({ e, [e] {
                             Worst worst;
                             for (const auto& [w, h] : { std::pair<int, int> { 1, 1 }, { 2, 3 }, { 5, 7 } }) {
                                 const Worst one = filter_error(random_image(w, h, 0.0f, 1.0f, unsigned(w * 10 + h)),
                                     49, 10.0f, unit_roundoff, format("%dx%d", w, h));
                                 worst.add(one.error, one.where);
                             }
                             return result(e, worst);
                         } });
    }
    {
        const Extreme e { "GaussExtremes.OneByOneAndPrimeSizesMatchTheReference", "Gauss",
            "images 1x1, 1x97, 97x1, 13x7, 31x37 with sigma 1.5 / 9x9, every wrap mode",
            "largest |out - float64 reference| / ((taps + 3) u), 1 is the float sums' bound", 1.0 };
        cases.push_back({ e, [e] {
                             Worst worst;
                             for (const auto& [w, h] :
                                 { std::pair<int, int> { 1, 1 }, { 1, 97 }, { 97, 1 }, { 13, 7 }, { 31, 37 } }) {
                                 const Worst one = filter_error(random_image(w, h, 0.0f, 1.0f, unsigned(w * 100 + h)),
                                     9, 1.5f, unit_roundoff, format("%dx%d", w, h));
                                 worst.add(one.error, one.where);
                             }
                             return result(e, worst);
                         } });
    }
    {
        const Extreme e { "GaussExtremes.ValuesNearFltMaxStayFiniteAndAccurate", "Gauss",
            "a 24x24 image of values in [FLT_MAX / 4, FLT_MAX / 2], sigma 10 / 49x49 and 2 / 13x13",
            "largest |out - float64 reference| / ((taps + 3) u FLT_MAX / 2), 1 is the float sums' bound; "
            "an overflow to infinity is infinite",
            1.0 };
        cases.push_back({ e, [e] {
                             Worst worst;
                             const Image image = random_image(24, 24, FLT_MAX / 4.0f, FLT_MAX / 2.0f, 3);
                             for (const auto& [sigma, size] : { std::pair<float, int> { 10.0f, 49 }, { 2.0f, 13 } }) {
                                 const Worst one = filter_error(image, size, sigma, unit_roundoff * FLT_MAX / 2.0,
                                     format("sigma %g, %dx%d", double(sigma), size, size));
                                 worst.add(one.error, one.where);
                             }
                             return result(e, worst);
                         } });
    }
    {
        const Extreme e { "", "Gauss", "a 16x16 image of FLT_MAX exactly, sigma 10 / 49x49, clamp (reported only)",
            "pixels that overflow to infinity, of 256 (the weights' float sum decides)",
            std::numeric_limits<double>::quiet_NaN() };
        cases.push_back(
            { e, [e] {
                 Image image(16, 16);
                 for (glm::vec4& p : image.pixels())
                     p = glm::vec4(FLT_MAX);
                 const Image a = image.filter(Image::create_gaussian_kernel_2d(49, 10.0f), 49, Image::CLAMP);
                 const Image b = image.filter_separable(Image::create_gaussian_kernel_1d(49, 10.0f), Image::CLAMP);
                 int inf_a = 0, inf_b = 0;
                 for (size_t i = 0; i < a.pixels().size(); ++i) {
                     inf_a += std::isinf(a.pixels()[i].r) ? 1 : 0;
                     inf_b += std::isinf(b.pixels()[i].r) ? 1 : 0;
                 }
                 return ExtremeResult { e, double(std::max(inf_a, inf_b)),
                     format("2D: %d infinite pixels, separable: %d", inf_a, inf_b) };
             } });
    }
    {
        // Below 2 FLT_MIN the float grid is 2^-149 everywhere: each product rounds by at most
        // half of that, and sums on that grid are exact.
        const Extreme e { "GaussExtremes.DenormalValuesKeepTheirAbsoluteAccuracy", "Gauss",
            "a 24x24 image of values in [0, FLT_MIN] (denormals after weighting), sigma 1.5 / 9x9",
            "largest |out - float64 reference| / ((taps + 3) 2^-150), 1 is the bound of the rounding "
            "on the denormals' grid",
            1.0 };
        cases.push_back({ e, [e] {
                             const Image image = random_image(24, 24, 0.0f, FLT_MIN, 5);
                             const Worst w = filter_error(image, 9, 1.5f, 0x1p-150, "24x24");
                             return result(e, w);
                         } });
    }
    return cases;
}

} // namespace cglib::jobs
