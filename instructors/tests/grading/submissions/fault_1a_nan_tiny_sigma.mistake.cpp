// SUBMISSION: fault
// TASK: 1a
// LOSES: 0.25
// CHECK: Task1a.TinySigmaIsAnExactImpulse
// WHAT: create_gaussian_kernel_1d computes 2 sigma^2 in float, which is 0 for sigma below about 1e-23, so the centre weight is 0/0 = NaN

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
    // The factor 1 / (sqrt(2 pi) sigma) cancels in the normalisation.
    const float two_sigma_squared = 2.0f * sigma * sigma;
    std::vector<double> weights(static_cast<size_t>(kernel_size));
    double sum = 0.0;
    for (int i = 0; i < kernel_size; ++i) {
        const double x = i - radius;
        weights[static_cast<size_t>(i)] = std::exp(-(x * x) / two_sigma_squared);
        sum += weights[static_cast<size_t>(i)];
    }
    for (int i = 0; i < kernel_size; ++i)
        kernel[static_cast<size_t>(i)] = static_cast<float>(weights[static_cast<size_t>(i)] / sum);
    return kernel;
}
