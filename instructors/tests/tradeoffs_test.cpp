// cg --tradeoffs --quick: the report, its CSVs and plots, and the CSVs' numbers against the
// statistics the other tests assert, computed here directly: the SAH cost of the hall's
// trees (cglib::bvh_statistics), the DFT's error (a naive double sum), a Gauss error (a
// double convolution), the extremes (their measurement). So the report cannot drift from
// the code. The run is made once by the ctest fixture Tradeoffs.QuickRun (or here, when
// the folder is missing).
#include "test_support.h"

#include <cglib/core/asset_paths.h>
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/jobs/bvh_job.h>
#include <cglib/rt/bvh_statistics.h>
#include <cglib/studies/extremes.h>
#include <cglib/studies/tradeoffs_job.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace jobs = cglib::jobs;
constexpr double pi = 3.14159265358979323846;

// The folder of the quick run (CGLIB_TRADEOFFS_DIR/tradeoffs), made now if missing.
fs::path quick_run()
{
    const fs::path dir = fs::path(CGLIB_TRADEOFFS_DIR) / "tradeoffs";
    if (!fs::exists(dir / "report.md")) {
        const auto result
            = cglib_test::run_cg("--tradeoffs --quick --output-dir '" + std::string(CGLIB_TRADEOFFS_DIR) + "'");
        EXPECT_EQ(result.exit_code, 0) << result.output;
    }
    return dir;
}

std::string text_of(const fs::path& path)
{
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

// A CSV file as rows of named fields (the writer quotes fields that hold a comma).
struct Csv {
    std::vector<std::map<std::string, std::string>> rows;
    double number(size_t row, const std::string& column) const { return std::stod(rows.at(row).at(column)); }
};

std::vector<std::string> fields(const std::string& line)
{
    std::vector<std::string> out(1);
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
            out.back() += line[++i];
        else if (c == '"')
            quoted = !quoted;
        else if (c == ',' && !quoted)
            out.emplace_back();
        else
            out.back() += c;
    }
    return out;
}

Csv read_csv(const fs::path& path)
{
    std::ifstream file(path);
    std::string line;
    Csv csv;
    if (!std::getline(file, line)) {
        ADD_FAILURE() << path << " is missing or empty";
        return csv;
    }
    const std::vector<std::string> header = fields(line);
    while (std::getline(file, line)) {
        const std::vector<std::string> cells = fields(line);
        EXPECT_EQ(cells.size(), header.size()) << path << ": " << line;
        std::map<std::string, std::string> row;
        for (size_t i = 0; i < header.size() && i < cells.size(); ++i)
            row[header[i]] = cells[i];
        csv.rows.push_back(row);
    }
    return csv;
}

const char* const studies[] = { "gauss_kernel_size", "gauss_methods", "gauss_accumulation", "fourier", "bvh_builders",
    "bvh_intersectors", "threads", "extremes" };

std::shared_ptr<const TriangleSoup> hall()
{
    static const auto soup
        = std::make_shared<const TriangleSoup>(jobs::load_bvh_scene(cglib::asset_path("scenes/hall.glb")).soup);
    return soup;
}

} // namespace

TEST(TradeoffsReport, NamesTheMachineDateThreadsAndBuildType)
{
    const std::string report = text_of(quick_run() / "report.md");
    EXPECT_NE(report.find("| machine | "), std::string::npos) << report.substr(0, 800);
    EXPECT_NE(report.find("hardware threads"), std::string::npos) << report.substr(0, 800);
    EXPECT_NE(report.find("| date | 20"), std::string::npos) << report.substr(0, 800);
    EXPECT_NE(report.find("| threads | "), std::string::npos) << report.substr(0, 800);
    EXPECT_NE(report.find(std::string("| build | ") + CGLIB_TEST_BUILD_TYPE), std::string::npos)
        << report.substr(0, 800);
    EXPECT_NE(report.find("quick"), std::string::npos) << report.substr(0, 800);
}

