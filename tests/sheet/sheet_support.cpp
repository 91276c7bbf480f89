#include "sheet_support.h"

#include <cglib/rt/triangle_intersection.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace sheet {

// =========================================================================================
// Float error bounds
// =========================================================================================

double gamma_float(long long n)
{
    return double(n) * float_u / (1.0 - double(n) * float_u);
}

double gamma_double(long long n)
{
    return double(n) * double_u / (1.0 - double(n) * double_u);
}

namespace {

// The relative error bound of exp(-a) computed in float (see kernel_bounds).
double exp_term_bound(double a)
{
    if (a == 0.0)
        return 3.0 * float_u / (1.0 - 3.0 * float_u);
    if (!std::isfinite(a))
        return std::numeric_limits<double>::infinity();
    return (1.0 + 3.0 * float_u) * std::exp(a * gamma_float(5)) - 1.0;
}

// Per-weight bounds of a kernel normalised by the sum of its n terms, given the exponents
// a and the weights that weight the terms' errors in the sum.
std::vector<double> normalised_bounds(const std::vector<double>& exponents, const std::vector<double>& weights)
{
    double weighted = 0.0;
    for (size_t k = 0; k < weights.size(); ++k)
        if (weights[k] > 0.0)
            weighted += weights[k] * exp_term_bound(exponents[k]);
    const double sum_error = (1.0 + weighted) * (1.0 + gamma_float(static_cast<long long>(weights.size()))) - 1.0;
    std::vector<double> bounds(weights.size());
    for (size_t k = 0; k < weights.size(); ++k)
        bounds[k] = (1.0 + exp_term_bound(exponents[k])) * (1.0 + float_u) * (1.0 + float_u) / (1.0 - sum_error) - 1.0;
    return bounds;
}

// x^2 / (2 sigma^2) in double for tap offset x; for sigma 0 the impulse's limits.
double exponent_of(int x, float sigma)
{
    if (x == 0)
        return 0.0;
    if (sigma == 0.0f)
        return std::numeric_limits<double>::infinity();
    const double s = sigma;
    return double(x) * double(x) / (2.0 * s * s);
}

} // namespace

KernelBounds kernel_bounds(int size, float sigma, int dimensions, const std::vector<float>& reference)
{
    const int r = size / 2;
    KernelBounds bounds;
    bounds.absolute = 4.0 * double(std::numeric_limits<float>::denorm_min());
    std::vector<double> a1(static_cast<size_t>(size)), w1(static_cast<size_t>(size), 0.0);
    for (int i = 0; i < size; ++i)
        a1[static_cast<size_t>(i)] = exponent_of(i - r, sigma);
    if (dimensions == 1) {
        for (int i = 0; i < size; ++i)
            w1[static_cast<size_t>(i)] = reference[static_cast<size_t>(i)];
        bounds.relative = normalised_bounds(a1, w1);
        return bounds;
    }
    // The 1D weights are the 2D kernel's row sums.
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            w1[static_cast<size_t>(j)] += reference[static_cast<size_t>(j * size + i)];
    const std::vector<double> rel1 = normalised_bounds(a1, w1);
    std::vector<double> a2(static_cast<size_t>(size) * size), w2(reference.begin(), reference.end());
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            a2[static_cast<size_t>(j * size + i)] = a1[static_cast<size_t>(i)] + a1[static_cast<size_t>(j)];
    bounds.relative = normalised_bounds(a2, w2);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const double outer
                = (1.0 + rel1[static_cast<size_t>(i)]) * (1.0 + rel1[static_cast<size_t>(j)]) * (1.0 + float_u) - 1.0;
            double& bound = bounds.relative[static_cast<size_t>(j * size + i)];
            bound = std::max(bound, outer);
        }
    return bounds;
}

double weight_tolerance(double reference, double relative, double absolute)
{
    // |a - b| <= |a - e| + |b - e| <= 2 (rel e + abs), e <= (|b| + abs) / (1 - rel).
    if (reference == 0.0 || !(relative < 1.0))
        return reference == 0.0 ? 2.0 * absolute : std::numeric_limits<double>::infinity();
    return 2.0 * relative * (std::abs(reference) + absolute) / (1.0 - relative) + 2.0 * absolute;
}

double kernel_sum_bound(int size, int dimensions)
{
    const long long n = dimensions == 1 ? size : std::max<long long>(1LL * size * size, 2LL * size + 2);
    return gamma_float(n + 1) + gamma_double(n);
}

double filter_2d_bound(int taps, double weight_l1, double max_pixel)
{
    return gamma_float(1LL * taps * taps) * weight_l1 * max_pixel;
}

double filter_separable_bound(int taps, double weight_l1, double max_pixel)
{
    const double g = gamma_float(taps);
    return (2.0 * g + g * g) * weight_l1 * weight_l1 * max_pixel;
}

