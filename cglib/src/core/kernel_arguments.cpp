#include <cglib/core/kernel_arguments.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace cglib {
namespace {

void check_kernel_size(int kernel_size)
{
    if (kernel_size <= 0 || kernel_size % 2 == 0) {
        std::ostringstream message;
        message << "kernel size must be odd and positive, got " << kernel_size;
        throw std::invalid_argument(message.str());
    }
}

} // namespace

void check_gaussian_kernel_arguments(int kernel_size, float sigma)
{
    check_kernel_size(kernel_size);
    if (!(sigma >= 0.0f) || !std::isfinite(sigma)) {
        std::ostringstream message;
        message << "sigma must be finite and >= 0, got " << sigma;
        throw std::invalid_argument(message.str());
    }
}

void check_kernel_2d(const std::vector<float>& kernel, int kernel_size)
{
    check_kernel_size(kernel_size);
    const auto expected = static_cast<size_t>(kernel_size) * static_cast<size_t>(kernel_size);
    if (kernel.size() != expected) {
        std::ostringstream message;
        message << "a " << kernel_size << "x" << kernel_size << " kernel needs " << expected << " weights, got "
                << kernel.size();
        throw std::invalid_argument(message.str());
    }
}

void check_kernel_1d(const std::vector<float>& kernel)
{
    if (kernel.size() % 2 == 0) {
        std::ostringstream message;
        message << "a 1D kernel needs an odd number of weights, got " << kernel.size();
        throw std::invalid_argument(message.str());
    }
}

int gaussian_kernel_size(float sigma)
{
    check_gaussian_kernel_arguments(1, sigma);
    const double radius = std::ceil(3.0 * static_cast<double>(sigma));
    if (radius > (std::numeric_limits<int>::max() - 1) / 2) {
        std::ostringstream message;
        message << "sigma " << sigma << " needs a kernel too large to represent";
        throw std::invalid_argument(message.str());
    }
    return 2 * static_cast<int>(radius) + 1;
}

} // namespace cglib
