// SUBMISSION: fault
// TASK: 1c
// LOSES: 1.625
// CHECK: 7 checks, among them Task1c.MatchesTheReferenceOutputs, Task1c.ImpulseGivesTheOuterProductOfTheMirroredKernel
// WHAT: Image::filter_separable filters along the rows only and returns that

// REPLACES: Image::filter_separable
Image Image::filter_separable(const std::vector<float>& kernel, WrapMode wrap_mode) const
{
    cglib::check_kernel_1d(kernel); // an odd number of weights
    const int taps = static_cast<int>(kernel.size());
    const int r = taps / 2;
    Image horizontal(width(), height());
    for (int y = 0; y < height(); ++y)
        for (int x = 0; x < width(); ++x) {
            glm::vec4 sum(0.0f);
            for (int i = 0; i < taps; ++i)
                sum += kernel[static_cast<size_t>(i)] * getPixel(x + i - r, y, wrap_mode);
            horizontal.pixel(x, y) = sum;
        }
    return horizontal;
}