namespace {

const double pi = 3.14159265358979323846;

// The per-term bound E of a 1D transform of length n (see dft_bound).
double dft_term_bound(int n, DiscreteFourier2D::Accumulation accumulation)
{
    const bool in_float = accumulation == DiscreteFourier2D::FLOAT;
    const double twiddle = float_u + 8.0 * pi * n * double_u;
    const double product = std::sqrt(2.0) * (in_float ? gamma_float(2) : gamma_double(2));
    const double sum = in_float ? gamma_float(n) : gamma_double(n);
    return (1.0 + twiddle) * (1.0 + product) * (1.0 + sum) - 1.0;
}

double dft_pass_bound(int n, DiscreteFourier2D::Accumulation accumulation)
{
    if (n <= 1)
        return gamma_float(2);
    return std::sqrt(double(n)) * dft_term_bound(n, accumulation) + gamma_float(2);
}

} // namespace

double dft_bound(int width, int height, DiscreteFourier2D::Accumulation accumulation)
{
    return (1.0 + dft_pass_bound(width, accumulation)) * (1.0 + dft_pass_bound(height, accumulation)) - 1.0;
}

double dft_coefficient_bound_1d(int n, DiscreteFourier2D::Accumulation accumulation, double l1_norm, double magnitude)
{
    const double g = gamma_float(2);
    return dft_term_bound(n, accumulation) * l1_norm / std::sqrt(double(n)) * (1.0 + g) + g * magnitude;
}

// =========================================================================================
// Data files
// =========================================================================================

std::string data_dir()
{
    return CGLIB_SHEET_DATA_DIR;
}

std::vector<std::vector<float>> read_rows(const std::string& dir, const std::string& name)
{
    const std::string path = dir + "/" + name;
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(path + ": cannot open the data file");
    std::vector<std::vector<float>> rows;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream words(line);
        std::string word;
        std::vector<float> row;
        while (words >> word) {
            char* end = nullptr;
            const float value = std::strtof(word.c_str(), &end);
            if (end == word.c_str() || *end != '\0')
                throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + word + "' is not a number");
            row.push_back(value);
        }
        rows.push_back(row);
    }
    return rows;
}

std::vector<float> read_values(const std::string& dir, const std::string& name)
{
    std::vector<float> values;
    for (const std::vector<float>& row : read_rows(dir, name))
        values.insert(values.end(), row.begin(), row.end());
    return values;
}

// =========================================================================================
// Task 1: kernels and images
// =========================================================================================

const std::vector<KernelCase>& kernel_cases()
{
    static const std::vector<KernelCase> cases = {
        { 3, 1.0f },
        { 1, 1.0f },
        { 7, 0.0f },
        { 7, 1e-30f },
        { 5, 1e30f },
        { 9, 0.5f },
        { 5, 1.0f },
        { 9, 2.0f },
        { 17, 4.0f },
    };
    return cases;
}

std::string kernel_file(const KernelCase& c, int dimensions)
{
    char sigma[32];
    std::snprintf(sigma, sizeof sigma, "%g", double(c.sigma));
    return "kernels/kernel_" + std::to_string(dimensions) + "d_" + std::to_string(c.size) + "_" + sigma + ".txt";
}

std::vector<float> stored_kernel(const std::string& dir, const KernelCase& c, int dimensions)
{
    const std::vector<float> kernel = read_values(dir, kernel_file(c, dimensions));
    const size_t expected = dimensions == 1 ? size_t(c.size) : size_t(c.size) * size_t(c.size);
    if (kernel.size() != expected)
        throw std::runtime_error(dir + "/" + kernel_file(c, dimensions) + ": " + std::to_string(kernel.size())
            + " weights instead of " + std::to_string(expected));
    return kernel;
}

Image test_image()
{
    Image image(7, 5);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            for (int c = 0; c < 4; ++c)
                image.pixel(x, y)[c] = float((x * 7 + y * 13 + c * 5 + x * y * 3 + x * x) * 37 % 64) / 64.0f;
    return image;
}

namespace {

const KernelCase gauss5 = { 5, 1.0f }, gauss17 = { 17, 4.0f };

} // namespace

std::vector<FilterKernel> filter_kernels_2d(const std::string& dir)
{
    FilterKernel asymmetric3 { "asymmetric3", 3, { 0.01f, 0.02f, 0.03f, 0.04f, 0.05f, 0.06f, 0.07f, 0.08f, 0.64f } };
    FilterKernel asymmetric9 { "asymmetric9", 9, {} };
    for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 9; ++i)
            asymmetric9.weights.push_back(float(1 + i + 9 * j) / 4096.0f);
    return { asymmetric3, asymmetric9, { "gauss5", gauss5.size, stored_kernel(dir, gauss5, 2) },
        { "gauss17", gauss17.size, stored_kernel(dir, gauss17, 2) } };
}

std::vector<FilterKernel> filter_kernels_1d(const std::string& dir)
{
    FilterKernel asymmetric3 { "asymmetric3", 3, { 0.125f, 0.25f, 0.625f } };
    FilterKernel asymmetric9 { "asymmetric9", 9, {} };
    for (int i = 0; i < 9; ++i)
        asymmetric9.weights.push_back(float(1 + i) / 64.0f);
    return { asymmetric3, asymmetric9, { "gauss5", gauss5.size, stored_kernel(dir, gauss5, 1) },
        { "gauss17", gauss17.size, stored_kernel(dir, gauss17, 1) } };
}

const char* wrap_name(Image::WrapMode mode)
{
    return mode == Image::ZERO ? "ZERO" : mode == Image::CLAMP ? "CLAMP" : "REPEAT";
}

