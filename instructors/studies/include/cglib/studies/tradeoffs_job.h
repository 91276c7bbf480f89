/// \file
/// `cg --tradeoffs`: the speed/accuracy trade of every choice the sheet's tasks offer,
/// measured and written as tables (CSV), plots (PNG) and a report (report.md).
///
/// Studies (one table each, grouped by task):
///  - Gauss: kernel size against the error to the untruncated Gaussian and the time; 2D
///    against separable; float against double sums; the error to a float64 reference.
///  - Fourier: the sheet's DFT with float and double sums (and the framework's FFT)
///    against size: time and relative L2 error.
///  - BVH: the sheet's median split and the SAH builder with leaf sizes 1 to 16 (build
///    time, Mrays/s, SAH cost, memory); Moller-Trumbore against watertight (time, rays
///    through shared edges that miss, error of t).
///  - Threads: the renderer's speed-up for 1 to N threads.
///  - Extremes: the named tests of numerical stability (extremes.h), each with its error.
///
/// Every time is the median of repeated runs, with the smallest and largest beside it.
/// The studies compare the sheet's functions with the SAH builder, iterative traversal and
/// FFT of instructors/methods; cg gets --tradeoffs from the registry (instructors/register.cpp).
#pragma once

#include <cglib/core/complex_image.h>
#include <cglib/jobs/batch.h>

#include <complex>
#include <cstddef>
#include <string>
#include <variant>
#include <vector>

namespace cglib::jobs {

/// What `cg --tradeoffs` is told.
struct TradeoffOptions {
    /// Fewer sizes and repetitions: the whole run in well under a minute on 2 cores (for CI).
    bool quick = false;
};

/// One cell of a table: a number, or a word such as a method's name.
using Cell = std::variant<double, std::string>;

/// A study's measurements: named columns, one row per point.
struct Table {
    std::string name; ///< file stem: `name`.csv and `name`.png
    std::string title; ///< what the table shows, one line
    std::vector<std::string> columns;
    std::vector<std::vector<Cell>> rows;

    /// Adds a row (as many cells as columns; throws `std::logic_error` otherwise).
    void add(std::vector<Cell> row);
    /// The index of `column`; throws `std::out_of_range` naming it if the table has none.
    std::size_t column(const std::string& column) const;
};

/// A study: its table, what the report says about it, and the setting it recommends.
struct Study {
    std::string task; ///< the section of the report: "Gauss", "Fourier", "BVH", "Threads", "Extremes"
    Table table;
    std::vector<std::string> findings; ///< the main numbers, one sentence each
    std::string recommendation; ///< the setting to use and why, from the numbers
};

/// Everything a run measured, and where.
struct TradeoffResults {
    std::string machine; ///< processor, hardware threads, operating system
    std::string date; ///< UTC, ISO 8601
    int threads = 0; ///< the worker threads of the parallel parts
    std::string build; ///< build type, compiler, sanitizers, edition
    double load_before = -1.0, load_after = -1.0; ///< the system's load average (negative: unknown)
    bool quick = false;
    double seconds = 0.0; ///< the whole run's wall-clock time
    std::vector<Study> studies;
};

/// Runs every study (reporting each as it ends).
TradeoffResults run_tradeoffs(const TradeoffOptions& options, Report& report);

/// The studies one by one (`run_tradeoffs` calls these in this order); `bvh_tradeoffs`
/// makes the thread study too, on the trees it has built.
std::vector<Study> gauss_tradeoffs(const TradeoffOptions& options, Report& report);
std::vector<Study> fourier_tradeoffs(const TradeoffOptions& options, Report& report);
std::vector<Study> bvh_tradeoffs(const TradeoffOptions& options, Report& report);
std::vector<Study> extreme_tradeoffs(const TradeoffOptions& options, Report& report);

/// Writes `folder`/tradeoffs/: report.md, one CSV per study and, if a Python 3 with
/// matplotlib is found (instructors/tools/plot_tradeoffs.py beside the assets folder draws them), one
/// PNG per study; otherwise the report says why the plots are missing. Throws
/// `std::runtime_error` naming the file that cannot be written.
void write_tradeoffs(const std::string& folder, const TradeoffResults& results, Report& report);

/// `cg --tradeoffs`: runs the studies and writes them into `folder`/tradeoffs/. Ctrl-C
/// (interrupt.h) stops it after the timed run in progress, and nothing is written.
void run_tradeoffs_job(const TradeoffOptions& options, const std::string& folder, Report& report);

/// A table as CSV: a header line of the column names, then one line per row; numbers with
/// 9 significant digits (a float's value exactly), "inf" and "nan" as such, words quoted
/// when they hold a comma or a quote.
std::string to_csv(const Table& table);

// ---- The inputs the studies measure, for the tests that recompute a number ------------------

/// The Fourier study's input of a size: real and imaginary parts uniform in [-1, 1], the
/// same for every run (seeded by the size).
ComplexImage fourier_study_signal(int width, int height);
/// sqrt(sum |a - b|^2 / sum |b|^2) in double (0 if both are zero, infinity if only `b` is).
/// Throws `std::invalid_argument` if the sizes differ.
double relative_l2_error(const ComplexImage& a, const std::vector<std::complex<double>>& b);

} // namespace cglib::jobs
