// SUBMISSION: fault
// TASK: 1a
// LOSES: 2
// CHECK: 7 checks, among them Task1a.OneDimensionalMatchesTheSheet, Task1a.OneDimensionalMatchesTheReferenceWeights
// WHAT: create_gaussian_kernel_1d computes the weights in a loop over taps 1..kernel_size, so the peak sits one tap left of the centre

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
    // The factor 1 / (sqrt(2 pi) sigma) cancels in the normalisation.
    const double s = sigma;
    std::vector<double> weights(static_cast<size_t>(kernel_size));
    double sum = 0.0;
    for (int i = 1; i <= kernel_size; ++i) {
        const double x = i - radius;
        weights[static_cast<size_t>(i - 1)] = std::exp(-(x * x) / (2.0 * s * s));
        sum += weights[static_cast<size_t>(i - 1)];
    }
    for (int i = 0; i < kernel_size; ++i)
        kernel[static_cast<size_t>(i)] = static_cast<float>(weights[static_cast<size_t>(i)] / sum);
    return kernel;
}
