// Instructors only, not shipped. Oracles of the sheet's transform (discrete_fourier_2d.h):
// equations (1) and (2) summed in double, term by term and separably. The bonus grades
// (grade_bonus_test.cpp) and the framework's FFT tests (tests/fft_test.cpp) compare with them.
#pragma once

#include <cglib/core/complex_image.h>
#include <cglib/core/discrete_fourier_2d.h>

#include <cmath>
#include <complex>
#include <vector>

namespace grading {

constexpr double dft_pi = 3.14159265358979323846;

// Equations (1) and (2) of the sheet term by term in double, O(M^2 N^2): row k (y, M =
// height), column l (x, N = width).
inline std::vector<std::complex<double>> naive_transform(const ComplexImage& in, DiscreteFourier2D::Direction direction)
{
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
                    sum += std::complex<double>(in.values[size_t(m) * N + n])
                        * std::polar(1.0, sign * 2.0 * dft_pi * phase);
                }
            out[size_t(k) * N + l] = sum / std::sqrt(double(M) * N);
        }
    return out;
}

// The same sums, separably (rows, then columns) in double, with each phase reduced modulo a
// full turn in integers: O(MN (M + N)), for the mystery's 451 x 300.
inline std::vector<std::complex<double>> separable_transform(
    const ComplexImage& in, DiscreteFourier2D::Direction direction)
{
    const int M = in.height, N = in.width;
    const double sign = direction == DiscreteFourier2D::FORWARD ? -1.0 : 1.0;
    std::vector<std::complex<double>> data(in.values.begin(), in.values.end());
    auto pass = [&](int n, int count, auto index) {
        // e^{sign 2 pi i p / (2n)} for p in [0, 2n): m (k/n - 1/2) = (2 m k - m n) / (2n).
        std::vector<std::complex<double>> turn(size_t(2 * n));
        for (int p = 0; p < 2 * n; ++p)
            turn[size_t(p)] = std::polar(1.0, sign * dft_pi * p / n);
        std::vector<std::complex<double>> line(static_cast<size_t>(n));
        for (int c = 0; c < count; ++c) {
            for (int k = 0; k < n; ++k) {
                std::complex<double> sum = 0.0;
                for (int m = 0; m < n; ++m) {
                    const long long a = direction == DiscreteFourier2D::FORWARD ? m : k;
                    const long long b = direction == DiscreteFourier2D::FORWARD ? k : m;
                    const long long p = ((2 * a * b - a * n) % (2LL * n) + 2LL * n) % (2LL * n);
                    sum += data[index(c, m)] * turn[size_t(p)];
                }
                line[size_t(k)] = sum / std::sqrt(double(n));
            }
            for (int k = 0; k < n; ++k)
                data[index(c, k)] = line[size_t(k)];
        }
    };
    pass(N, M, [&](int row, int x) { return size_t(row) * N + x; });
    pass(M, N, [&](int column, int y) { return size_t(y) * N + column; });
    return data;
}

} // namespace grading
