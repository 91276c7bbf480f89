// The Gauss studies of cg --tradeoffs (see jobs/tradeoffs_job.h): kernel size against the
// error to the untruncated Gaussian and the time, 2D against separable, float against
// double sums. The filters measured are the students' (through jobs::gauss_filter); the
// references and the double-sum variants are written here, independent of them.
#include <cglib/jobs/gauss_job.h>
#include <cglib/studies/tradeoffs_job.h>

#include "tradeoffs_support.h"

#include <cglib/oracles/filter.h>
#include <cglib/oracles/gaussian.h>

#include <cglib/core/asset_paths.h>

#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace cglib::jobs {
namespace {

using namespace tradeoffs;

// Half an 8-bit level: an error below it never changes a saved pixel.
constexpr double half_level = 0.5 / 255.0;

// The middle `size` x `size` pixels of `image` (all of it along a shorter side).
Image centre_crop(const Image& image, int size)
{
    const int w = std::min(size, image.width()), h = std::min(size, image.height());
    const int x0 = (image.width() - w) / 2, y0 = (image.height() - h) / 2;
    Image crop(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            crop.pixel(x, y) = image.pixel(x0 + x, y0 + y);
    return crop;
}

// The students' 2D filter (task 1b, as the reference solution writes it) with the sums in
// double: the same float weights and pixels, one rounding at the end.
Image filter_2d_double_sums(const Image& image, const std::vector<float>& kernel, int kernel_size, Image::WrapMode wrap)
{
    const int r = kernel_size / 2;
    Image result(image.width(), image.height());
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            glm::dvec4 sum(0.0);
            for (int j = 0; j < kernel_size; ++j)
                for (int i = 0; i < kernel_size; ++i)
                    sum += double(kernel[static_cast<size_t>(j * kernel_size + i)])
                        * glm::dvec4(image.getPixel(x + i - r, y + j - r, wrap));
            result.pixel(x, y) = glm::vec4(sum);
        }
    return result;
}

// The separable filter (task 1c) with double sums, its intermediate kept in double.
Image filter_separable_double_sums(const Image& image, const std::vector<float>& kernel, Image::WrapMode wrap)
{
    std::vector<double> weights(kernel.begin(), kernel.end());
    const std::vector<glm::dvec4> sums = oracles::filter_separable(image, weights, wrap);
    Image result(image.width(), image.height());
    for (size_t i = 0; i < sums.size(); ++i)
        result.pixels()[i] = glm::vec4(sums[i]);
    return result;
}

struct Error {
    double max = 0.0, rms = 0.0;
};

// The largest and the root-mean-square difference over every channel of every pixel.
Error error_to(const Image& image, const std::vector<glm::dvec4>& reference)
{
    Error e;
    double squares = 0.0;
    for (size_t i = 0; i < reference.size(); ++i)
        for (int c = 0; c < 4; ++c) {
            const double d = std::abs(double(image.pixels()[i][c]) - reference[i][c]);
            e.max = std::max(e.max, d);
            squares += d * d;
        }
    e.rms = reference.empty() ? 0.0 : std::sqrt(squares / (4.0 * double(reference.size())));
    return e;
}

Error error_between(const Image& a, const Image& b)
{
    std::vector<glm::dvec4> reference(b.pixels().begin(), b.pixels().end());
    return error_to(a, reference);
}

// The untruncated Gaussian: its weights beyond 8 sigma are below exp(-32), 1e-14 of the
// centre's.
std::vector<double> untruncated_weights(double sigma)
{
    return oracles::gaussian_kernel<double>(2 * static_cast<int>(std::ceil(8.0 * sigma)) + 1, sigma);
}

Study kernel_size_study(const Image& crop, const TradeoffOptions& options)
{
    Study study;
    study.task = "Gauss";
    Table& t = study.table;
    t.name = "gauss_kernel_size";
    t.title = "Gaussian kernel size against the error to the untruncated Gaussian and the time ("
        + std::to_string(crop.width()) + "x" + std::to_string(crop.height()) + " crop of astronaut.png, clamp)";
    t.columns = { "sigma", "kernel_size", "radius_in_sigmas", "setting", "max_error", "rms_error", "max_error_levels" };
    for (const std::string& c : ms_columns("separable_ms"))
        t.columns.push_back(c);
    for (const std::string& c : ms_columns("filter2d_ms"))
        t.columns.push_back(c);

    const int max_2d_size = options.quick ? 25 : 49;
    const std::vector<float> sigmas
        = options.quick ? std::vector<float> { 5.0f, 10.0f } : std::vector<float> { 2.0f, 5.0f, 10.0f };
    const std::vector<double> multiples = options.quick ? std::vector<double> { 1.0, 2.0, 3.0, 4.0 }
                                                        : std::vector<double> { 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0 };
    const std::vector<GaussSetting> sheet = sheet_gauss_settings();
    for (float sigma : sigmas) {
        const std::vector<glm::dvec4> exact = oracles::filter_separable(crop, untruncated_weights(sigma), Image::CLAMP);
        std::vector<std::pair<int, std::string>> sizes;
        for (double m : multiples)
            sizes.push_back(
                { 2 * static_cast<int>(std::ceil(m * sigma)) + 1, m == 3.0 ? "automatic (3 sigma)" : "sweep" });
        for (const GaussSetting& s : sheet)
            if (s.sigma == sigma)
                sizes.push_back({ s.kernel_size, "sheet" });
        std::sort(sizes.begin(), sizes.end());
        for (const auto& [size, kind] : sizes) {
            const GaussSetting setting { sigma, size };
            const Image filtered = gauss_filter(crop, setting, Image::CLAMP, GaussMethod::Separable);
            const Error e = error_to(filtered, exact);
            std::vector<Cell> row
                = { double(sigma), double(size), (size / 2) / double(sigma), kind, e.max, e.rms, e.max * 255.0 };
            add_ms(row, time_runs(repeats(options), [&] {
                gauss_filter(crop, setting, Image::CLAMP, GaussMethod::Separable);
            }));
            if (size <= max_2d_size)
                add_ms(row, time_runs(repeats(options), [&] {
                    gauss_filter(crop, setting, Image::CLAMP, GaussMethod::Filter2D);
                }));
            else
                row.insert(row.end(), 3, std::numeric_limits<double>::quiet_NaN());
            t.add(std::move(row));
        }
    }

    // Findings: the smallest radius below half an 8-bit level for every sigma, the sheet's
    // settings, and what 4 sigma costs over 3.
    const size_t c_sigma = t.column("sigma"), c_size = t.column("kernel_size"), c_max = t.column("max_error"),
                 c_r = t.column("radius_in_sigmas"), c_kind = t.column("setting"), c_time = t.column("separable_ms");
    auto row_at = [&](float sigma, double radius) -> const std::vector<Cell>* {
        for (const auto& row : t.rows)
            if (number(row[c_sigma]) == sigma && std::abs(number(row[c_r]) - radius) < 0.2
                && std::get<std::string>(row[c_kind]) != "sheet")
                return &row;
        return nullptr;
    };
    double enough = 0.0; // the smallest swept radius that is below half a level for every sigma
    for (double m : multiples) {
        bool all = true;
        for (float sigma : sigmas)
            if (const auto* row = row_at(sigma, m))
                all = all && number((*row)[c_max]) < half_level;
        if (all) {
            enough = m;
            break;
        }
    }
    double worst_automatic = 0.0, worst_below = 0.0, below = 0.0;
    for (float sigma : sigmas) {
        if (const auto* row = row_at(sigma, 3.0))
            worst_automatic = std::max(worst_automatic, number((*row)[c_max]));
        for (double m : multiples)
            if (m < enough && m > below)
                below = m;
    }
    for (float sigma : sigmas)
        if (const auto* row = row_at(sigma, below))
            worst_below = std::max(worst_below, number((*row)[c_max]));
    const auto* three = row_at(sigmas.back(), 3.0);
    const auto* four = row_at(sigmas.back(), 4.0);
    const double four_over_three = three && four ? number((*four)[c_time]) / number((*three)[c_time]) : 0.0;
    study.findings.push_back(format("A radius of %.1f sigma is the smallest measured that keeps every pixel within "
                                    "half an 8-bit level of the untruncated Gaussian for every sigma; %.1f sigma is "
                                    "off by up to %.2f levels.",
        enough, below, worst_below * 255.0));
    for (const auto& row : t.rows)
        if (std::get<std::string>(row[c_kind]) == "sheet")
            study.findings.push_back(format("The sheet's sigma %g with %gx%g (%.1f sigma) is off by up to %.3g "
                                            "(%.1f 8-bit levels); separable %.2f ms.",
                number(row[c_sigma]), number(row[c_size]), number(row[c_size]), number(row[c_r]), number(row[c_max]),
                number(row[c_max]) * 255.0, number(row[c_time])));
    study.findings.push_back(format("The automatic size 2 ceil(3 sigma) + 1 is off by up to %.2g (%.2f levels); "
                                    "4 sigma takes %.2fx its time at sigma %g.",
        worst_automatic, worst_automatic * 255.0, four_over_three, double(sigmas.back())));
    if (enough > 0.0 && enough <= 3.0)
        study.recommendation = format(
            "Kernel size: 2 ceil(3 sigma) + 1, the automatic size. It stays below half an 8-bit level (%.2f levels at "
            "most) where %.1f sigma does not (%.1f levels), and 4 sigma would cost %.2fx the time for errors no 8-bit "
            "image shows. The sheet's small kernels are a different, narrower blur than their sigma says.",
            worst_automatic * 255.0, below, worst_below * 255.0, four_over_three);
    else if (enough > 0.0)
        study.recommendation = format(
            "Kernel size: a radius of %.1f sigma, 2 ceil(%.1f sigma) + 1 taps, for images saved with 8 bits: the "
            "automatic 3 sigma is off by up to %.2f levels here, enough to change a saved pixel by one level; where "
            "that does not matter, 3 sigma will do (4 sigma took %.2fx its time).",
            enough, enough, worst_automatic * 255.0, four_over_three);
    else
        study.recommendation = format("Kernel size: wider than %.1f sigma; every radius measured is off by more than "
                                      "half an 8-bit level (3 sigma: %.2f levels).",
            multiples.back(), worst_automatic * 255.0);
    return study;
}

Study methods_study(const Image& crop, const TradeoffOptions& options)
{
    Study study;
    study.task = "Gauss";
    Table& t = study.table;
    t.name = "gauss_methods";
    t.title = "2D (Image::filter) against separable (Image::filter_separable): time and difference ("
        + std::to_string(crop.width()) + "x" + std::to_string(crop.height()) + " crop, sigma (k - 1) / 6, clamp)";
    t.columns = { "kernel_size", "sigma" };
    for (const std::string& c : ms_columns("filter2d_ms"))
        t.columns.push_back(c);
    for (const std::string& c : ms_columns("separable_ms"))
        t.columns.push_back(c);
    t.columns.insert(t.columns.end(), { "speedup", "max_difference" });
    const std::vector<int> sizes
        = options.quick ? std::vector<int> { 3, 9, 25 } : std::vector<int> { 3, 5, 9, 15, 25, 35, 49 };
    for (int size : sizes) {
        const GaussSetting setting { float(size - 1) / 6.0f, size };
        std::vector<Cell> row = { double(size), double(setting.sigma) };
        const Timing two_d
            = time_runs(repeats(options), [&] { gauss_filter(crop, setting, Image::CLAMP, GaussMethod::Filter2D); });
        const Timing separable
            = time_runs(repeats(options), [&] { gauss_filter(crop, setting, Image::CLAMP, GaussMethod::Separable); });
        add_ms(row, two_d);
        add_ms(row, separable);
        const Error d = error_between(gauss_filter(crop, setting, Image::CLAMP, GaussMethod::Filter2D),
            gauss_filter(crop, setting, Image::CLAMP, GaussMethod::Separable));
        row.insert(row.end(), { two_d.median / separable.median, d.max });
        t.add(std::move(row));
    }
    const auto& last = t.rows.back();
    const auto& first = t.rows.front();
    const size_t c_speed = t.column("speedup"), c_diff = t.column("max_difference"), c_size = t.column("kernel_size");
    double largest_difference = 0.0;
    for (const auto& row : t.rows)
        largest_difference = std::max(largest_difference, number(row[c_diff]));
    study.findings.push_back(format("Separable is %.2fx as fast as 2D at %gx%g and %.1fx at %gx%g (2k against k^2 "
                                    "multiply-adds per pixel); the two differ by at most %.2g.",
        number(first[c_speed]), number(first[c_size]), number(first[c_size]), number(last[c_speed]),
        number(last[c_size]), number(last[c_size]), largest_difference));
    study.recommendation = format("2D or separable: separable, %s (%.1fx faster at %gx%g); the results agree to "
                                  "%.1g, far below an 8-bit level (%.2g).",
        number(first[c_speed]) >= 1.0 ? "for every size measured" : "for every size but the smallest, where they tie",
        number(last[c_speed]), number(last[c_size]), number(last[c_size]), largest_difference, 1.0 / 255.0);
    return study;
}

Study accumulation_study(const Image& crop, const TradeoffOptions& options)
{
    Study study;
    study.task = "Gauss";
    Table& t = study.table;
    t.name = "gauss_accumulation";
    t.title = "Float against double sums: the error to a float64 reference with the same kernel ("
        + std::to_string(crop.width()) + "x" + std::to_string(crop.height()) + " crop of astronaut.png, clamp)";
    t.columns = { "setting", "method", "sums", "max_error", "rms_error" };
    for (const std::string& c : ms_columns("time_ms"))
        t.columns.push_back(c);
    std::vector<GaussSetting> settings = { { 2.0f, 13 } };
    for (const GaussSetting& s : sheet_gauss_settings())
        settings.push_back(s);
    for (const GaussSetting& s : settings) {
        const std::vector<glm::dvec4> reference
            = oracles::filter_separable(crop, oracles::gaussian_kernel<double>(s.kernel_size, s.sigma), Image::CLAMP);
        const std::vector<float> k1 = Image::create_gaussian_kernel_1d(s.kernel_size, s.sigma);
        const std::vector<float> k2 = Image::create_gaussian_kernel_2d(s.kernel_size, s.sigma);
        for (GaussMethod method : gauss_methods)
            for (const char* sums : { "float", "double" }) {
                const bool two_d = method == GaussMethod::Filter2D, in_double = sums[0] == 'd';
                auto run = [&] {
                    if (!in_double)
                        return gauss_filter(crop, s, Image::CLAMP, method);
                    return two_d ? filter_2d_double_sums(crop, k2, s.kernel_size, Image::CLAMP)
                                 : filter_separable_double_sums(crop, k1, Image::CLAMP);
                };
                const Error e = error_to(run(), reference);
                std::vector<Cell> row = { setting_id(s), method_label(method), std::string(sums), e.max, e.rms };
                add_ms(row, time_runs(repeats(options), run));
                t.add(std::move(row));
            }
    }
    const size_t c_sums = t.column("sums"), c_max = t.column("max_error"), c_time = t.column("time_ms"),
                 c_method = t.column("method");
    double float_max = 0.0, double_max = 0.0, float_time = 0.0, double_time = 0.0;
    double sep_float_time = 0.0, sep_double_time = 0.0;
    for (const auto& row : t.rows) {
        const bool in_float = std::get<std::string>(row[c_sums]) == "float";
        const bool separable = std::get<std::string>(row[c_method]) == "separable";
        (in_float ? float_max : double_max) = std::max(in_float ? float_max : double_max, number(row[c_max]));
        (in_float ? float_time : double_time) += number(row[c_time]);
        if (separable)
            (in_float ? sep_float_time : sep_double_time) += number(row[c_time]);
    }
    study.findings.push_back(format("Float sums are off the float64 reference by at most %.2g, double sums by %.2g "
                                    "(the final rounding to float): %.0f times less, both far below an 8-bit "
                                    "level.",
        float_max, double_max, double_max > 0.0 ? float_max / double_max : 0.0));
    study.findings.push_back(format("Double sums take %.2fx the time of float sums over all settings (separable "
                                    "alone %.2fx).",
        double_time / float_time, sep_double_time / sep_float_time));
    study.recommendation = format("Float or double sums: float. Its error (%.1g) is %.0f times below half an 8-bit "
                                  "level; double sums only pay off when the result is processed further in float "
                                  "(e.g. differences of two blurs).",
        float_max, half_level / float_max);
    return study;
}

} // namespace

std::vector<Study> gauss_tradeoffs(const TradeoffOptions& options, Report& report)
{
    const auto start = std::chrono::steady_clock::now();
    const Image image = Image::load(cglib::asset_path("astronaut.png"));
    const Image crop = centre_crop(image, options.quick ? 128 : 256);
    std::vector<Study> studies;
    studies.push_back(kernel_size_study(crop, options));
    studies.push_back(methods_study(crop, options));
    // The 2D filter with 49x49 taps is the slow point of the float/double study: a smaller crop.
    studies.push_back(accumulation_study(centre_crop(image, options.quick ? 64 : 160), options));
    report.line(format("  Gauss: %zu tables in %.1f s", studies.size(), seconds_since(start)));
    return studies;
}

} // namespace cglib::jobs
