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
    float s = 0;
    std::size_t n = image.pixels.size();
    std::size_t i = 0;
    while (i < n) {
        s = s + image.pixels[i];
        i++;
    }
    return n == 0 ? 0.0f : s / float(n);
}

// Task 2: a box blur of the given radius; pixels outside the image repeat the nearest edge pixel.
Image box_blur(const Image& image, int radius)
{
    Image out = image;
    const int side = 2 * radius + 1;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            float s = 0;
            for (int j = y - radius; j <= y + radius; j++)
                for (int i = x - radius; i <= x + radius; i++)
                    s += image.at(
                        std::min(std::max(i, 0), image.width - 1), std::min(std::max(j, 0), image.height - 1));
            out.at(x, y) = s / float(side * side);
        }
    return out;
}

// Task 3: a histogram with `bins` equally wide bins over [0, 1]; the value 1 falls into the last bin.
std::vector<int> histogram(const Image& image, int bins)
{
    std::vector<int> result(std::size_t(bins), 0);
    std::for_each(image.pixels.begin(), image.pixels.end(),
        [&](float v) { result[std::size_t(std::min(bins - 1, int(std::floor(v * bins))))]++; });
    return result;
}

// Task 4: the image mirrored at its main diagonal.
Image transpose(const Image& image)
{
    Image t;
    t.width = image.height;
    t.height = image.width;
    t.pixels.resize(image.pixels.size());
    for (std::size_t k = 0; k < image.pixels.size(); k++) {
        std::size_t x = k % std::size_t(image.width), y = k / std::size_t(image.width);
        t.pixels[x * std::size_t(t.width) + y] = image.pixels[k];
    }
    return t;
}

// Task 5: the median of all pixel values (the mean of the two middle values for an even count).
float median_value(const Image& image)
{
    std::vector<float> v(image.pixels);
    if (v.empty())
        return 0;
    auto half = v.begin() + long(v.size() / 2);
    std::nth_element(v.begin(), half, v.end());
    float upper = *half;
    if (v.size() % 2 == 1)
        return upper;
    float lower = *std::max_element(v.begin(), half);
    return (lower + upper) / 2;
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
