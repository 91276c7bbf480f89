/// \file
/// Task 3 (bonus), the Fourier transform, as a job: the spectrum file, the reconstruction by
/// the students' `DiscreteFourier2D::transform` (or another transform of the registry,
/// methods.h), the check that the result is real, and the batch job `cg --fourier`. The viewer's Fourier scene shows
/// the same pictures.
#pragma once

#include <cglib/core/complex_image.h>
#include <cglib/core/spectrum_images.h>
#include <cglib/jobs/batch.h>

#include <optional>
#include <string>
#include <vector>

namespace cglib::jobs {

/// What `cg --fourier` and the viewer's Fourier scene start from.
struct FourierOptions {
    std::string spectrum_file; ///< R real, G imaginary part; empty: assets/mystery.pfm
    std::string method = "dft"; ///< a transform of the registry (methods.h)
    double amplitude_decades = cglib::amplitude_decades; ///< the amplitude picture: decades from white to black
};

/// Throws `std::invalid_argument` for a method the registry does not have, or amplitude
/// decades that are not finite and > 0.
void check_fourier_options(const FourierOptions& options);
/// The spectrum file the options name, or the shipped one.
std::string spectrum_file(const FourierOptions& options);
/// The spectrum in a file: red as the real, green as the imaginary part.
ComplexImage load_spectrum(const std::string& path);

/// The work of transforming `width x height` values by `method`, in work units
/// (work_limit.h); for the sheet's DFT M N (M + N) terms.
double fourier_work(int width, int height, const std::string& method);

/// The inverse transform (2) of `spectrum` by `method`. Throws `WorkLimitError` before it
/// starts for work above `max_work()`, and after it for work that passed it while it ran
/// (work_watch.h), and `std::runtime_error` if its values would not fit in memory
/// (work_limit.h). `source`, if not empty, is the spectrum's file, which the messages of
/// the work limit name first.
ComplexImage reconstruct(const ComplexImage& spectrum, const std::string& method, const std::string& source = "");
/// Largest |imaginary part| over largest |real part| of a reconstruction (0 for all zeros).
/// The spectrum of a real image inverts to a real image, so what is left is rounding; a
/// large value points at a wrong transform or a wrong spectrum.
double imaginary_ratio(const ComplexImage& reconstruction);

/// `cg --fourier`: reconstruction.png (grey), amplitude.png and phase.png of the spectrum.
/// Checks the work and memory first (as `reconstruct` does, naming the spectrum file) and
/// reports the estimate if it is a second or more; throws `Interrupted` after the
/// transform once SIGINT has arrived (interrupt.h).
std::vector<Output> run_fourier(const FourierOptions& options, Report& report);

} // namespace cglib::jobs