std::string filter_file(const std::string& function, const FilterKernel& kernel, Image::WrapMode mode)
{
    return "filter/" + function + "_" + kernel.name + "_" + wrap_name(mode) + ".txt";
}

Image stored_image(const std::string& dir, const std::string& name, int width, int height)
{
    const std::vector<std::vector<float>> rows = read_rows(dir, name);
    if (rows.size() != size_t(height))
        throw std::runtime_error(
            dir + "/" + name + ": " + std::to_string(rows.size()) + " rows instead of " + std::to_string(height));
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        if (rows[size_t(y)].size() != size_t(4 * width))
            throw std::runtime_error(dir + "/" + name + ": row " + std::to_string(y) + " does not hold "
                + std::to_string(width) + " pixels");
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c)
                image.pixel(x, y)[c] = rows[size_t(y)][size_t(4 * x + c)];
    }
    return image;
}

::testing::AssertionResult image_matches(const std::string& what, const Image& actual, int width, int height,
    const PixelValue& expected, const PixelValue& tolerance)
{
    if (actual.width() != width || actual.height() != height)
        return ::testing::AssertionFailure() << what << ": the result is " << actual.width() << "x" << actual.height()
                                             << ", the image " << width << "x" << height;
    double worst = -1.0;
    int wx = 0, wy = 0, wc = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c) {
                const double d = std::abs(double(actual.pixel(x, y)[c]) - expected(x, y, c));
                const double excess = std::isnan(d) ? std::numeric_limits<double>::infinity() : d - tolerance(x, y, c);
                if (excess > 0.0 && excess > worst) {
                    worst = excess;
                    wx = x;
                    wy = y;
                    wc = c;
                }
            }
    if (worst < 0.0)
        return ::testing::AssertionSuccess();
    std::ostringstream out;
    out.precision(9);
    out << what << ": pixel (" << wx << ", " << wy << ") channel "
        << "rgba"[wc] << " is " << actual.pixel(wx, wy)[wc] << ", expected " << expected(wx, wy, wc)
        << " (float rounding allows " << tolerance(wx, wy, wc) << "; the pixel furthest beyond its tolerance)";
    return ::testing::AssertionFailure() << out.str();
}

::testing::AssertionResult image_matches(
    const std::string& what, const Image& actual, const Image& expected, double tolerance)
{
    return image_matches(
        what, actual, expected.width(), expected.height(),
        [&](int x, int y, int c) { return double(expected.pixel(x, y)[c]); }, [=](int, int, int) { return tolerance; });
}

double l1_norm(const std::vector<float>& weights)
{
    double sum = 0.0;
    for (float w : weights)
        sum += std::abs(double(w));
    return sum;
}

double max_abs(const Image& image)
{
    double largest = 0.0;
    for (const glm::vec4& p : image.pixels())
        for (int c = 0; c < 4; ++c)
            largest = std::max(largest, std::abs(double(p[c])));
    return largest;
}

// =========================================================================================
// Bonus: Fourier
// =========================================================================================

const std::vector<DftSize>& dft_sizes()
{
    static const std::vector<DftSize> sizes = { { 1, 5 }, { 5, 1 }, { 3, 2 }, { 7, 4 } };
    return sizes;
}

ComplexImage dft_input(int width, int height)
{
    ComplexImage input(width, height);
    for (int m = 0; m < height; ++m)
        for (int n = 0; n < width; ++n)
            input.at(n, m)
                = { float((3 * m + 5 * n + m * n) % 16 - 7) / 8.0f, float((2 * m + 7 * n) % 11 - 5) / 16.0f };
    return input;
}

std::string dft_file(const DftSize& size, DiscreteFourier2D::Direction direction)
{
    return std::string("dft/") + (direction == DiscreteFourier2D::FORWARD ? "forward_" : "inverse_")
        + std::to_string(size.width) + "x" + std::to_string(size.height) + ".txt";
}

ComplexImage stored_complex(const std::string& dir, const std::string& name, int width, int height)
{
    const std::vector<std::vector<float>> rows = read_rows(dir, name);
    if (rows.size() != size_t(height))
        throw std::runtime_error(
            dir + "/" + name + ": " + std::to_string(rows.size()) + " rows instead of " + std::to_string(height));
    ComplexImage image(width, height);
    for (int y = 0; y < height; ++y) {
        if (rows[size_t(y)].size() != size_t(2 * width))
            throw std::runtime_error(dir + "/" + name + ": row " + std::to_string(y) + " does not hold "
                + std::to_string(width) + " complex numbers");
        for (int x = 0; x < width; ++x)
            image.at(x, y) = { rows[size_t(y)][size_t(2 * x)], rows[size_t(y)][size_t(2 * x + 1)] };
    }
    return image;
}

double l2_norm(const ComplexImage& image)
{
    double sum = 0.0;
    for (const std::complex<float>& z : image.values)
        sum += std::norm(std::complex<double>(z));
    return std::sqrt(sum);
}

