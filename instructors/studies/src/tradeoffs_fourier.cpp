// The Fourier study of cg --tradeoffs (see jobs/tradeoffs_job.h): the sheet's separable
// DFT with float and with double sums, and the framework's FFT, against size: time and
// relative L2 error to a long double reference.
#include <cglib/studies/tradeoffs_job.h>

#include "fourier_reference.h"
#include "tradeoffs_support.h"

#include <cmath>
#include <complex>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace cglib::jobs {

ComplexImage fourier_study_signal(int width, int height)
{
    std::mt19937 random(static_cast<std::uint32_t>(width) * 65537u + static_cast<std::uint32_t>(height));
    std::uniform_real_distribution<float> value(-1.0f, 1.0f);
    ComplexImage signal(width, height);
    for (std::complex<float>& z : signal.values) {
        const float re = value(random); // one draw a statement: a fixed order on every compiler
        const float im = value(random);
        z = { re, im };
    }
    return signal;
}

double relative_l2_error(const ComplexImage& a, const std::vector<std::complex<double>>& b)
{
    if (a.values.size() != b.size())
        throw std::invalid_argument(
            "relative_l2_error: " + std::to_string(a.values.size()) + " values against " + std::to_string(b.size()));
    double difference = 0.0, norm = 0.0;
    for (size_t i = 0; i < b.size(); ++i) {
        difference += std::norm(std::complex<double>(a.values[i]) - b[i]);
        norm += std::norm(b[i]);
    }
    if (norm == 0.0)
        return difference == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    return std::sqrt(difference / norm);
}

std::vector<Study> fourier_tradeoffs(const TradeoffOptions& options, Report& report)
{
    using namespace tradeoffs;
    const auto start = std::chrono::steady_clock::now();
    const OneThread one_thread; // the sheet's DFT runs on one thread; the FFT is held to that
    Study study;
    study.task = "Fourier";
    Table& t = study.table;
    t.name = "fourier";
    t.title = "Inverse transform (2): time and relative L2 error to a long double reference, against size (random "
              "complex input in [-1, 1], one thread)";
    t.columns = { "width", "height", "values", "method", "relative_l2_error" };
    for (const std::string& c : ms_columns("time_ms"))
        t.columns.push_back(c);

    const std::vector<int> squares = options.quick ? std::vector<int> { 16, 31, 64, 127 }
                                                   : std::vector<int> { 8, 16, 31, 32, 61, 64, 127, 128, 251, 256 };
    std::vector<std::pair<int, int>> sizes;
    for (int n : squares)
        sizes.push_back({ n, n });
    // A quick run takes the prime 1999 for 7919: its DFT of 1 x 7919 alone takes seconds.
    for (const auto& line : options.quick
            ? std::vector<std::pair<int, int>> { { 1, 1999 }, { 1999, 1 } }
            : std::vector<std::pair<int, int>> { { 1, 4096 }, { 1, 7919 }, { 7919, 1 }, { 1, 8192 } })
        sizes.push_back(line);
    for (const auto& [w, h] : sizes) {
        const ComplexImage signal = fourier_study_signal(w, h);
        const std::vector<std::complex<double>> reference = reference_inverse(signal);
        for (const Method& method : fourier_methods()) {
            const double error = relative_l2_error(method.inverse(signal), reference);
            std::vector<Cell> row = { double(w), double(h), double(w) * h, std::string(method.name), error };
            add_ms(row, time_runs(repeats(options), [&] { method.inverse(signal); }));
            t.add(std::move(row));
        }
    }

    // Findings at the largest square and the longest line.
    const size_t c_w = t.column("width"), c_h = t.column("height"), c_method = t.column("method"),
                 c_error = t.column("relative_l2_error"), c_time = t.column("time_ms");
    auto find = [&](int w, int h, const std::string& method) -> const std::vector<Cell>* {
        for (const auto& row : t.rows)
            if (number(row[c_w]) == w && number(row[c_h]) == h && std::get<std::string>(row[c_method]) == method)
                return &row;
        return nullptr;
    };
    const int square = squares.back();
    const int line = options.quick ? 1999 : 7919;
    for (const auto& [w, h] : { std::pair<int, int> { square, square }, std::pair<int, int> { 1, line } }) {
        const auto* f = find(w, h, "dft float");
        const auto* d = find(w, h, "dft double");
        std::string text = format("%dx%d: DFT with float sums %.2g relative error in %.1f ms, with double sums %.2g in "
                                  "%.1f ms",
            w, h, number((*f)[c_error]), number((*f)[c_time]), number((*d)[c_error]), number((*d)[c_time]));
        if (const auto* q = find(w, h, "fft"))
            text += format(", FFT %.2g in %.2f ms (%.0fx faster than the DFT with double sums)", number((*q)[c_error]),
                number((*q)[c_time]), number((*d)[c_time]) / number((*q)[c_time]));
        study.findings.push_back(text + ".");
    }
    const auto* f = find(1, line, "dft float");
    const auto* d = find(1, line, "dft double");
    study.findings.push_back(format("Float sums lose digits with the length of the sums: at 1x%d their error is %.0f "
                                    "times that of double sums, whose error is the final rounding to float.",
        line, number((*f)[c_error]) / number((*d)[c_error])));
    const auto* q = find(square, square, "fft");
    const auto* fs = find(square, square, "dft float");
    const auto* ds = find(square, square, "dft double");
    if (q)
        study.recommendation = format(
            "Fourier: the FFT, %.0fx faster than the DFT at %dx%d. Its error (%.2g) is that of float arithmetic: %.1fx "
            "the DFT's with float sums and %.0fx the DFT's with double sums, which only the final rounding limits. "
            "Where the last digits matter (a reference, a check of the FFT), the DFT with double sums.",
            number((*ds)[c_time]) / number((*q)[c_time]), square, square, number((*q)[c_error]),
            number((*q)[c_error]) / number((*fs)[c_error]), number((*q)[c_error]) / number((*ds)[c_error]));
    else
        study.recommendation = format("Fourier: double sums. They cost %.2fx the time of float sums at 1x%d and "
                                      "keep the error at float rounding, %.0f times below float sums'.",
            number((*d)[c_time]) / number((*f)[c_time]), line, number((*f)[c_error]) / number((*d)[c_error]));
    report.line(format("  Fourier: %zu points in %.1f s", t.rows.size(), seconds_since(start)));
    return { study };
}

} // namespace cglib::jobs
