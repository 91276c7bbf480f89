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
    for (FourierMethod m : {FourierMethod::DFT, FourierMethod::FFT})
        if (name == method_name(m))
            return m;
    return std::nullopt;
}

void check_fourier_options(const FourierOptions& options)
{
    if (!framework_methods && options.method == FourierMethod::FFT)
        throw std::invalid_argument("the FFT is not part of the students' package");
    if (!(options.amplitude_decades > 0.0) || !std::isfinite(options.amplitude_decades))
        throw std::invalid_argument("the amplitude decades must be a number > 0, got " +
                                    std::to_string(options.amplitude_decades));
}

std::string spectrum_file(const FourierOptions& options)
{
    return options.spectrum_file.empty() ? cglib::asset_path("mystery.pfm") : options.spectrum_file;
}

ComplexImage load_spectrum(const std::string& path)
{
    return Image::image_to_complex(Image::load(path), Image::SPECTRUM);
}

ComplexImage reconstruct(const ComplexImage& spectrum, FourierMethod method)
{
#if CGLIB_INSTRUCTOR_EDITION
    if (method == FourierMethod::FFT)
        return cglib::fft_2d(spectrum, DiscreteFourier2D::INVERSE);
#else
    check_fourier_options({"", method});
#endif
    return DiscreteFourier2D::transform(spectrum, DiscreteFourier2D::INVERSE);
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

    const auto start = std::chrono::steady_clock::now();
    const ComplexImage reconstruction = reconstruct(spectrum, options.method);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.line(format("Fourier: %s (%dx%d), %d thread(s)", path.c_str(), spectrum.width, spectrum.height,
                       cglib::thread_count()));
    report.line(format("inverse transform (%s): %.2f ms, largest |imaginary part| / largest |real part| = %.3g",
                       options.method == FourierMethod::FFT ? "fft, the framework's" : "dft, DiscreteFourier2D::transform",
                       seconds * 1e3, imaginary_ratio(reconstruction)));

    std::vector<Output> outputs;
    outputs.push_back({"reconstruction.png", Image::complex_to_image(reconstruction, Image::GREY)});
    outputs.push_back({"amplitude.png", cglib::amplitude_image(spectrum, options.amplitude_decades)});
    outputs.push_back({"phase.png", cglib::phase_image(spectrum)});
    return outputs;
}

} // namespace cglib::jobs