::testing::AssertionResult complex_matches(const std::string& what, const ComplexImage& actual, int width, int height,
    const std::function<std::complex<double>(int x, int y)>& expected, double tolerance)
{
    if (actual.width != width || actual.height != height || actual.values.size() != size_t(width) * size_t(height))
        return ::testing::AssertionFailure()
            << what << ": the result is " << actual.width << "x" << actual.height << " with " << actual.values.size()
            << " values, the input " << width << "x" << height;
    double worst = -1.0;
    int wx = 0, wy = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double d = std::abs(std::complex<double>(actual.at(x, y)) - expected(x, y));
            const double excess = std::isnan(d) ? std::numeric_limits<double>::infinity() : d - tolerance;
            if (excess > 0.0 && excess > worst) {
                worst = excess;
                wx = x;
                wy = y;
            }
        }
    if (worst < 0.0)
        return ::testing::AssertionSuccess();
    std::ostringstream out;
    out.precision(9);
    out << what << ": coefficient (" << wx << ", " << wy << ") is " << actual.at(wx, wy) << ", expected "
        << expected(wx, wy) << ", " << std::abs(std::complex<double>(actual.at(wx, wy)) - expected(wx, wy))
        << " apart (float rounding allows " << tolerance << "; the coefficient furthest beyond it)";
    return ::testing::AssertionFailure() << out.str();
}

// =========================================================================================
// Task 2: meshes
// =========================================================================================

namespace {

// A number in [0, 1) from the top 10 bits of one raw std::mt19937 output, exact in float.
float tenth_bits(std::mt19937& rng)
{
    return float(rng() >> 22) / 1024.0f;
}

glm::vec3 draw_unit(std::mt19937& rng)
{
    // One draw a statement: the order is fixed, whatever the compiler.
    const float x = tenth_bits(rng);
    const float y = tenth_bits(rng);
    const float z = tenth_bits(rng);
    return glm::vec3(x, y, z);
}

void add_quad(TriangleSoup& soup, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d)
{
    cglib_test::add_triangle(soup, a, b, c);
    cglib_test::add_triangle(soup, a, c, d);
}

TriangleSoup random800()
{
    std::mt19937 rng(800);
    TriangleSoup soup;
    for (int i = 0; i < 800; ++i) {
        const glm::vec3 centre = draw_unit(rng);
        const float size = std::ldexp(1.0f, -3 - static_cast<int>(rng() % 7)); // 1/8 to 1/512
        glm::vec3 v[3];
        for (glm::vec3& vertex : v)
            vertex = centre + size * (draw_unit(rng) - 0.5f);
        cglib_test::add_triangle(soup, v[0], v[1], v[2]);
    }
    return soup;
}

TriangleSoup box_surface()
{
    const int nx = 12, ny = 8, nz = 6;
    TriangleSoup soup;
    for (int a = 0; a < ny; ++a)
        for (int b = 0; b < nz; ++b)
            for (float x : { 0.0f, float(nx) }) {
                const float y = float(a), z = float(b);
                add_quad(soup, { x, y, z }, { x, y + 1, z }, { x, y + 1, z + 1 }, { x, y, z + 1 });
            }
    for (int a = 0; a < nx; ++a)
        for (int b = 0; b < nz; ++b)
            for (float y : { 0.0f, float(ny) }) {
                const float x = float(a), z = float(b);
                add_quad(soup, { x, y, z }, { x + 1, y, z }, { x + 1, y, z + 1 }, { x, y, z + 1 });
            }
    for (int a = 0; a < nx; ++a)
        for (int b = 0; b < ny; ++b)
            for (float z : { 0.0f, float(nz) }) {
                const float x = float(a), y = float(b);
                add_quad(soup, { x, y, z }, { x + 1, y, z }, { x + 1, y + 1, z }, { x, y + 1, z });
            }
    return soup;
}

TriangleSoup layers()
{
    TriangleSoup soup;
    for (int layer = 0; layer < 4; ++layer)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                const float z = float(layer), fx = float(x), fy = float(y);
                add_quad(soup, { fx, fy, z }, { fx + 1, fy, z }, { fx + 1, fy + 1, z }, { fx, fy + 1, z });
            }
    return soup;
}

TriangleSoup same_centre300()
{
    std::mt19937 rng(300);
    TriangleSoup soup;
    for (int i = 0; i < 300; ++i) {
        // Vertices p, -p and q inside the box of those two: the box centre is exactly 0.
        const glm::vec3 p = 2.0f * draw_unit(rng) - 1.0f;
        const glm::vec3 q = glm::abs(p) * (2.0f * draw_unit(rng) - 1.0f);
        cglib_test::add_triangle(soup, p, -p, q);
    }
    return soup;
}

} // namespace

namespace {

TriangleSoup with_non_finite_vertices(TriangleSoup soup, unsigned seed)
{
    std::mt19937 rng(seed);
    const float bad[] = { std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
        -std::numeric_limits<float>::infinity() };
    for (size_t v = 0; v < soup.vertices.size(); ++v)
        if (rng() % 10 == 0)
            soup.vertices[v][static_cast<int>(rng() % 3)] = bad[rng() % 3];
    return soup;
}

} // namespace

