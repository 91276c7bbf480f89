/// \file
/// The oracles of task 3: equations (1) and (2) of the sheet (discrete_fourier_2d.h), written
/// without the students' DFT: term by term in double, O(M^2 N^2), for small inputs; and
/// separably in long double with every phase reduced modulo a full turn in integers,
/// O(MN (M + N)), for inputs up to the mystery's size and beyond.
#pragma once

#include <cglib/core/complex_image.h>
#include <cglib/core/discrete_fourier_2d.h>

#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

namespace cglib::oracles {

/// Equations (1) and (2) term by term in double: row k (y, M = height), column l (x, N =
/// width).
inline std::vector<std::complex<double>> dft_term_by_term(
    const ComplexImage& in, DiscreteFourier2D::Direction direction)
{
    constexpr double pi = 3.14159265358979323846;
    const int M = in.height, N = in.width;
    const double sign = direction == DiscreteFourier2D::FORWARD ? -1.0 : 1.0;
    std::vector<std::complex<double>> out(in.values.size());
    for (int k = 0; k < M; ++k)
        for (int l = 0; l < N; ++l) {
            std::complex<double> sum = 0.0;
            for (int m = 0; m < M; ++m)
                for (int n = 0; n < N; ++n) {
                    // (1): exponent -2 pi i [m (k/M - 1/2) + n (l/N - 1/2)]; (2): +2 pi i
                    // [k (m/M - 1/2) + l (n/N - 1/2)], input and output index swapped.
                    const double phase = direction == DiscreteFourier2D::FORWARD
                        ? m * (double(k) / M - 0.5) + n * (double(l) / N - 0.5)
                        : k * (double(m) / M - 0.5) + l * (double(n) / N - 0.5);
                    sum += std::complex<double>(in.values[std::size_t(m) * std::size_t(N) + std::size_t(n)])
                        * std::polar(1.0, sign * 2.0 * pi * phase);
                }
            out[std::size_t(k) * std::size_t(N) + std::size_t(l)] = sum / std::sqrt(double(M) * N);
        }
    return out;
}

/// The same sums separably (rows, then columns) in long double: the phase of term (m, k) of
/// a line of n values, m (k/n - 1/2) for (1), is (2 m k - m n) / (2n) of a turn, reduced in
/// integers, so that no phase loses digits however long the line.
inline std::vector<std::complex<double>> dft_separable(const ComplexImage& in, DiscreteFourier2D::Direction direction)
{
    using LongComplex = std::complex<long double>;
    const long double pi = 3.141592653589793238462643383279502884L;
    const int M = in.height, N = in.width;
    const long double sign = direction == DiscreteFourier2D::FORWARD ? -1.0L : 1.0L;
    std::vector<LongComplex> data(in.values.begin(), in.values.end());
    auto pass = [&](int n, int count, auto index) {
        std::vector<LongComplex> turn(std::size_t(2 * n));
        for (int p = 0; p < 2 * n; ++p)
            turn[std::size_t(p)] = std::polar(1.0L, sign * pi * p / n);
        const long double scale = 1.0L / std::sqrt(static_cast<long double>(n));
        std::vector<LongComplex> line(static_cast<std::size_t>(n));
        for (int c = 0; c < count; ++c) {
            for (int k = 0; k < n; ++k) {
                long double re = 0.0L, im = 0.0L;
                for (int m = 0; m < n; ++m) {
                    const long long a = direction == DiscreteFourier2D::FORWARD ? m : k;
                    const long long b = direction == DiscreteFourier2D::FORWARD ? k : m;
                    const LongComplex& t = turn[std::size_t(((2 * a * b - a * n) % (2LL * n) + 2LL * n) % (2LL * n))];
                    const LongComplex& v = data[index(c, m)];
                    // Written out: std::complex's operator* checks every product for NaN.
                    re += v.real() * t.real() - v.imag() * t.imag();
                    im += v.real() * t.imag() + v.imag() * t.real();
                }
                line[std::size_t(k)] = LongComplex(re * scale, im * scale);
            }
            for (int k = 0; k < n; ++k)
                data[index(c, k)] = line[std::size_t(k)];
        }
    };
    pass(N, M, [&](int row, int x) { return std::size_t(row) * std::size_t(N) + std::size_t(x); });
    pass(M, N, [&](int column, int y) { return std::size_t(y) * std::size_t(N) + std::size_t(column); });
    return std::vector<std::complex<double>>(data.begin(), data.end());
}

} // namespace cglib::oracles
