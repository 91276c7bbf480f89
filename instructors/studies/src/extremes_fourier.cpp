// The Fourier extremes (see jobs/extremes.h): 1xN and Nx1, primes, amplitudes near FLT_MAX
// and FLT_MIN, for the sheet's DFT (and the framework's FFT), against a long double
// reference.
#include "extremes_cases.h"
#include "fourier_reference.h"

#include <cglib/jobs/batch.h>
#include <cglib/studies/tradeoffs_job.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace cglib::jobs {
namespace {

using namespace tradeoffs;

struct Size {
    int width, height;
};

// The study's signal of that size times `amplitude` (real and imaginary parts in
// [-amplitude, amplitude]).
ComplexImage scaled_signal(Size size, double amplitude)
{
    ComplexImage signal = fourier_study_signal(size.width, size.height);
    for (std::complex<float>& z : signal.values)
        z = { float(double(z.real()) * amplitude), float(double(z.imag()) * amplitude) };
    return signal;
}

// Every method on every size; the case's error is the largest over the methods named in
// `bounded` (the others are only reported in the detail).
ExtremeResult measure(const Extreme& extreme, const std::vector<Size>& sizes, double (*amplitude)(Size),
    const std::vector<std::string>& bounded)
{
    ExtremeResult result { extreme, 0.0, "" };
    std::string worst_at;
    std::vector<double> largest(fourier_methods().size(), 0.0);
    for (const Size size : sizes) {
        const ComplexImage signal = scaled_signal(size, amplitude(size));
        const std::vector<std::complex<double>> reference = reference_inverse(signal);
        const std::vector<Method> methods = fourier_methods();
        for (size_t m = 0; m < methods.size(); ++m) {
            double error = relative_l2_error(methods[m].inverse(signal), reference);
            if (std::isnan(error))
                error = std::numeric_limits<double>::infinity();
            largest[m] = std::max(largest[m], error);
            const bool counts = std::find(bounded.begin(), bounded.end(), methods[m].name) != bounded.end();
            if (counts && !(error <= result.error)) {
                result.error = error;
                worst_at = format("%dx%d, %s", size.width, size.height, methods[m].name);
            }
        }
    }
    const std::vector<Method> methods = fourier_methods();
    result.detail = "worst: " + worst_at + "; largest per method:";
    for (size_t m = 0; m < methods.size(); ++m)
        result.detail += format(" %s %.2g%s", methods[m].name, largest[m], m + 1 < methods.size() ? "," : "");
    return result;
}

std::vector<std::string> accurate_methods()
{
    return { "dft double", "fft" };
}

double unit(Size)
{
    return 1.0;
}

// No partial sum of any method can overflow: each is at most sqrt(2) M N times the
// amplitude.
double safe_for_every_sum(Size s)
{
    return double(FLT_MAX) / (4.0 * double(s.width) * s.height);
}

// The largest amplitude whose transform is representable whatever the input: every output
// is at most sqrt(2) sqrt(MN) times it.
double outputs_near_flt_max(Size s)
{
    return double(FLT_MAX) / (2.0 * std::sqrt(double(s.width) * s.height));
}

double flt_min(Size)
{
    return double(FLT_MIN);
}

} // namespace

std::vector<ExtremeCase> fourier_extreme_cases()
{
    std::vector<ExtremeCase> cases;
    const std::vector<std::string> accurate = accurate_methods();
    const std::string names = "the DFT with double sums and the FFT";
    {
        const Extreme e { "FourierExtremes.OneByNAndNByOneMatchTheReference", "Fourier",
            "1x1, 1x2, 2x1, 1x3, 1x1999, 1999x1 (random values in [-1, 1])", "largest relative L2 error of " + names,
            1e-6 };
        cases.push_back({ e,
            [e, accurate] {
                return measure(e, { { 1, 1 }, { 1, 2 }, { 2, 1 }, { 1, 3 }, { 1, 1999 }, { 1999, 1 } }, unit, accurate);
            } });
    }
    {
        const Extreme e { "FourierExtremes.PrimeSizesMatchTheReference", "Fourier", "7x11, 31x37, 127x131, 251x3",
            "largest relative L2 error of " + names, 1e-6 };
        cases.push_back({ e, [e, accurate] {
                             return measure(e, { { 7, 11 }, { 31, 37 }, { 127, 131 }, { 251, 3 } }, unit, accurate);
                         } });
    }
    {
        const Extreme e { "FourierExtremes.AmplitudesUpToFltMaxOverMNAreSafeForEveryMethod", "Fourier",
            "16x16, 61x47, 1x1999 with amplitude FLT_MAX / (4 M N): no sum can overflow",
            "largest relative L2 error of every method, float sums too", 1e-5 };
        std::vector<std::string> every;
        for (const Method& m : fourier_methods())
            every.push_back(m.name);
        cases.push_back({ e, [e, every] {
                             return measure(e, { { 16, 16 }, { 61, 47 }, { 1, 1999 } }, safe_for_every_sum, every);
                         } });
    }
    {
        const Extreme e { "FourierExtremes.DoubleSumsKeepOutputsNearFltMax", "Fourier",
            "16x16, 61x47 with amplitude FLT_MAX / (2 sqrt(M N)): outputs up to 0.7 FLT_MAX",
            "relative L2 error of the DFT with double sums (the float sums and the FFT, reported, may "
            "overflow)",
            1e-6 };
        cases.push_back({ e, [e] {
                             return measure(e, { { 16, 16 }, { 61, 47 } }, outputs_near_flt_max, { "dft double" });
                         } });
    }
    {
        const Extreme e { "FourierExtremes.AmplitudesNearFltMinKeepTheirAccuracy", "Fourier",
            "16x16, 61x47, 1x1999 with amplitude FLT_MIN (products fall into the denormals)",
            "largest relative L2 error of " + names, 1e-5 };
        cases.push_back({ e, [e, accurate] {
                             return measure(e, { { 16, 16 }, { 61, 47 }, { 1, 1999 } }, flt_min, accurate);
                         } });
    }
    return cases;
}

} // namespace cglib::jobs
