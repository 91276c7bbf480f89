/// \file
/// The oracle of task 1a: the normalised Gaussian from its formula, in `Real` (double or
/// long double), written without the students' functions. The tests, the grading checks
/// and the studies compare with it.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace cglib::oracles {

/// The normalised Gaussian of `size` taps (1D) or `size` x `size` weights row by row (2D,
/// `dimensions` 2), centred on tap size / 2: weight proportional to exp(-d^2 / (2 sigma^2)),
/// d the tap's distance from the centre; sigma 0 gives the unit impulse.
template <class Real> std::vector<Real> gaussian_kernel(int size, Real sigma, int dimensions = 1)
{
    const int r = size / 2;
    std::vector<Real> k(dimensions == 1 ? std::size_t(size) : std::size_t(size) * std::size_t(size));
    Real sum = 0;
    for (std::size_t index = 0; index < k.size(); ++index) {
        const int x = int(index % std::size_t(size)) - r, y = dimensions == 1 ? 0 : int(index / std::size_t(size)) - r;
        const Real d2 = Real(x) * x + Real(y) * y;
        k[index] = sigma == 0 ? (d2 == 0 ? Real(1) : Real(0)) : std::exp(-d2 / (Real(2) * sigma * sigma));
        sum += k[index];
    }
    for (Real& w : k)
        w /= sum;
    return k;
}

/// `gaussian_kernel` in double, each weight rounded to float.
inline std::vector<float> gaussian_kernel_float(int size, double sigma, int dimensions = 1)
{
    const std::vector<double> exact = gaussian_kernel<double>(size, sigma, dimensions);
    return std::vector<float>(exact.begin(), exact.end());
}

} // namespace cglib::oracles