TEST(TradeoffsReport, HasEveryStudysCsvAndPlotOrSaysWhyThePlotsAreMissing)
{
    const fs::path dir = quick_run();
    const std::string report = text_of(dir / "report.md");
    const bool plotted = report.find("| plots | made by ") != std::string::npos;
    EXPECT_TRUE(plotted || report.find("| plots | **missing**: ") != std::string::npos) << report.substr(0, 800);
    for (const char* study : studies) {
        EXPECT_TRUE(fs::is_regular_file(dir / (std::string(study) + ".csv"))) << study;
        EXPECT_NE(report.find(std::string("(") + study + ".csv)"), std::string::npos) << study;
        if (plotted) {
            EXPECT_GT(fs::file_size(dir / (std::string(study) + ".png")), 10000u) << study;
            EXPECT_NE(report.find(std::string("(") + study + ".png)"), std::string::npos) << study;
        }
    }
}

TEST(TradeoffsReport, ClosingNoteRecommendsASettingForEveryJob)
{
    const std::string report = text_of(quick_run() / "report.md");
    const size_t note = report.find("## Closing note");
    ASSERT_NE(note, std::string::npos);
    for (const char* job : { "Kernel size:", "2D or separable:", "Float or double sums:", "Fourier:", "Builder:",
             "Intersector:", "Threads:" })
        EXPECT_NE(report.find(job, note), std::string::npos) << job << " has no recommendation";
}

TEST(TradeoffsCsv, SahCostAndMemoryOfEveryBuilderRowEqualBvhStatistics)
{
    const Csv csv = read_csv(quick_run() / "bvh_builders.csv");
    ASSERT_FALSE(csv.rows.empty());
    for (size_t i = 0; i < csv.rows.size(); ++i) {
        jobs::BvhConfig config;
        config.builder = csv.rows[i].at("builder");
        config.max_triangles_in_leaf = int(csv.number(i, "leaf_size"));
        const cglib::BvhStatistics s = cglib::bvh_statistics(*jobs::build_bvh(hall(), config));
        const std::string row = csv.rows[i].at("builder") + ", leaf size " + csv.rows[i].at("leaf_size");
        EXPECT_NEAR(csv.number(i, "sah_cost"), s.sah_cost, 1e-7 * s.sah_cost) << row;
        EXPECT_NEAR(csv.number(i, "bytes_per_triangle"), s.bytes_per_triangle, 1e-7 * s.bytes_per_triangle) << row;
        EXPECT_EQ(csv.number(i, "nodes"), s.nodes) << row;
        EXPECT_EQ(csv.number(i, "depth"), s.depth) << row;
    }
}

TEST(TradeoffsCsv, DftErrorsEqualADirectComputation)
{
    const Csv csv = read_csv(quick_run() / "fourier.csv");
    int checked = 0;
    for (size_t i = 0; i < csv.rows.size(); ++i) {
        const std::string method = csv.rows[i].at("method");
        const int w = int(csv.number(i, "width")), h = int(csv.number(i, "height"));
        if (method == "fft" || double(w) * h > 2000 || (w > 1 && h > 1 && w > 16))
            continue; // the naive sum is O(M^2 N^2): 16x16 and the lines
        const ComplexImage spectrum = jobs::fourier_study_signal(w, h);
        const ComplexImage result = DiscreteFourier2D::transform(spectrum, DiscreteFourier2D::INVERSE,
            method == "dft float" ? DiscreteFourier2D::FLOAT : DiscreteFourier2D::DOUBLE);
        // Equation (2) summed term by term in double: row k of M = h, column l of N = w.
        double difference = 0.0, norm = 0.0;
        for (int k = 0; k < h; ++k)
            for (int l = 0; l < w; ++l) {
                std::complex<double> sum = 0.0;
                for (int m = 0; m < h; ++m)
                    for (int n = 0; n < w; ++n) {
                        const long long phase_num = (long long)k * m * w + (long long)l * n * h; // over M N
                        const double phase = 2.0 * pi * double(phase_num % ((long long)w * h)) / (double(w) * h);
                        sum += std::complex<double>(spectrum.values[size_t(m) * w + n]) * std::polar(1.0, phase);
                    }
                sum *= ((k + l) % 2 ? -1.0 : 1.0) / std::sqrt(double(w) * h); // e^{-i pi (k + l)}
                difference += std::norm(std::complex<double>(result.values[size_t(k) * w + l]) - sum);
                norm += std::norm(sum);
            }
        const double error = std::sqrt(difference / norm);
        EXPECT_NEAR(csv.number(i, "relative_l2_error"), error, 1e-4 * error) << w << "x" << h << ", " << method;
        ++checked;
    }
    EXPECT_GE(checked, 4) << "the quick run has 16x16, 1x1999 and 1999x1 for both sums";
}

