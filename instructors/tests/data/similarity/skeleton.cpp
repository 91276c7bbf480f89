// Exercise sheet (practice): small image operations on a grey-scale image.
//
// Fill in the functions marked TODO. Do not change their signatures: the tests call them.
// You may add helper functions above the function that uses them.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

/// A grey-scale image, row by row, values in [0, 1].
struct Image {
    int width = 0;
    int height = 0;
    std::vector<float> pixels;

    Image() = default;
    Image(int w, int h, float value = 0.0f)
        : width(w)
        , height(h)
        , pixels(std::size_t(w) * std::size_t(h), value)
    {
    }

    float& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
    float at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

/// Reads an image in the plain PGM format ("P2"), scaled to [0, 1].
Image read_pgm(const std::string& path)
{
    std::FILE* file = std::fopen(path.c_str(), "r");
    if (!file) {
        throw std::runtime_error(path + ": cannot open");
    }
    char magic[3] = { 0, 0, 0 };
    int width = 0, height = 0, maximum = 0;
    if (std::fscanf(file, "%2s %d %d %d", magic, &width, &height, &maximum) != 4 || std::string(magic) != "P2") {
        std::fclose(file);
        throw std::runtime_error(path + ": not a plain PGM file");
    }
    Image image(width, height);
    for (float& value : image.pixels) {
        int raw = 0;
        if (std::fscanf(file, "%d", &raw) != 1) {
            std::fclose(file);
            throw std::runtime_error(path + ": file ends early");
        }
        value = float(raw) / float(maximum);
    }
    std::fclose(file);
    return image;
}

/// Writes an image in the plain PGM format with 255 grey levels.
void write_pgm(const Image& image, const std::string& path)
{
    std::FILE* file = std::fopen(path.c_str(), "w");
    if (!file) {
        throw std::runtime_error(path + ": cannot create");
    }
    std::fprintf(file, "P2\n%d %d\n255\n", image.width, image.height);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            int level = int(std::lround(std::clamp(image.at(x, y), 0.0f, 1.0f) * 255.0f));
            std::fprintf(file, "%d%c", level, x + 1 == image.width ? '\n' : ' ');
        }
    }
    std::fclose(file);
}

// Task 1: the mean of all pixel values (0 for an empty image).
float mean_brightness(const Image& image)
{
    // TODO
    return 0.0f;
}

// Task 2: a box blur of the given radius; pixels outside the image repeat the nearest edge pixel.
Image box_blur(const Image& image, int radius)
{
    // TODO
    return image;
}

// Task 3: a histogram with `bins` equally wide bins over [0, 1]; the value 1 falls into the last bin.
std::vector<int> histogram(const Image& image, int bins)
{
    // TODO
    return std::vector<int>(std::size_t(bins), 0);
}

// Task 4: the image mirrored at its main diagonal.
Image transpose(const Image& image)
{
    // TODO
    return image;
}

// Task 5: the median of all pixel values (the mean of the two middle values for an even count).
float median_value(const Image& image)
{
    // TODO
    return 0.0f;
}

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s INPUT.pgm OUTPUT.pgm\n", argv[0]);
        return 2;
    }
    try {
        Image image = read_pgm(argv[1]);
        std::printf("mean %.4f median %.4f\n", mean_brightness(image), median_value(image));
        std::vector<int> counts = histogram(image, 8);
        for (std::size_t bin = 0; bin < counts.size(); ++bin) {
            std::printf("bin %zu: %d\n", bin, counts[bin]);
        }
        write_pgm(transpose(box_blur(image, 2)), argv[2]);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 1;
    }
    return 0;
}