const std::vector<NamedMesh>& build_meshes()
{
    using namespace cglib_test;
    static const std::vector<NamedMesh> all = [] {
        auto shared = [](TriangleSoup soup) { return std::make_shared<const TriangleSoup>(std::move(soup)); };
        std::vector<NamedMesh> m = {
            { "empty", shared(TriangleSoup {}) },
            { "one triangle", shared(random_triangles(1, 1)) },
            { "eight triangles", shared(random_triangles(8, 2)) },
            { "nine triangles", shared(random_triangles(9, 3)) },
            { "random 20000", shared(random_triangles(20000, 4)) },
            { "sphere 64x128", shared(sphere(64, 128)) },
            { "grid 64x64", shared(grid(64)) },
            { "same centre 10000", shared(same_centre(10000, 5)) },
            { "degenerate 5000", shared(degenerate(5000, 6)) },
            { "random 3000 scaled 1e30", shared(transformed(random_triangles(3000, 7), 1e30f, glm::vec3(0.0f))) },
            { "random 3000 scaled 1e-30", shared(transformed(random_triangles(3000, 8), 1e-30f, glm::vec3(0.0f))) },
            { "random 3000 moved by 1e6",
                shared(transformed(random_triangles(3000, 9), 1.0f, glm::vec3(1e6f, -1e6f, 1e6f))) },
            { "random 3000 with NaN and inf", shared(with_non_finite_vertices(random_triangles(3000, 10), 11)) },
        };
        TriangleSoup extreme;
        const float big = std::numeric_limits<float>::max(), tiny = std::numeric_limits<float>::denorm_min();
        for (int i = 0; i < 50; ++i) {
            const float s = float(i + 1) / 50.0f;
            add_triangle(extreme, glm::vec3(-big * s, 0.0f, 0.0f), glm::vec3(big * s, tiny * float(i), 0.0f),
                glm::vec3(0.0f, big, -big));
        }
        m.push_back({ "near FLT_MAX and subnormal", shared(extreme) });
        for (const NamedMesh& mesh : data_meshes())
            m.push_back(mesh);
        return m;
    }();
    return all;
}

const std::vector<NamedMesh>& data_meshes()
{
    static const std::vector<NamedMesh> meshes = [] {
        auto shared = [](TriangleSoup soup) { return std::make_shared<const TriangleSoup>(std::move(soup)); };
        return std::vector<NamedMesh> {
            { "random800", shared(random800()) },
            { "box", shared(box_surface()) },
            { "grid16", shared(cglib_test::grid(16)) },
            { "layers", shared(layers()) },
            { "same_centre300", shared(same_centre300()) },
        };
    }();
    return meshes;
}

std::string tree_nodes_file(const std::string& mesh)
{
    return "bvh/" + mesh + "_nodes.txt";
}

std::string tree_indices_file(const std::string& mesh)
{
    return "bvh/" + mesh + "_indices.txt";
}

StoredTree read_tree(const std::string& dir, const std::string& mesh)
{
    StoredTree tree;
    const std::string nodes_file = tree_nodes_file(mesh);
    for (const std::vector<float>& row : read_rows(dir, nodes_file)) {
        if (row.size() != 10)
            throw std::runtime_error(dir + "/" + nodes_file + ": a node line holds 10 numbers");
        BVH::Node node;
        node.aabb.min = glm::vec3(row[0], row[1], row[2]);
        node.aabb.max = glm::vec3(row[3], row[4], row[5]);
        node.left = int(row[6]);
        node.right = int(row[7]);
        node.triangle_idx = int(row[8]);
        node.num_triangles = int(row[9]);
        tree.nodes.push_back(node);
    }
    for (float index : read_values(dir, tree_indices_file(mesh)))
        tree.triangle_indices.push_back(int(index));
    return tree;
}

BVH::Builder copy_tree(StoredTree tree)
{
    return [tree = std::move(tree)](BVH& bvh) {
        bvh.nodes = tree.nodes;
        bvh.triangle_indices = tree.triangle_indices;
    };
}

std::shared_ptr<const BVH> stored_bvh(const NamedMesh& mesh, cglib::TriangleIntersector intersector)
{
    auto bvh = std::make_shared<const BVH>(mesh.soup, copy_tree(read_tree(data_dir(), mesh.name)), intersector);
    for (size_t n = 0; n < bvh->nodes.size(); ++n) {
        const BVH::Node& node = bvh->nodes[n];
        AABB box;
        for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i)
            box.extend(bvh->triangle_aabb(bvh->triangle_indices[size_t(i)]));
        if (box.min != node.aabb.min || box.max != node.aabb.max)
            throw std::runtime_error(data_dir() + "/" + tree_nodes_file(mesh.name) + ": the box of node "
                + std::to_string(n) + " is not that of its triangles: the data does not belong to " + "the mesh '"
                + mesh.name + "' as sheet_support.cpp makes it");
    }
    return bvh;
}

BuildResult try_build(std::shared_ptr<const TriangleSoup> soup, const BVH::Builder& builder)
{
    BuildResult result;
    try {
        result.bvh = std::make_shared<const BVH>(std::move(soup), builder);
    } catch (const std::exception& error) {
        result.error = error.what();
    }
    return result;
}

// =========================================================================================
// Task 2: invariants
// =========================================================================================

