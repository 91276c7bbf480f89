// The float error bounds that the tolerances of the sheet's tests come from (sheet_support.h
// derives each).
#include "sheet_support.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

} // namespace sheet
