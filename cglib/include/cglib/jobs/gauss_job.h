/// \file
/// Task 1, the Gaussian filter, as a job: its settings (the sheet's two and a custom one),
/// the input image, the two filters run through the students' functions, and the batch
/// job `cg --gauss`. The viewer's Gauss scene shows the same pictures.
#pragma once

#include <cglib/core/image.h>
#include <cglib/jobs/batch.h>

#include <optional>
#include <string>
#include <vector>

namespace cglib::jobs {

/// One filter setting: standard deviation in pixels and kernel size (odd).
struct GaussSetting {
    float sigma = 1.0f;
    int kernel_size = 3;
    bool operator==(const GaussSetting& o) const { return sigma == o.sigma && kernel_size == o.kernel_size; }
};

/// The sheet's figure 1: sigma 5 with a 9x9 kernel, sigma 10 with 49x49.
std::vector<GaussSetting> sheet_gauss_settings();
/// The setting's name in file names and picture ids, e.g. "sigma5_9x9".
std::string setting_id(const GaussSetting& setting);
/// The setting as the viewer labels it, e.g. "sigma 5, 9x9".
std::string setting_label(const GaussSetting& setting);

/// The largest kernel a custom setting may have: the 2D filter costs kernel_size^2
/// operations per pixel, and beyond this it runs for hours (sigma up to about 166 with the
/// automatic size).
constexpr int max_custom_kernel_size = 1001;

/// The two filters of task 1.
enum class GaussMethod {
    Filter2D, ///< task 1b: `Image::filter` with the 2D kernel
    Separable, ///< task 1c: `Image::filter_separable` with the 1D kernel
};
/// Both, in the order the sheet has them.
constexpr GaussMethod gauss_methods[] = { GaussMethod::Filter2D, GaussMethod::Separable };
/// "2d" or "separable", as file names and picture ids end.
const char* method_id(GaussMethod method);
/// "2D" or "separable", as the viewer labels them.
const char* method_label(GaussMethod method);

/// What `cg --gauss` and the viewer's Gauss scene start from.
struct GaussOptions {
    std::string image_file; ///< the image to filter; empty: assets/astronaut.png
    std::optional<float> sigma; ///< a custom setting's sigma: batch mode filters only it
    std::optional<int> kernel_size; ///< the custom kernel size; none: 2 * ceil(3 sigma) + 1
    Image::WrapMode wrap = Image::CLAMP;
};

/// Throws `std::invalid_argument` naming the value for a kernel size without a sigma, or a
/// custom setting the kernels refuse or larger than `max_custom_kernel_size`.
void check_gauss_options(const GaussOptions& options);
/// The image file the options name, or the shipped one.
std::string gauss_image_file(const GaussOptions& options);
/// The custom setting of `sigma` and `kernel_size` (none: automatic), checked as
/// `check_gauss_options` checks it.
GaussSetting custom_gauss_setting(float sigma, std::optional<int> kernel_size);

/// The work of filtering `width x height` pixels with `setting` by `method`, in work units
/// (work_limit.h): pixels x taps, k^2 taps for the 2D kernel, 2k for the separable one.
double gauss_work(int width, int height, const GaussSetting& setting, GaussMethod method);

/// `image` filtered with the students' functions: the kernel of task 1a for `setting`, then
/// `Image::filter` (1b) or `Image::filter_separable` (1c). Throws `WorkLimitError` before
/// it starts for work above `max_work()`, and after it for work that passed it while it ran
/// (work_watch.h), `std::runtime_error` if its images would not fit in memory
/// (work_limit.h), what the students' functions throw, and `std::runtime_error` if a result
/// is not of the image's size. `source`, if not empty, is the image's file, which the
/// messages of the work limit name first.
Image gauss_filter(const Image& image, const GaussSetting& setting, Image::WrapMode wrap, GaussMethod method,
    const std::string& source = "");

/// The largest difference of any channel of two filtered images; throws
/// `std::runtime_error` naming the two functions if their sizes differ.
float max_abs_difference(const Image& filtered_2d, const Image& separable);

/// `cg --gauss`: the original and, for every setting (the sheet's two, or the custom one),
/// both filters, with their times and their largest difference in the report. Outputs
/// `gauss_original.png` and `gauss_<setting>_<method>.png`. Checks the work of all filters
/// and the memory of all images first (throwing as `gauss_filter` does, naming the image
/// file), and reports the estimate if it is a second or more; throws `Interrupted` after
/// the current filter once SIGINT has arrived (interrupt.h).
std::vector<Output> run_gauss(const GaussOptions& options, Report& report);

} // namespace cglib::jobs
