// SUBMISSION: fault
// TASK: 1a
// LOSES: 1.75
// CHECK: 6 checks, among them Task1a.OneDimensionalMatchesTheSheet, Task1a.OneDimensionalMatchesTheReferenceWeights
// WHAT: create_gaussian_kernel_1d's weights are the Gaussian density 1/(sqrt(2 pi) sigma) exp(-x^2/(2 sigma^2)), never divided by their sum

// REPLACES: Image::create_gaussian_kernel_1d
std::vector<float> Image::create_gaussian_kernel_1d(int kernel_size, float sigma)
{
    cglib::check_gaussian_kernel_arguments(kernel_size, sigma);
    const int radius = kernel_size / 2;
    std::vector<float> kernel(static_cast<size_t>(kernel_size), 0.0f);
    if (sigma == 0.0f) {
        kernel[static_cast<size_t>(radius)] = 1.0f;
        return kernel;
    }
    // In double: sigma^2 of 1e-30 is 0 in float, and exp(-x^2 / 0) at the centre is NaN.
    // g(x) = 1 / (sqrt(2 pi) sigma) exp(-x^2 / (2 sigma^2)), the formula of the sheet in 1D.
    const double s = sigma;
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < kernel_size; ++i) {
        const double x = i - radius;
        kernel[static_cast<size_t>(i)] = static_cast<float>(std::exp(-(x * x) / (2.0 * s * s)) / (std::sqrt(2.0 * pi) * s));
    }
    return kernel;
}