namespace {

using ::testing::AssertionFailure;
using ::testing::AssertionResult;
using ::testing::AssertionSuccess;

bool finite(const glm::vec3& p)
{
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

std::string node_name(size_t n)
{
    return "node " + std::to_string(n);
}

} // namespace

std::vector<int> node_depths(const BVH& bvh)
{
    std::vector<int> depth(bvh.nodes.size(), -1);
    std::vector<int> stack;
    if (!bvh.nodes.empty()) {
        depth[0] = 0;
        stack.push_back(0);
    }
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        const BVH::Node& node = bvh.nodes[size_t(n)];
        if (node.left >= 0 && size_t(node.left) < depth.size() && size_t(node.right) < depth.size()) {
            depth[size_t(node.left)] = depth[size_t(n)] + 1;
            depth[size_t(node.right)] = depth[size_t(n)] + 1;
            stack.push_back(node.left);
            stack.push_back(node.right);
        }
    }
    return depth;
}

float centre_along(const TriangleSoup& soup, int triangle, int axis)
{
    const glm::vec3* v = &soup.vertices[3 * size_t(triangle)];
    if (!finite(v[0]) || !finite(v[1]) || !finite(v[2]))
        return std::numeric_limits<float>::infinity();
    const float lo = std::min({ v[0][axis], v[1][axis], v[2][axis] });
    const float hi = std::max({ v[0][axis], v[1][axis], v[2][axis] });
    return 0.5f * lo + 0.5f * hi;
}

AssertionResult split_where_due(const BVH& bvh, int leaf_limit)
{
    // A tree that was never split passes the structural invariants trivially.
    if (int(bvh.soup().num_triangles()) <= leaf_limit)
        return AssertionSuccess();
    for (const BVH::Node& node : bvh.nodes)
        if (node.left >= 0)
            return AssertionSuccess();
    return AssertionFailure() << bvh.soup().num_triangles()
                              << " triangles, but the root was never split (does build_bvh split at all?)";
}

AssertionResult boxes_are_smallest_padded(const BVH& bvh)
{
    const TriangleSoup& soup = bvh.soup();
    for (size_t n = 0; n < bvh.nodes.size(); ++n) {
        const BVH::Node& node = bvh.nodes[n];
        AABB expected; // the vertices padded by AABB::extend; non-finite triangles add nothing
        for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i) {
            const glm::vec3* v = &soup.vertices[3 * size_t(bvh.triangle_indices[size_t(i)])];
            if (finite(v[0]) && finite(v[1]) && finite(v[2]))
                for (int k = 0; k < 3; ++k)
                    expected.extend(v[k]);
        }
        for (int a = 0; a < 3; ++a)
            if (node.aabb.min[a] != expected.min[a] || node.aabb.max[a] != expected.max[a])
                return AssertionFailure()
                    << node_name(n) << " (" << node.num_triangles << " triangles from " << node.triangle_idx
                    << "): box [" << node.aabb.min[a] << ", " << node.aabb.max[a] << "] on axis "
                    << "XYZ"[a] << ", the padded box of its triangles is [" << expected.min[a] << ", "
                    << expected.max[a] << "]";
    }
    return AssertionSuccess();
}

AssertionResult inner_nodes_hold_their_childrens_triangles(const BVH& bvh)
{
    for (size_t n = 0; n < bvh.nodes.size(); ++n) {
        const BVH::Node& node = bvh.nodes[n];
        if (node.left < 0)
            continue;
        const BVH::Node& left = bvh.nodes[size_t(node.left)];
        const BVH::Node& right = bvh.nodes[size_t(node.right)];
        if (left.triangle_idx != node.triangle_idx)
            return AssertionFailure() << "the left child " << node.left << " of " << node_name(n) << " starts at "
                                      << left.triangle_idx << ", its parent at " << node.triangle_idx;
        if (right.triangle_idx != node.triangle_idx + left.num_triangles)
            return AssertionFailure() << "the right child " << node.right << " of " << node_name(n) << " starts at "
                                      << right.triangle_idx << ", not where the left child ends ("
                                      << node.triangle_idx + left.num_triangles << ")";
        if (left.num_triangles + right.num_triangles != node.num_triangles)
            return AssertionFailure() << "the children of " << node_name(n) << " hold " << left.num_triangles << " + "
                                      << right.num_triangles << " triangles, their parent " << node.num_triangles;
    }
    return AssertionSuccess();
}

AssertionResult root_holds_all_triangles(const BVH& bvh)
{
    const size_t triangles = bvh.soup().num_triangles();
    if (triangles == 0)
        return bvh.nodes.empty() ? AssertionSuccess()
                                 : AssertionFailure() << "no triangles, but " << bvh.nodes.size() << " nodes";
    if (bvh.nodes.empty())
        return AssertionFailure() << "no nodes";
    if (bvh.nodes[0].triangle_idx != 0 || size_t(bvh.nodes[0].num_triangles) != triangles)
        return AssertionFailure() << "the root holds " << bvh.nodes[0].num_triangles << " triangles from "
                                  << bvh.nodes[0].triangle_idx << ", the soup has " << triangles << " from 0";
    return AssertionSuccess();
}