TEST(TradeoffsCsv, GaussKernelErrorOfTheSheetsFirstSettingEqualsADirectComputation)
{
    const Csv csv = read_csv(quick_run() / "gauss_kernel_size.csv");
    size_t row = csv.rows.size();
    for (size_t i = 0; i < csv.rows.size(); ++i)
        if (csv.rows[i].at("setting") == "sheet" && csv.number(i, "sigma") == 5.0)
            row = i;
    ASSERT_LT(row, csv.rows.size()) << "no row for the sheet's sigma 5";
    // The middle 128 x 128 pixels of the astronaut, filtered by the students' separable
    // filter (9 taps) and by the Gaussian 8 sigma wide in double, clamped at the border.
    const Image image = Image::load(cglib::asset_path("astronaut.png"));
    const int size = 128, x0 = (image.width() - size) / 2, y0 = (image.height() - size) / 2;
    Image crop(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            crop.pixel(x, y) = image.pixel(x0 + x, y0 + y);
    const Image filtered = crop.filter_separable(Image::create_gaussian_kernel_1d(9, 5.0f), Image::CLAMP);
    const int r = 40; // 8 sigma
    std::vector<double> g(2 * r + 1);
    double sum = 0.0;
    for (int i = -r; i <= r; ++i)
        sum += g[size_t(i + r)] = std::exp(-i * i / 50.0);
    // Rows, then columns, the border clamped.
    std::vector<glm::dvec4> rows(size_t(size) * size, glm::dvec4(0.0));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int i = -r; i <= r; ++i)
                rows[size_t(y) * size + x]
                    += g[size_t(i + r)] / sum * glm::dvec4(crop.pixel(std::clamp(x + i, 0, size - 1), y));
    double largest = 0.0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::dvec4 exact(0.0);
            for (int j = -r; j <= r; ++j)
                exact += g[size_t(j + r)] / sum * rows[size_t(std::clamp(y + j, 0, size - 1)) * size + x];
            for (int c = 0; c < 4; ++c)
                largest = std::max(largest, std::abs(double(filtered.pixel(x, y)[c]) - exact[c]));
        }
    EXPECT_NEAR(csv.number(row, "max_error"), largest, 1e-6 * largest);
}

TEST(TradeoffsCsv, ExtremesHoldAndEqualTheirMeasurement)
{
    const Csv csv = read_csv(quick_run() / "extremes.csv");
    ASSERT_EQ(csv.rows.size(), jobs::extremes().size());
    for (size_t i = 0; i < csv.rows.size(); ++i) {
        if (csv.rows[i].at("test") != "(reported only)") {
            EXPECT_EQ(csv.rows[i].at("holds"), "yes") << csv.rows[i].at("test") << ": " << csv.rows[i].at("detail");
        }
    }
    for (const char* name : { "GaussExtremes.TwoDimensionalWeightsSumToOneWithinFloatRounding",
             "BvhExtremes.AllCentresEqualHitsEqualBruteForce" }) {
        size_t row = csv.rows.size();
        for (size_t i = 0; i < csv.rows.size(); ++i)
            if (csv.rows[i].at("test") == name)
                row = i;
        ASSERT_LT(row, csv.rows.size()) << name;
        const double measured = jobs::measure_extreme(name).error;
        EXPECT_NEAR(csv.number(row, "error"), measured, 1e-8 * measured) << name;
    }
}

TEST(TradeoffsCli, QuickNeedsTradeoffs)
{
    const auto result = cglib_test::run_cg("--quick");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("--tradeoffs"), std::string::npos) << result.output;
}
