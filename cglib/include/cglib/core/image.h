/// \file
/// `Image`: an RGBA image of floats in linear light, with file I/O and the wrap modes of
/// exercise sheet 4. Task 1 (Gaussian filter) and the bonus task (Fourier) add member
/// functions whose bodies the students write in `04_bvh/exercise_04.cpp`.
///
/// Sections: construction and access · file I/O · task 1: Gaussian filter ·
/// bonus task: complex images
#pragma once

#include <cglib/core/complex_image.h>

#include <glm/vec4.hpp>

#include <cstddef>

#include <string>
#include <vector>

/// An image of `width() x height()` pixels, each four floats (red, green, blue, alpha) in
/// linear light. Row 0 is the top row. Pixels are stored row by row without padding.
class Image
{
public:
    /// How `getPixel` answers for coordinates outside the image.
    enum WrapMode {
        ZERO, ///< every channel (alpha too) is 0 outside the image
        CLAMP, ///< the nearest edge pixel is repeated
        REPEAT, ///< the image tiles the plane periodically
    };

    // ---- construction and access ---------------------------------------------------------

    /// An empty image (0 x 0).
    Image() = default;
    /// A `width x height` image with every channel 0. Throws `std::invalid_argument` for a
    /// negative size or one whose pixel count does not fit in memory arithmetic.
    Image(int width, int height);

    int width() const { return m_width; }
    int height() const { return m_height; }
    bool empty() const { return m_pixels.empty(); }

    /// The pixel at integer coordinates (`x` to the right, `y` down). Any `int` is allowed;
    /// coordinates outside the image are answered as `wrap_mode` says.
    glm::vec4 getPixel(int x, int y, WrapMode wrap_mode) const
    {
        // Inline, as the filters of task 1 call it for every tap; only pixels outside the
        // image take a call. A negative coordinate converts to a huge unsigned one.
        if (static_cast<unsigned>(x) < static_cast<unsigned>(m_width)
            && static_cast<unsigned>(y) < static_cast<unsigned>(m_height))
            return m_pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(m_width)
                + static_cast<std::size_t>(x)];
        return outside_pixel(x, y, wrap_mode);
    }
    /// The pixel at (x, y), which must lie inside the image (checked in debug builds).
    const glm::vec4& pixel(int x, int y) const;
    glm::vec4& pixel(int x, int y);
    void setPixel(int x, int y, const glm::vec4& value) { pixel(x, y) = value; }

    /// All pixels, row by row.
    const std::vector<glm::vec4>& pixels() const { return m_pixels; }
    std::vector<glm::vec4>& pixels() { return m_pixels; }

    // ---- file I/O ------------------------------------------------------------------------

    /// Reads a PNG, JPEG, OpenEXR, Radiance HDR or TGA file (TGA by its `.tga` name, the
    /// others by their first bytes) through OpenImageIO, or a PFM file by cglib's own reader.
    /// Integer files (8 and 16 bit) are taken as sRGB and decoded to linear light; float
    /// files are taken as they are. Grey images fill red, green and blue; a missing alpha
    /// channel becomes 1. Throws `std::runtime_error` whose message names the file and the
    /// problem: missing, not a regular file (a pipe, device or folder is refused before it
    /// is opened), another format, damaged or cut short, zero-sized, or larger than the
    /// memory allows (see input_file.h).
    static Image load(const std::string& path);

    /// Writes the image; the format follows the extension. PNG, JPEG and TGA get 8-bit sRGB
    /// (values clamped to [0, 1], rounded); EXR, HDR and PFM get the floats as they are.
    /// The file appears complete or not at all: it is written under a temporary name in the
    /// same folder and renamed. Throws `std::runtime_error` naming the file on failure.
    void save(const std::string& path) const;

    // ---- task 1: Gaussian filter (bodies in 04_bvh/exercise_04.cpp) ----------------------

    /// The normalised 1D Gaussian kernel of `kernel_size` taps (odd, >= 1) for the standard
    /// deviation `sigma` in pixels (finite, >= 0; 0 gives the unit impulse).
    /// Throws `std::invalid_argument` for any other argument.
    static std::vector<float> create_gaussian_kernel_1d(int kernel_size, float sigma);
    /// The normalised 2D Gaussian kernel, `kernel_size x kernel_size` row by row, under the
    /// same rules as the 1D kernel; it equals the outer product of the 1D kernel with itself.
    static std::vector<float> create_gaussian_kernel_2d(int kernel_size, float sigma);

    /// The image filtered with a 2D kernel of `kernel_size x kernel_size` weights (row by
    /// row, centre at index `kernel_size / 2` in both directions):
    ///   out(x, y) = sum_{i,j} kernel[j * kernel_size + i] * in(x + i - r, y + j - r),
    /// r = kernel_size / 2, with `in` read through `getPixel(.., wrap_mode)`.
    /// Throws `std::invalid_argument` if `kernel` does not hold `kernel_size^2` weights or
    /// `kernel_size` is not odd and positive.
    Image filter(const std::vector<float>& kernel, int kernel_size, WrapMode wrap_mode) const;
    /// The image filtered with the 1D kernel first horizontally, then vertically; for a
    /// separable kernel k2d = k ⊗ k this equals `filter(k2d, ..)` up to rounding. The
    /// kernel size is `kernel.size()`, which must be odd.
    Image filter_separable(const std::vector<float>& kernel, WrapMode wrap_mode) const;

    // ---- bonus task: complex images (given by the framework, in cglib/src/core/image.cpp) -----

    /// How an `Image` holds complex numbers.
    enum ComplexEncoding {
        SPECTRUM, ///< red is the real part, green the imaginary part (blue 0, alpha 1),
                  ///< the convention of `assets/mystery.pfm`
        GREY, ///< a grey image: the real part is the grey value, the imaginary part 0
    };

    /// The image as complex numbers, pixel (x, y) to `at(x, y)`. `SPECTRUM` takes red as the
    /// real and green as the imaginary part. `GREY` takes the grey value as the real part:
    /// red when red, green and blue are equal (exact for grey images), otherwise the
    /// Rec. 709 luminance 0.2126 R + 0.7152 G + 0.0722 B of the linear colour.
    static ComplexImage image_to_complex(const Image& image, ComplexEncoding encoding);
    /// The complex numbers as an image of the same size. `SPECTRUM` writes the real part to
    /// red and the imaginary part to green; `GREY` writes the real part to red, green and
    /// blue and drops the imaginary part. Alpha is 1. Throws `std::invalid_argument` if
    /// `data.values` does not hold `width * height` numbers.
    static Image complex_to_image(const ComplexImage& data, ComplexEncoding encoding);

private:
    glm::vec4 outside_pixel(int x, int y, WrapMode wrap_mode) const;

    int m_width = 0;
    int m_height = 0;
    std::vector<glm::vec4> m_pixels;
};
