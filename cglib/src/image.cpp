#include <cglib/core/image.h>

#include <cglib/core/huge_pages.h>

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
        throw std::invalid_argument("image size must not be negative, got " +
                                    std::to_string(width) + "x" + std::to_string(height));
    const auto count = static_cast<unsigned long long>(width) * static_cast<unsigned long long>(height);
    if (count > std::numeric_limits<size_t>::max() / sizeof(glm::vec4))
        throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                    std::to_string(height) + " is too large");
    m_width = width;
    m_height = height;
    m_pixels.reserve(static_cast<size_t>(count));
    // Fresh memory: huge pages make its first touch 12 times cheaper (see huge_pages.h).
    cglib::advise_huge_pages(m_pixels.data(), static_cast<size_t>(count) * sizeof(glm::vec4));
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

glm::vec4 Image::getPixel(int x, int y, WrapMode wrap_mode) const
{
    if (empty())
        return glm::vec4(0.0f);
    if (x >= 0 && x < m_width && y >= 0 && y < m_height)
        return pixel(x, y);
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
