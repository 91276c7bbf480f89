#include <cglib/core/image.h>

#include <cassert>
#include <limits>
#include <stdexcept>
#include <string>

namespace {

// Maps any integer coordinate into [0, size) for REPEAT. The remainder is taken before
// adding `size`, so no intermediate value overflows, even for INT_MIN.
int repeat_coordinate(int c, int size)
{
    const int r = c % size;
    return r < 0 ? r + size : r;
}

int clamp_coordinate(int c, int size)
{
    return c < 0 ? 0 : (c >= size ? size - 1 : c);
}

} // namespace

Image::Image(int width, int height)
{
    if (width < 0 || height < 0)
        throw std::invalid_argument(
            "image size must not be negative, got " + std::to_string(width) + "x" + std::to_string(height));
    const auto count = static_cast<unsigned long long>(width) * static_cast<unsigned long long>(height);
    if (count > std::numeric_limits<size_t>::max() / sizeof(glm::vec4))
        throw std::invalid_argument(
            "image size " + std::to_string(width) + "x" + std::to_string(height) + " is too large");
    m_width = width;
    m_height = height;
    m_pixels.assign(static_cast<size_t>(count), glm::vec4(0.0f));
}

const glm::vec4& Image::pixel(int x, int y) const
{
    assert(x >= 0 && x < m_width && y >= 0 && y < m_height);
    return m_pixels[static_cast<size_t>(y) * static_cast<size_t>(m_width) + static_cast<size_t>(x)];
}

glm::vec4& Image::pixel(int x, int y)
{
    assert(x >= 0 && x < m_width && y >= 0 && y < m_height);
    return m_pixels[static_cast<size_t>(y) * static_cast<size_t>(m_width) + static_cast<size_t>(x)];
}

glm::vec4 Image::outside_pixel(int x, int y, WrapMode wrap_mode) const
{
    if (empty())
        return glm::vec4(0.0f);
    switch (wrap_mode) {
    case ZERO:
        return glm::vec4(0.0f);
    case CLAMP:
        return pixel(clamp_coordinate(x, m_width), clamp_coordinate(y, m_height));
    case REPEAT:
        return pixel(repeat_coordinate(x, m_width), repeat_coordinate(y, m_height));
    }
    throw std::invalid_argument("unknown wrap mode " + std::to_string(static_cast<int>(wrap_mode)));
}

ComplexImage Image::image_to_complex(const Image& image, ComplexEncoding encoding)
{
    ComplexImage data(image.width(), image.height());
    for (size_t i = 0; i < data.values.size(); ++i) {
        const glm::vec4& p = image.pixels()[i];
        if (encoding == SPECTRUM) {
            data.values[i] = { p.r, p.g };
        } else {
            const bool grey = p.r == p.g && p.g == p.b;
            const double luminance = 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
            data.values[i] = { grey ? p.r : static_cast<float>(luminance), 0.0f };
        }
    }
    return data;
}

Image Image::complex_to_image(const ComplexImage& data, ComplexEncoding encoding)
{
    data.check_size();
    Image image(data.width, data.height);
    for (size_t i = 0; i < data.values.size(); ++i) {
        const std::complex<float> z = data.values[i];
        image.m_pixels[i] = encoding == SPECTRUM ? glm::vec4(z.real(), z.imag(), 0.0f, 1.0f)
                                                 : glm::vec4(z.real(), z.real(), z.real(), 1.0f);
    }
    return image;
}
