// SUBMISSION: fault
// TASK: 1b
// LOSES: 1.625
// CHECK: 7 checks, among them Task1b.MatchesTheReferenceOutputs, Task1b.ImpulseGivesTheMirroredKernel
// WHAT: Image::filter takes the radius as (kernel_size + 1) / 2, so the result is shifted by one pixel

// REPLACES: Image::filter
Image Image::filter(const std::vector<float>& kernel, int kernel_size, WrapMode wrap_mode) const
{
    cglib::check_kernel_2d(kernel, kernel_size); // kernel_size^2 weights, odd size
    const int r = (kernel_size + 1) / 2;
    Image result(width(), height());
    for (int y = 0; y < height(); ++y)
        for (int x = 0; x < width(); ++x) {
            glm::vec4 sum(0.0f);
            for (int j = 0; j < kernel_size; ++j)
                for (int i = 0; i < kernel_size; ++i)
                    sum += kernel[static_cast<size_t>(j * kernel_size + i)] * getPixel(x + i - r, y + j - r, wrap_mode);
            result.pixel(x, y) = sum;
        }
    return result;
}