AssertionResult children_both_valid_or_both_minus_one(const BVH& bvh)
{
    const int count = int(bvh.nodes.size());
    std::vector<int> parents(bvh.nodes.size(), 0);
    for (int n = 0; n < count; ++n) {
        const BVH::Node& node = bvh.nodes[size_t(n)];
        if (node.left == -1 && node.right == -1)
            continue;
        if (!(node.left > 0 && node.left < count && node.right > 0 && node.right < count))
            return AssertionFailure() << node_name(size_t(n)) << " has the children " << node.left << " and "
                                      << node.right << " (both -1, or both in 1 to " << count - 1 << ")";
        if (node.left == node.right)
            return AssertionFailure() << node_name(size_t(n)) << " has node " << node.left << " as both children";
        ++parents[size_t(node.left)];
        ++parents[size_t(node.right)];
    }
    for (int n = 1; n < count; ++n)
        if (parents[size_t(n)] != 1)
            return AssertionFailure() << node_name(size_t(n)) << " has " << parents[size_t(n)] << " parents";
    return AssertionSuccess();
}

AssertionResult ranges_are_contiguous_and_leaves_tile_the_indices(const BVH& bvh)
{
    const long long size = static_cast<long long>(bvh.triangle_indices.size());
    for (size_t n = 0; n < bvh.nodes.size(); ++n) {
        const BVH::Node& node = bvh.nodes[n];
        if (node.triangle_idx < 0 || node.num_triangles < 0 || node.triangle_idx + 0LL + node.num_triangles > size)
            return AssertionFailure() << node_name(n) << " holds " << node.num_triangles << " triangles from "
                                      << node.triangle_idx << ", outside triangle_indices (" << size << " entries)";
    }
    // Every position of triangle_indices belongs to exactly one leaf.
    std::vector<int> owners(bvh.triangle_indices.size(), 0);
    for (const BVH::Node& node : bvh.nodes)
        if (node.left < 0)
            for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i)
                ++owners[size_t(i)];
    for (size_t i = 0; i < owners.size(); ++i)
        if (owners[i] != 1)
            return AssertionFailure() << "triangle_indices[" << i << "] is in " << owners[i] << " leaves";
    return AssertionSuccess();
}

AssertionResult leaves_hold_at_most(const BVH& bvh, int leaf_limit)
{
    for (size_t n = 0; n < bvh.nodes.size(); ++n)
        if (bvh.nodes[n].left < 0 && bvh.nodes[n].num_triangles > leaf_limit)
            return AssertionFailure() << "the leaf " << node_name(n) << " holds " << bvh.nodes[n].num_triangles
                                      << " triangles, more than " << leaf_limit;
    return AssertionSuccess();
}

AssertionResult leaves_hold_at_least_one(const BVH& bvh)
{
    for (size_t n = 0; n < bvh.nodes.size(); ++n)
        if (bvh.nodes[n].left < 0 && bvh.nodes[n].num_triangles < 1)
            return AssertionFailure() << "the leaf " << node_name(n) << " holds " << bvh.nodes[n].num_triangles
                                      << " triangles";
    return AssertionSuccess();
}

AssertionResult indices_are_a_permutation(const BVH& bvh)
{
    const size_t count = bvh.soup().num_triangles();
    if (bvh.triangle_indices.size() != count)
        return AssertionFailure() << "triangle_indices holds " << bvh.triangle_indices.size() << " entries, the soup "
                                  << count << " triangles";
    std::vector<char> seen(count, 0);
    for (size_t i = 0; i < count; ++i) {
        const int t = bvh.triangle_indices[i];
        if (t < 0 || size_t(t) >= count)
            return AssertionFailure() << "triangle_indices[" << i << "] = " << t << " is not a triangle number";
        if (seen[size_t(t)])
            return AssertionFailure() << "triangle " << t << " appears twice in triangle_indices (again at " << i
                                      << ")";
        seen[size_t(t)] = 1;
    }
    return AssertionSuccess();
}

AssertionResult split_along_xyz_by_depth(const BVH& bvh)
{
    const std::vector<int> depth = node_depths(bvh);
    for (size_t n = 0; n < bvh.nodes.size(); ++n) {
        const BVH::Node& node = bvh.nodes[n];
        if (node.left < 0)
            continue;
        const int axis = depth[n] % 3;
        const BVH::Node& left = bvh.nodes[size_t(node.left)];
        float left_max = -std::numeric_limits<float>::infinity(), right_min = std::numeric_limits<float>::infinity();
        int left_triangle = -1, right_triangle = -1;
        for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i) {
            const int t = bvh.triangle_indices[size_t(i)];
            const float c = centre_along(bvh.soup(), t, axis);
            if (i < left.triangle_idx + left.num_triangles) {
                if (c >= left_max) {
                    left_max = c;
                    left_triangle = t;
                }
            } else if (c <= right_min) {
                right_min = c;
                right_triangle = t;
            }
        }
        if (!(left_max <= right_min))
            return AssertionFailure() << node_name(n) << " at depth " << depth[n] << " is not split along "
                                      << "XYZ"[axis] << ": triangle " << left_triangle
                                      << " of its left child has the centre " << left_max << ", triangle "
                                      << right_triangle << " of its right child " << right_min;
    }
    return AssertionSuccess();
}

AssertionResult left_child_holds_half(const BVH& bvh)
{
    for (size_t n = 0; n < bvh.nodes.size(); ++n) {
        const BVH::Node& node = bvh.nodes[n];
        if (node.left < 0)
            continue;
        const int l = bvh.nodes[size_t(node.left)].num_triangles;
        const int r = bvh.nodes[size_t(node.right)].num_triangles;
        if (l != node.num_triangles / 2)
            return AssertionFailure() << node_name(n) << " splits its " << node.num_triangles << " triangles into " << l
                                      << " and " << r << ", not " << node.num_triangles / 2 << " and "
                                      << node.num_triangles - node.num_triangles / 2;
    }
    return AssertionSuccess();
}

