// The Fourier scene's pictures without a window: the cyclic phase colours and the
// amplitude's adjustable scale.
#include <cglib/core/complex_image.h>
#include <cglib/core/image.h>
#include <cglib/core/spectrum_images.h>
#include <cglib/core/srgb8.h>
#include <cglib/gui/fourier_scene.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

namespace {

constexpr double pi = 3.14159265358979323846;

// A 1-row spectrum of unit coefficients with the given phases.
ComplexImage phases(const std::vector<double>& angles)
{
    ComplexImage spectrum(int(angles.size()), 1);
    for (size_t i = 0; i < angles.size(); ++i)
        spectrum.values[i] = std::complex<float>(std::polar(1.0, angles[i]));
    return spectrum;
}

} // namespace

TEST(CyclicPhaseImage, MinusPiAndPlusPiMeet)
{
    // Just inside -pi and +pi: the two ends of the phase range must show the same colour.
    const Image image = cglib::gui::cyclic_phase_image(phases({ -pi + 1e-6, pi - 1e-6 }));
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(image.pixel(0, 0)[c], image.pixel(1, 0)[c], 1e-5) << "channel " << c;
}

TEST(CyclicPhaseImage, NeighbouringPhasesHaveNeighbouringColours)
{
    // Continuity around the whole circle: 720 steps of half a degree change no display
    // channel by more than 0.5 * sin(step) plus rounding, i.e. about one 8-bit code.
    std::vector<double> angles;
    for (int i = 0; i <= 720; ++i)
        angles.push_back(-pi + 2.0 * pi * i / 720.0);
    const cglib::Srgb8Image bytes = cglib::to_srgb8(cglib::gui::cyclic_phase_image(phases(angles)));
    for (int i = 1; i <= 720; ++i)
        for (int c = 0; c < 3; ++c)
            ASSERT_LE(std::abs(int(bytes.rgba[size_t(i) * 4 + c]) - int(bytes.rgba[size_t(i - 1) * 4 + c])), 2)
                << "between phase steps " << i - 1 << " and " << i << ", channel " << c;
}

TEST(CyclicPhaseImage, DistinctPhasesHaveDistinctColours)
{
    const Image image = cglib::gui::cyclic_phase_image(phases({ 0.0, 2.0 * pi / 3.0, -2.0 * pi / 3.0 }));
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b) {
            float difference = 0.0f;
            for (int c = 0; c < 3; ++c)
                difference = std::max(difference, std::abs(image.pixel(a, 0)[c] - image.pixel(b, 0)[c]));
            EXPECT_GT(difference, 0.3f) << "phases " << a << " and " << b << " look alike";
        }
}

TEST(CyclicPhaseImage, ZeroAndNonFiniteCoefficientsShowPhaseZero)
{
    ComplexImage spectrum(3, 1);
    spectrum.values[0] = { 1.0f, 0.0f };
    spectrum.values[1] = { 0.0f, 0.0f };
    spectrum.values[2] = { std::numeric_limits<float>::quiet_NaN(), 1.0f };
    const Image image = cglib::gui::cyclic_phase_image(spectrum);
    EXPECT_EQ(image.pixel(1, 0), image.pixel(0, 0));
    EXPECT_EQ(image.pixel(2, 0), image.pixel(0, 0));
    EXPECT_EQ(image.pixel(0, 0).a, 1.0f);
}

TEST(CyclicPhaseImage, InconsistentSpectrumIsRejected)
{
    ComplexImage spectrum(2, 2);
    spectrum.values.pop_back();
    EXPECT_THROW(cglib::gui::cyclic_phase_image(spectrum), std::invalid_argument);
}

TEST(AmplitudeImage, DecadesSetWhereBlackBegins)
{
    // Amplitudes 1, 0.1, 0.01: with 2 decades the smallest is black, the middle half grey;
    // with 1 decade the middle is black already. Grey levels are display (sRGB) units.
    ComplexImage spectrum(3, 1);
    spectrum.values = { { 1.0f, 0.0f }, { 0.0f, 0.1f }, { -0.01f, 0.0f } };
    const cglib::Srgb8Image two = cglib::to_srgb8(cglib::amplitude_image(spectrum, 2.0));
    EXPECT_EQ(two.rgba[0], 255);
    EXPECT_NEAR(two.rgba[4], 127.5, 0.51);
    EXPECT_EQ(two.rgba[8], 0);
    const cglib::Srgb8Image one = cglib::to_srgb8(cglib::amplitude_image(spectrum, 1.0));
    EXPECT_EQ(one.rgba[4], 0);
}

TEST(AmplitudeImage, DefaultDecadesAreTheBatchScale)
{
    ComplexImage spectrum(2, 1);
    spectrum.values = { { 3.0f, 4.0f }, { 0.005f, 0.0f } };
    const Image by_default = cglib::amplitude_image(spectrum);
    const Image explicit_scale = cglib::amplitude_image(spectrum, cglib::amplitude_decades);
    EXPECT_EQ(by_default.pixels(), explicit_scale.pixels());
}

TEST(AmplitudeImage, BadDecadesAreRejected)
{
    const ComplexImage spectrum(1, 1);
    EXPECT_THROW(cglib::amplitude_image(spectrum, 0.0), std::invalid_argument);
    EXPECT_THROW(cglib::amplitude_image(spectrum, -1.0), std::invalid_argument);
    EXPECT_THROW(cglib::amplitude_image(spectrum, std::nan("")), std::invalid_argument);
    EXPECT_THROW(cglib::amplitude_image(spectrum, std::numeric_limits<double>::infinity()), std::invalid_argument);
}
