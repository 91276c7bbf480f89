/// \file
/// Argument checks and size choice for the filter kernels of task 1. The checks throw
/// `std::invalid_argument` with a message that names the bad value, so a wrong call from
/// a student's code or the command line reads the same everywhere.
#pragma once

#include <vector>

namespace cglib {

/// Throws unless `kernel_size` is odd and positive and `sigma` finite and >= 0.
void check_gaussian_kernel_arguments(int kernel_size, float sigma);
/// Throws unless `kernel_size` is odd and positive and `kernel` holds `kernel_size^2` weights.
void check_kernel_2d(const std::vector<float>& kernel, int kernel_size);
/// Throws unless `kernel` holds an odd number of weights.
void check_kernel_1d(const std::vector<float>& kernel);

/// A kernel size that holds the Gaussian's mass up to 3 sigma on either side:
/// 2 * ceil(3 sigma) + 1 taps, at least 1. Throws for a sigma that is negative, not finite,
/// or so large that the size would not fit in an `int`.
int gaussian_kernel_size(float sigma);

} // namespace cglib
