// ComplexImage and Image::image_to_complex / complex_to_image for spectra and grey images,
// and the amplitude and phase pictures of a spectrum.
#include "test_support.h"

#include <cglib/core/complex_image.h>
#include <cglib/core/image.h>
#include <cglib/core/spectrum_images.h>
#include <cglib/oracles/srgb.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

// The sRGB encoding that Image::save applies, to read the grey level a PNG will hold.
double encoded(float linear)
{
    return cglib::oracles::srgb_encode(linear);
}

} // namespace

TEST(ComplexImage, NewGridIsZeroAndHasItsSize)
{
    const ComplexImage data(4, 3);
    EXPECT_EQ(data.width, 4);
    EXPECT_EQ(data.height, 3);
    ASSERT_EQ(data.values.size(), 12u);
    for (const auto& z : data.values)
        EXPECT_EQ(z, std::complex<float>(0.0f, 0.0f));
    EXPECT_THROW(ComplexImage(-1, 2), std::invalid_argument);
}

TEST(ComplexImage, CheckSizeRejectsAValueCountOtherThanWidthTimesHeight)
{
    // DiscreteFourier2D::transform and cglib::fft_2d begin with this check.
    ComplexImage data(3, 2);
    EXPECT_NO_THROW(data.check_size());
    data.values.pop_back();
    EXPECT_THROW(data.check_size(), std::invalid_argument);
    data.values.resize(7);
    EXPECT_THROW(data.check_size(), std::invalid_argument);
}

TEST(ComplexImage, AtIndexesRowByRow)
{
    ComplexImage data(4, 3);
    data.at(3, 1) = { 1.0f, 2.0f };
    EXPECT_EQ(data.values[1 * 4 + 3], std::complex<float>(1.0f, 2.0f));
}

TEST(ComplexImage, SpectrumEncodingKeepsRealInRedAndImaginaryInGreen)
{
    ComplexImage data(3, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            data.at(x, y) = { float(x) - 1.5f, float(10 * y) + 0.25f };
    const Image image = Image::complex_to_image(data, Image::SPECTRUM);
    ASSERT_EQ(image.width(), 3);
    ASSERT_EQ(image.height(), 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            EXPECT_EQ(image.pixel(x, y), glm::vec4(data.at(x, y).real(), data.at(x, y).imag(), 0.0f, 1.0f))
                << "pixel (" << x << ", " << y << ")";
    const ComplexImage back = Image::image_to_complex(image, Image::SPECTRUM);
    EXPECT_EQ(back.values, data.values);
}

TEST(ComplexImage, GreyEncodingPutsTheRealPartInEveryColourChannel)
{
    ComplexImage data(2, 1);
    data.at(0, 0) = { 0.25f, 3.0f };
    data.at(1, 0) = { -1.0f, -2.0f };
    const Image image = Image::complex_to_image(data, Image::GREY);
    EXPECT_EQ(image.pixel(0, 0), glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
    EXPECT_EQ(image.pixel(1, 0), glm::vec4(-1.0f, -1.0f, -1.0f, 1.0f));
    const ComplexImage back = Image::image_to_complex(image, Image::GREY);
    EXPECT_EQ(back.at(0, 0), std::complex<float>(0.25f, 0.0f)) << "grey values come back exactly, imaginary 0";
    EXPECT_EQ(back.at(1, 0), std::complex<float>(-1.0f, 0.0f));
}

TEST(ComplexImage, GreyOfAColourPixelIsItsLuminance)
{
    Image image(1, 1);
    image.setPixel(0, 0, glm::vec4(1.0f, 0.5f, 0.25f, 1.0f));
    const double expected = 0.2126 * 1.0 + 0.7152 * 0.5 + 0.0722 * 0.25;
    EXPECT_NEAR(Image::image_to_complex(image, Image::GREY).at(0, 0).real(), expected, 1e-7);
}

TEST(ComplexImage, InconsistentDataIsRejected)
{
    ComplexImage data(2, 2);
    data.values.resize(3);
    EXPECT_THROW(Image::complex_to_image(data, Image::GREY), std::invalid_argument);
    EXPECT_THROW(cglib::amplitude_image(data), std::invalid_argument);
    EXPECT_THROW(cglib::phase_image(data), std::invalid_argument);
}

TEST(SpectrumPicture, AmplitudeIsALogScaleOfTheLargestAmplitude)
{
    ComplexImage data(4, 1);
    data.at(0, 0) = { 0.0f, -200.0f }; // the largest: white
    data.at(1, 0) = { 2.0f, 0.0f }; // two decades below: 1 - 2 / decades
    data.at(2, 0) = { 0.0f, 0.0f }; // black
    data.at(3, 0) = { 1e-30f, 0.0f }; // far below the shown range: black
    const Image picture = cglib::amplitude_image(data);
    EXPECT_NEAR(encoded(picture.pixel(0, 0).r), 1.0, 1e-6);
    EXPECT_NEAR(encoded(picture.pixel(1, 0).r), 1.0 - 2.0 / cglib::amplitude_decades, 1e-6);
    EXPECT_EQ(picture.pixel(2, 0).r, 0.0f);
    EXPECT_EQ(picture.pixel(3, 0).r, 0.0f);
    EXPECT_EQ(picture.pixel(1, 0).r, picture.pixel(1, 0).b);
}

TEST(SpectrumPicture, AmplitudeOfNothingIsBlackAndNonFiniteValuesDoNotSpoilIt)
{
    EXPECT_EQ(cglib::amplitude_image(ComplexImage(2, 2)).pixel(1, 1), glm::vec4(0, 0, 0, 1));
    ComplexImage data(2, 1);
    data.at(0, 0) = { std::numeric_limits<float>::infinity(), 0.0f };
    data.at(1, 0) = { 3.0f, 4.0f };
    const Image picture = cglib::amplitude_image(data);
    EXPECT_EQ(picture.pixel(0, 0).r, 0.0f);
    EXPECT_NEAR(encoded(picture.pixel(1, 0).r), 1.0, 1e-6);
}

TEST(SpectrumPicture, PhaseMapsMinusPiToBlackAndPiToWhite)
{
    ComplexImage data(3, 1);
    data.at(0, 0) = { -1.0f, -0.0f }; // arg = -pi
    data.at(1, 0) = { 1.0f, 0.0f }; // arg = 0: mid grey
    data.at(2, 0) = { 0.0f, 1.0f }; // arg = pi/2: three quarters
    const Image picture = cglib::phase_image(data);
    EXPECT_NEAR(encoded(picture.pixel(0, 0).r), 0.0, 1e-6);
    EXPECT_NEAR(encoded(picture.pixel(1, 0).r), 0.5, 1e-6);
    EXPECT_NEAR(encoded(picture.pixel(2, 0).r), 0.75, 1e-6);
}
