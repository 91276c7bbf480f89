// SUBMISSION: fault
// TASK: 1b
// LOSES: 1.375
// CHECK: 6 checks, among them Task1b.MatchesTheReferenceOutputs, Task1b.ZeroKeepsTheKernelWeightInsideTheImage
// WHAT: Image::filter reads every neighbour with CLAMP instead of the wrap mode it is given

// REPLACES: Image::filter
Image Image::filter(const std::vector<float>& kernel, int kernel_size, WrapMode wrap_mode) const
{
    cglib::check_kernel_2d(kernel, kernel_size); // kernel_size^2 weights, odd size
    (void)wrap_mode;
    const int r = kernel_size / 2;
    Image result(width(), height());
    for (int y = 0; y < height(); ++y)
        for (int x = 0; x < width(); ++x) {
            glm::vec4 sum(0.0f);
            for (int j = 0; j < kernel_size; ++j)
                for (int i = 0; i < kernel_size; ++i)
                    sum += kernel[static_cast<size_t>(j * kernel_size + i)] * getPixel(x + i - r, y + j - r, CLAMP);
            result.pixel(x, y) = sum;
        }
    return result;
}
