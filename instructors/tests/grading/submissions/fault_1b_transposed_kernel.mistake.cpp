// SUBMISSION: fault
// TASK: 1b
// LOSES: 1.25
// CHECK: 5 checks, among them Task1b.MatchesTheReferenceOutputs, Task1b.ImpulseGivesTheMirroredKernel
// WHAT: Image::filter indexes the kernel as kernel[i * kernel_size + j] (transposed), invisible with a symmetric kernel

// REPLACES: Image::filter
Image Image::filter(const std::vector<float>& kernel, int kernel_size, WrapMode wrap_mode) const
{
    cglib::check_kernel_2d(kernel, kernel_size); // kernel_size^2 weights, odd size
    const int r = kernel_size / 2;
    Image result(width(), height());
    for (int y = 0; y < height(); ++y)
        for (int x = 0; x < width(); ++x) {
            glm::vec4 sum(0.0f);
            for (int j = 0; j < kernel_size; ++j)
                for (int i = 0; i < kernel_size; ++i)
                    sum += kernel[static_cast<size_t>(i * kernel_size + j)] * getPixel(x + i - r, y + j - r, wrap_mode);
            result.pixel(x, y) = sum;
        }
    return result;
}
