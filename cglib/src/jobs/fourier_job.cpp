// Task 3 as a job (see jobs/fourier_job.h).
#include <cglib/jobs/fourier_job.h>

#include <cglib/core/asset_paths.h>
#include <cglib/core/discrete_fourier_2d.h>
#if CGLIB_INSTRUCTOR_EDITION
#include <cglib/core/fft.h>
#endif
#include <cglib/core/image.h>
#include <cglib/core/parallel.h>
#include <cglib/core/spectrum_images.h>
#include <cglib/jobs/work_watch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace cglib::jobs {

const char* method_name(FourierMethod method)
{
    return method == FourierMethod::FFT ? "fft" : "dft";
}

std::optional<FourierMethod> parse_fourier_method(const std::string& name)
{
    for (FourierMethod m : { FourierMethod::DFT, FourierMethod::FFT })
        if (name == method_name(m))
            return m;
    return std::nullopt;
}

void check_fourier_options(const FourierOptions& options)
{
    if (!framework_methods && options.method == FourierMethod::FFT)
        throw std::invalid_argument("the FFT is not part of the students' package");
    if (!(options.amplitude_decades > 0.0) || !std::isfinite(options.amplitude_decades))
        throw std::invalid_argument(
            "the amplitude decades must be a number > 0, got " + std::to_string(options.amplitude_decades));
}

std::string spectrum_file(const FourierOptions& options)
{
    return options.spectrum_file.empty() ? cglib::asset_path("mystery.pfm") : options.spectrum_file;
}

ComplexImage load_spectrum(const std::string& path)
{
    return Image::image_to_complex(Image::load(path), Image::SPECTRUM);
}

double fourier_work(int width, int height, FourierMethod method)
{
    const double m = height, n = width;
    if (method == FourierMethod::DFT)
        return m * n * (m + n) * dft_term_units;
    // Each line of n values: at most three transforms of 4n values, log2(4n) passes each.
    return m * n * 3.0 * (std::log2(4.0 * m) + std::log2(4.0 * n)) * dft_term_units;
}

namespace {

// What the transform holds besides the spectrum: the sums in double and the result, and
// for the job the reconstruction's copy and three pictures of four floats.
constexpr double transform_bytes_per_value = 16.0 + 8.0;
constexpr double job_bytes_per_value = transform_bytes_per_value + 8.0 + 3.0 * 16.0;

std::string transform_name(const ComplexImage& spectrum, FourierMethod method)
{
    return std::string("the inverse ") + (method == FourierMethod::FFT ? "FFT" : "DFT") + " of "
        + std::to_string(spectrum.width) + "x" + std::to_string(spectrum.height) + " values";
}

double values(const ComplexImage& spectrum)
{
    return static_cast<double>(spectrum.width) * static_cast<double>(spectrum.height);
}

} // namespace

ComplexImage reconstruct(const ComplexImage& spectrum, FourierMethod method, const std::string& source)
{
    const std::string what = (source.empty() ? std::string() : source + ": ") + transform_name(spectrum, method);
    const double work = fourier_work(spectrum.width, spectrum.height, method);
    check_work(what, work, method == FourierMethod::FFT ? cglib::thread_count() : 1);
    check_memory(what, transform_bytes_per_value * values(spectrum));
#if CGLIB_INSTRUCTOR_EDITION
    if (method == FourierMethod::FFT)
        return cglib::fft_2d(spectrum, DiscreteFourier2D::INVERSE);
#else
    check_fourier_options({ "", method });
#endif
    return run_watched(what, work, [&] { return DiscreteFourier2D::transform(spectrum, DiscreteFourier2D::INVERSE); });
}

double imaginary_ratio(const ComplexImage& reconstruction)
{
    float largest_real = 0.0f, largest_imaginary = 0.0f;
    for (const auto& z : reconstruction.values) {
        largest_real = std::max(largest_real, std::abs(z.real()));
        largest_imaginary = std::max(largest_imaginary, std::abs(z.imag()));
    }
    return largest_real > 0.0f ? largest_imaginary / largest_real : 0.0;
}

std::vector<Output> run_fourier(const FourierOptions& options, Report& report)
{
    check_fourier_options(options);
    const std::string path = spectrum_file(options);
    const ComplexImage spectrum = load_spectrum(path);
    const std::string what = path + ": " + transform_name(spectrum, options.method);
    const double work = fourier_work(spectrum.width, spectrum.height, options.method);
    const int threads = options.method == FourierMethod::FFT ? cglib::thread_count() : 1;
    check_work(what, work, threads);
    check_memory(what, job_bytes_per_value * values(spectrum));

    report.line(format(
        "Fourier: %s (%dx%d), %d thread(s)", path.c_str(), spectrum.width, spectrum.height, cglib::thread_count()));
    if (estimated_seconds(work, threads) >= 1.0)
        report.line("  " + describe_estimate(work, threads));
    const auto start = std::chrono::steady_clock::now();
    const ComplexImage reconstruction = reconstruct(spectrum, options.method, path);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    throw_if_interrupted();
    report.line(format("inverse transform (%s): %.2f ms, largest |imaginary part| / largest |real part| = %.3g",
        options.method == FourierMethod::FFT ? "fft, the framework's" : "dft, DiscreteFourier2D::transform",
        seconds * 1e3, imaginary_ratio(reconstruction)));

    std::vector<Output> outputs;
    outputs.push_back({ "reconstruction.png", Image::complex_to_image(reconstruction, Image::GREY) });
    outputs.push_back({ "amplitude.png", cglib::amplitude_image(spectrum, options.amplitude_decades) });
    outputs.push_back({ "phase.png", cglib::phase_image(spectrum) });
    return outputs;
}

} // namespace cglib::jobs
