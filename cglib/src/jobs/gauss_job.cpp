// Task 1 as a job (see jobs/gauss_job.h).
#include <cglib/jobs/gauss_job.h>

#include <cglib/core/asset_paths.h>
#include <cglib/core/kernel_arguments.h>
#include <cglib/core/parallel.h>
#include <cglib/jobs/work_watch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cglib::jobs {

std::vector<GaussSetting> sheet_gauss_settings()
{
    return { { 5.0f, 9 }, { 10.0f, 49 } };
}

std::string setting_id(const GaussSetting& setting)
{
    std::ostringstream id;
    id << "sigma" << setting.sigma << "_" << setting.kernel_size << "x" << setting.kernel_size;
    return id.str();
}

std::string setting_label(const GaussSetting& setting)
{
    std::ostringstream label;
    label << "sigma " << setting.sigma << ", " << setting.kernel_size << "x" << setting.kernel_size;
    return label.str();
}

const char* method_id(GaussMethod method)
{
    return method == GaussMethod::Filter2D ? "2d" : "separable";
}

const char* method_label(GaussMethod method)
{
    return method == GaussMethod::Filter2D ? "2D" : "separable";
}

GaussSetting custom_gauss_setting(float sigma, std::optional<int> kernel_size)
{
    const int size = kernel_size.value_or(cglib::gaussian_kernel_size(sigma));
    cglib::check_gaussian_kernel_arguments(size, sigma);
    if (size > max_custom_kernel_size)
        throw std::invalid_argument("kernel size " + std::to_string(size) + " is above the limit of "
            + std::to_string(max_custom_kernel_size) + " (sigma " + std::to_string(sigma) + ")");
    return { sigma, size };
}

void check_gauss_options(const GaussOptions& options)
{
    if (options.kernel_size && !options.sigma)
        throw std::invalid_argument("a kernel size needs a sigma");
    if (options.sigma)
        custom_gauss_setting(*options.sigma, options.kernel_size);
}

std::string gauss_image_file(const GaussOptions& options)
{
    return options.image_file.empty() ? cglib::asset_path("astronaut.png") : options.image_file;
}

double gauss_work(int width, int height, const GaussSetting& setting, GaussMethod method)
{
    const double k = setting.kernel_size;
    const double taps = method == GaussMethod::Filter2D ? k * k : 2.0 * k;
    return static_cast<double>(width) * static_cast<double>(height) * taps * filter_tap_units;
}

namespace {

std::string size_text(const Image& image)
{
    return std::to_string(image.width()) + "x" + std::to_string(image.height());
}

} // namespace

Image gauss_filter(const Image& image, const GaussSetting& setting, Image::WrapMode wrap, GaussMethod method,
    const std::string& source)
{
    const std::string what = (source.empty() ? std::string() : source + ": ") + "the " + method_label(method)
        + " filter (" + setting_label(setting) + ") of " + size_text(image) + " pixels";
    const double work = gauss_work(image.width(), image.height(), setting, method);
    check_work(what, work);
    check_memory(what, 2.0 * image_bytes(image.width(), image.height())); // the result, and the separable's rows
    const int k = setting.kernel_size;
    Image result = run_watched(what, work, [&] {
        return method == GaussMethod::Filter2D
            ? image.filter(Image::create_gaussian_kernel_2d(k, setting.sigma), k, wrap)
            : image.filter_separable(Image::create_gaussian_kernel_1d(k, setting.sigma), wrap);
    });
    if (result.width() != image.width() || result.height() != image.height())
        throw std::runtime_error(
            std::string(method == GaussMethod::Filter2D ? "Image::filter" : "Image::filter_separable") + " returned a "
            + std::to_string(result.width()) + "x" + std::to_string(result.height()) + " image for a "
            + std::to_string(image.width()) + "x" + std::to_string(image.height()) + " one");
    return result;
}

float max_abs_difference(const Image& a, const Image& b)
{
    if (a.width() != b.width() || a.height() != b.height())
        throw std::runtime_error("Image::filter returned a " + std::to_string(a.width()) + "x"
            + std::to_string(a.height()) + " image, Image::filter_separable a " + std::to_string(b.width()) + "x"
            + std::to_string(b.height()) + " one");
    float difference = 0.0f;
    for (size_t i = 0; i < a.pixels().size(); ++i)
        for (int c = 0; c < 4; ++c)
            difference = std::max(difference, std::abs(a.pixels()[i][c] - b.pixels()[i][c]));
    return difference;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

std::vector<Output> run_gauss(const GaussOptions& options, Report& report)
{
    check_gauss_options(options);
    const std::string path = gauss_image_file(options);
    const Image original = Image::load(path);
    const std::vector<GaussSetting> settings = options.sigma
        ? std::vector<GaussSetting> { custom_gauss_setting(*options.sigma, options.kernel_size) }
        : sheet_gauss_settings();

    // Everything the job will do and hold, before it starts: both filters for every setting,
    // the original, the results kept for writing, and the separable filter's rows.
    const std::string what = path + ": filtering " + size_text(original) + " pixels for "
        + (options.sigma ? setting_label(settings.front()) : std::string("the sheet's settings"));
    double work = 0.0;
    for (const GaussSetting& setting : settings)
        for (GaussMethod method : gauss_methods)
            work += gauss_work(original.width(), original.height(), setting, method);
    check_work(what, work);
    const double images = 2.0 + 2.0 * static_cast<double>(settings.size());
    check_memory(what, images * image_bytes(original.width(), original.height()));

    std::vector<Output> outputs;
    outputs.push_back({ "gauss_original.png", original });
    report.line(format(
        "Gauss: %s (%dx%d), %d thread(s)", path.c_str(), original.width(), original.height(), cglib::thread_count()));
    if (estimated_seconds(work) >= 1.0)
        report.line("  " + describe_estimate(work));
    report.line(format("%-18s %-10s %10s %16s", "setting", "method", "time [ms]", "max |2D - sep|"));
    for (const GaussSetting& setting : settings) {
        Image filtered[2];
        double seconds[2];
        for (int m = 0; m < 2; ++m) {
            throw_if_interrupted();
            const auto start = std::chrono::steady_clock::now();
            filtered[m] = gauss_filter(original, setting, options.wrap, gauss_methods[m], path);
            seconds[m] = seconds_since(start);
        }
        const float difference = max_abs_difference(filtered[0], filtered[1]);
        const std::string name = setting_id(setting);
        report.line(format("%-18s %-10s %10.2f %16s", name.c_str(), "2D", seconds[0] * 1e3, ""));
        report.line(format("%-18s %-10s %10.2f %16.3g", name.c_str(), "separable", seconds[1] * 1e3, difference));
        for (int m = 0; m < 2; ++m)
            outputs.push_back({ "gauss_" + name + "_" + method_id(gauss_methods[m]) + ".png", std::move(filtered[m]) });
    }
    throw_if_interrupted();
    return outputs;
}

} // namespace cglib::jobs
