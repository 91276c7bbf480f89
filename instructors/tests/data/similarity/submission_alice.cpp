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

// Clamps a coordinate into [0, size - 1], so that the edge pixel repeats outside the image.
static int clamp_coordinate(int value, int size)
{
    if (value < 0) {
        return 0;
    }
    if (value >= size) {
        return size - 1;
    }
    return value;
}

// The sum of the 2 * radius + 1 pixels of row y centred on column cx.
static float row_window_sum(const Image& image, int cx, int y, int radius)
{
    float sum = 0.0f;
    for (int dx = -radius; dx <= radius; ++dx) {
        sum += image.at(clamp_coordinate(cx + dx, image.width), y);
    }
    return sum;
}

// The histogram bin of a value in [0, 1].
static int bin_index(float value, int bins)
{
    int index = int(value * float(bins));
    if (index < 0) {
        index = 0;
    }
    if (index >= bins) {
        index = bins - 1;
    }
    return index;
}

// Task 1: the mean of all pixel values (0 for an empty image).
float mean_brightness(const Image& image)
{
    if (image.pixels.empty()) {
        return 0.0f;
    }
    double total = 0.0;
    for (float value : image.pixels) {
        total += double(value);
    }
    return float(total / double(image.pixels.size()));
}

// Task 2: a box blur of the given radius; pixels outside the image repeat the nearest edge pixel.
Image box_blur(const Image& image, int radius)
{
    float weight = 1.0f / float(2 * radius + 1);
    Image horizontal(image.width, image.height);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            horizontal.at(x, y) = row_window_sum(image, x, y, radius) * weight;
        }
    }
    Image result(image.width, image.height);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            float sum = 0.0f;
            for (int dy = -radius; dy <= radius; ++dy) {
                sum += horizontal.at(x, clamp_coordinate(y + dy, image.height));
            }
            result.at(x, y) = sum * weight;
        }
    }
    return result;
}

// Task 3: a histogram with `bins` equally wide bins over [0, 1]; the value 1 falls into the last bin.
std::vector<int> histogram(const Image& image, int bins)
{
    std::vector<int> counts(std::size_t(bins), 0);
    for (float value : image.pixels) {
        counts[std::size_t(bin_index(value, bins))] += 1;
    }
    return counts;
}

// Task 4: the image mirrored at its main diagonal.
Image transpose(const Image& image)
{
    Image result(image.height, image.width);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            result.at(y, x) = image.at(x, y);
        }
    }
    return result;
}

// Task 5: the median of all pixel values (the mean of the two middle values for an even count).
float median_value(const Image& image)
{
    if (image.pixels.empty()) {
        return 0.0f;
    }
    std::vector<float> sorted = image.pixels;
    std::sort(sorted.begin(), sorted.end());
    std::size_t middle = sorted.size() / 2;
    if (sorted.size() % 2 == 0) {
        return 0.5f * (sorted[middle - 1] + sorted[middle]);
    }
    return sorted[middle];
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
