// make_mystery: makes the bonus task's spectrum assets/mystery.pfm from a secret image.
//
//   make_mystery IMAGE OUTPUT.pfm
//
// The image is turned grey (its linear luminance, see Image::image_to_complex), transformed
// with the sheet's forward transform (1) and written as a little-endian colour PFM: R the
// real part, G the imaginary part, B 0. The fast transform of the framework does the work,
// so the shipped spectrum never depends on an exercise file. The size must be neither
// square nor a power of two in either direction, so that a transform that only handles
// those cannot reconstruct it. Only the spectrum is shipped; the image stays secret.
//
// Exit status: 0 success, 1 bad input (one line naming the file), 2 usage error.
#include <cglib/core/image.h>
#include <cglib/core/pfm.h>
#include <cglib/methods/fft.h>

#include <cstdio>
#include <exception>
#include <string>

namespace {

bool is_power_of_two(int n)
{
    return n > 0 && (n & (n - 1)) == 0;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 3 || std::string(argv[1]).rfind("--", 0) == 0) {
        std::fprintf(stderr, "usage: make_mystery IMAGE OUTPUT.pfm\n");
        return 2;
    }
    const std::string image_path = argv[1], output_path = argv[2];
    try {
        const Image image = Image::load(image_path);
        if (image.width() == image.height() || is_power_of_two(image.width()) || is_power_of_two(image.height())) {
            std::fprintf(stderr, "make_mystery: %s: size %dx%d must be neither square nor a power of two\n",
                image_path.c_str(), image.width(), image.height());
            return 1;
        }
        const ComplexImage spectrum
            = cglib::fft_2d(Image::image_to_complex(image, Image::GREY), DiscreteFourier2D::FORWARD);
        cglib::write_pfm(Image::complex_to_image(spectrum, Image::SPECTRUM), output_path);
        std::printf("wrote the %dx%d spectrum to %s\n", spectrum.width, spectrum.height, output_path.c_str());
        return 0;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "make_mystery: %s\n", error.what());
        return 1;
    }
}
