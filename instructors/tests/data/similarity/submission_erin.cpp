// Exercise sheet (practice): small image operations on a grey-scale image.
//
// Fill in the functions marked TODO. Do not change their signatures: the tests call them.
// You may add helper functions above the function that uses them.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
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
    return image.pixels.empty()
        ? 0.0f
        : std::accumulate(image.pixels.begin(), image.pixels.end(), 0.0f) / static_cast<float>(image.pixels.size());
}

static int edge(int c, int n)
{
    if (c < 0) {
        return 0;
    }
    if (c >= n) {
        return n - 1;
    }
    return c;
}

static float line_sum(const Image& src, int centre, int line, int r)
{
    float total = 0.0f;
    for (int d = -r; d <= r; ++d) {
        total += src.at(edge(centre + d, src.width), line);
    }
    return total;
}

// Task 2: a box blur of the given radius; pixels outside the image repeat the nearest edge pixel.
Image box_blur(const Image& image, int radius)
{
    float scale = 1.0f / float(2 * radius + 1);
    Image pass(image.width, image.height);
    for (int j = 0; j < image.height; ++j) {
        for (int i = 0; i < image.width; ++i) {
            pass.at(i, j) = line_sum(image, i, j, radius) * scale;
        }
    }
    Image blurred(image.width, image.height);
    for (int j = 0; j < image.height; ++j) {
        for (int i = 0; i < image.width; ++i) {
            float total = 0.0f;
            for (int d = -radius; d <= radius; ++d) {
                total += pass.at(i, edge(j + d, image.height));
            }
            blurred.at(i, j) = total * scale;
        }
    }
    return blurred;
}

// Task 3: a histogram with `bins` equally wide bins over [0, 1]; the value 1 falls into the last bin.
std::vector<int> histogram(const Image& image, int bins)
{
    std::vector<int> bars(static_cast<std::size_t>(bins));
    const float width = 1.0f / static_cast<float>(bins);
    for (const float& p : image.pixels) {
        int k = static_cast<int>(p / width);
        bars[static_cast<std::size_t>(k < bins ? k : bins - 1)]++;
    }
    return bars;
}

// Task 4: the image mirrored at its main diagonal.
Image transpose(const Image& image)
{
    Image flipped(image.height, image.width);
    std::size_t k = 0;
    for (float p : image.pixels) {
        const int x = static_cast<int>(k % static_cast<std::size_t>(image.width));
        const int y = static_cast<int>(k / static_cast<std::size_t>(image.width));
        flipped
            .pixels[static_cast<std::size_t>(x) * static_cast<std::size_t>(image.height) + static_cast<std::size_t>(y)]
            = p;
        ++k;
    }
    return flipped;
}

// Task 5: the median of all pixel values (the mean of the two middle values for an even count).
float median_value(const Image& image)
{
    const std::size_t n = image.pixels.size();
    if (n == 0) {
        return 0.0f;
    }
    std::vector<float> low(image.pixels), high(image.pixels);
    std::nth_element(low.begin(), low.begin() + static_cast<long>((n - 1) / 2), low.end());
    std::nth_element(high.begin(), high.begin() + static_cast<long>(n / 2), high.end());
    return 0.5f * (low[(n - 1) / 2] + high[n / 2]);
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
