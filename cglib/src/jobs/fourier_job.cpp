// Task 3 as a job (see jobs/fourier_job.h).
#include <cglib/jobs/fourier_job.h>

#include <cglib/core/asset_paths.h>
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/core/parallel.h>
#include <cglib/core/spectrum_images.h>
#include <cglib/jobs/methods.h>
#include <cglib/jobs/work_watch.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace cglib::jobs {

void check_fourier_options(const FourierOptions& options)
{
    fourier_method(options.method);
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

double fourier_work(int width, int height, const std::string& method)
{
    return fourier_method(method).work(width, height);
}

namespace {

// What the transform holds besides the spectrum: the sums in double and the result, and
// for the job the reconstruction's copy and three pictures of four floats.
constexpr double transform_bytes_per_value = 16.0 + 8.0;
constexpr double job_bytes_per_value = transform_bytes_per_value + 8.0 + 3.0 * 16.0;

std::string transform_name(const ComplexImage& spectrum, const std::string& method)
{
    std::string upper = method;
    for (char& c : upper)
        c = char(std::toupper(static_cast<unsigned char>(c)));
    return "the inverse " + upper + " of " + std::to_string(spectrum.width) + "x" + std::to_string(spectrum.height)
        + " values";
}

double values(const ComplexImage& spectrum)
{
    return static_cast<double>(spectrum.width) * static_cast<double>(spectrum.height);
}

} // namespace

ComplexImage reconstruct(const ComplexImage& spectrum, const std::string& method, const std::string& source)
{
    const FourierTransformMethod& transform = fourier_method(method);
    const std::string what = (source.empty() ? std::string() : source + ": ") + transform_name(spectrum, method);
    const double work = transform.work(spectrum.width, spectrum.height);
    check_work(what, work, transform.parallel ? cglib::thread_count() : 1);
    check_memory(what, transform_bytes_per_value * values(spectrum));
    if (transform.parallel)
        return transform.inverse(spectrum);
    return run_watched(what, work, [&] { return transform.inverse(spectrum); });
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
    const FourierTransformMethod& transform = fourier_method(options.method);
    const double work = transform.work(spectrum.width, spectrum.height);
    const int threads = transform.parallel ? cglib::thread_count() : 1;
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
        transform.name.c_str(), seconds * 1e3, imaginary_ratio(reconstruction)));

    std::vector<Output> outputs;
    outputs.push_back({ "reconstruction.png", Image::complex_to_image(reconstruction, Image::GREY) });
    outputs.push_back({ "amplitude.png", cglib::amplitude_image(spectrum, options.amplitude_decades) });
    outputs.push_back({ "phase.png", cglib::phase_image(spectrum) });
    return outputs;
}

} // namespace cglib::jobs
