// ComplexImage: construction, access and the size check.
#include <cglib/core/complex_image.h>

#include <cassert>
#include <stdexcept>
#include <string>

ComplexImage::ComplexImage(int width, int height)
{
    if (width < 0 || height < 0)
        throw std::invalid_argument(
            "complex image size must not be negative, got " + std::to_string(width) + "x" + std::to_string(height));
    const auto count = static_cast<unsigned long long>(width) * static_cast<unsigned long long>(height);
    if (count > std::numeric_limits<size_t>::max() / sizeof(std::complex<float>))
        throw std::invalid_argument(
            "complex image size " + std::to_string(width) + "x" + std::to_string(height) + " is too large");
    this->width = width;
    this->height = height;
    values.assign(static_cast<size_t>(count), std::complex<float>(0.0f, 0.0f));
}

std::complex<float>& ComplexImage::at(int x, int y)
{
    assert(x >= 0 && x < width && y >= 0 && y < height);
    return values[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
}

const std::complex<float>& ComplexImage::at(int x, int y) const
{
    assert(x >= 0 && x < width && y >= 0 && y < height);
    return values[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
}

void ComplexImage::check_size() const
{
    if (width < 0 || height < 0 || values.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
        throw std::invalid_argument("complex image of " + std::to_string(width) + "x" + std::to_string(height)
            + " holds " + std::to_string(values.size()) + " numbers instead of width * height");
}