AssertionResult all_invariants(const BVH& bvh, int leaf_limit, bool median)
{
    // The structure first: the later checks follow child indices.
    for (const AssertionResult& result : { indices_are_a_permutation(bvh), root_holds_all_triangles(bvh),
             children_both_valid_or_both_minus_one(bvh), ranges_are_contiguous_and_leaves_tile_the_indices(bvh) })
        if (!result)
            return result;
    for (const AssertionResult& result :
        { split_where_due(bvh, leaf_limit), inner_nodes_hold_their_childrens_triangles(bvh),
            boxes_are_smallest_padded(bvh), leaves_hold_at_most(bvh, leaf_limit), leaves_hold_at_least_one(bvh) })
        if (!result)
            return result;
    if (median)
        for (const AssertionResult& result : { split_along_xyz_by_depth(bvh), left_child_holds_half(bvh) })
            if (!result)
                return result;
    return AssertionSuccess();
}

// =========================================================================================
// Task 2: brute force
// =========================================================================================

bool brute_force(const TriangleSoup& soup, const Ray& ray, cglib::TriangleIntersector intersector, Intersection* isect,
    float t_limit, const std::vector<int>* triangles)
{
    const cglib::WatertightRay watertight(ray);
    bool found = false;
    float t_max = std::fmin(ray.tmax, t_limit);
    const size_t count = triangles ? triangles->size() : soup.num_triangles();
    for (size_t k = 0; k < count; ++k) {
        const size_t t = triangles ? size_t((*triangles)[k]) : k;
        const glm::vec3* v = &soup.vertices[3 * t];
        cglib::TriangleHit hit;
        const bool hits = intersector == cglib::TriangleIntersector::Watertight
            ? cglib::intersect_watertight(watertight, v[0], v[1], v[2], ray.tmin, t_max, &hit)
            : cglib::intersect_moller_trumbore(ray, v[0], v[1], v[2], ray.tmin, t_max, &hit);
        if (hits && (!found || hit.t < t_max)) {
            found = true;
            t_max = hit.t;
            *isect = { hit.t, static_cast<int>(t), hit.u, hit.v };
        }
    }
    return found;
}

::testing::AssertionResult same_hit(const TriangleSoup& soup, cglib::TriangleIntersector intersector, const Ray& ray,
    bool expected_hit, const Intersection& expected, bool hit, const Intersection& isect)
{
    if (hit != expected_hit) {
        if (hit)
            return AssertionFailure() << "a hit of triangle " << isect.triangle << " at t " << isect.t
                                      << ", but the ray hits no triangle (or none nearer than the given limit)";
        return AssertionFailure() << "no hit, but the ray hits triangle " << expected.triangle << " at t "
                                  << expected.t;
    }
    if (!hit)
        return AssertionSuccess();
    if (isect.triangle < 0 || size_t(isect.triangle) >= soup.num_triangles())
        return AssertionFailure() << "the hit names triangle " << isect.triangle << ", not a triangle of the soup";
    if (isect.triangle == expected.triangle) {
        if (isect.t != expected.t || isect.u != expected.u || isect.v != expected.v)
            return AssertionFailure() << "triangle " << isect.triangle << " at t " << isect.t << " with (u, v) = ("
                                      << isect.u << ", " << isect.v << "), its own test gives t " << expected.t
                                      << " and (" << expected.u << ", " << expected.v << ")";
        return AssertionSuccess();
    }
    // Another triangle: a tie, if its own test hits it at the reported t, no nearer and not
    // farther than tie_margin from the nearest hit.
    Intersection own;
    const std::vector<int> only = { isect.triangle };
    if (!brute_force(soup, ray, intersector, &own, std::numeric_limits<float>::infinity(), &only) || own.t != isect.t)
        return AssertionFailure() << "triangle " << isect.triangle << " at t " << isect.t
                                  << ", but that triangle's own test does not hit it there";
    if (isect.t < expected.t || isect.t - expected.t > tie_margin * expected.t)
        return AssertionFailure() << "triangle " << isect.triangle << " at t " << isect.t
                                  << ", but the nearest hit is triangle " << expected.triangle << " at t "
                                  << expected.t;
    return AssertionSuccess();
}

std::string describe(const cglib_test::TestRay& test, int index)
{
    std::ostringstream out;
    out.precision(9);
    out << test.kind << " ray " << index << " origin (" << test.ray.origin.x << ", " << test.ray.origin.y << ", "
        << test.ray.origin.z << ") direction (" << test.ray.direction.x << ", " << test.ray.direction.y << ", "
        << test.ray.direction.z << ") t in [" << test.ray.tmin << ", " << test.ray.tmax << "]";
    return out.str();
}

LeafCounting::LeafCounting(const BVH& bvh)
    : m_recorder(bvh, cglib::TraversalRecorder::Mode::NodeCounts)
    , m_scope(m_recorder)
{
}

long long LeafCounting::leaves() const
{
    long long count = 0;
    for (const std::uint64_t tests : m_recorder.counts().triangle_tests)
        count += tests > 0;
    return count;
}

} // namespace sheet
