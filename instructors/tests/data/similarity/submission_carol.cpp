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

// which bucket v goes into
static int which_bucket(float v, int n)
{
    int b = int(v * float(n));
    if (b < 0) {
        b = 0;
    }
    if (b >= n) {
        b = n - 1;
    }
    return b;
}

// keep i inside 0..limit-1
static int keep_inside(int i, int limit)
{
    if (i < 0) {
        return 0;
    }
    if (i >= limit) {
        return limit - 1;
    }
    return i;
}

// horizontal part of the blur
static float horizontal_total(const Image& img, int px, int row, int r)
{
    float acc = 0.0f;
    for (int k = -r; k <= r; ++k) {
        acc += img.at(keep_inside(px + k, img.width), row);
    }
    return acc;
}

// Task 1: the mean of all pixel values (0 for an empty image).
float mean_brightness(const Image& image)
{
    if (image.pixels.empty()) {
        return 0.0f;
    }
    double s = 0.0;
    for (float p : image.pixels) {
        s += double(p);
    }
    return float(s / double(image.pixels.size()));
}

// Task 2: a box blur of the given radius; pixels outside the image repeat the nearest edge pixel.
Image box_blur(const Image& image, int radius)
{
    float w = 1.0f / float(2 * radius + 1);
    Image tmp(image.width, image.height);
    for (int row = 0; row < image.height; ++row) {
        for (int col = 0; col < image.width; ++col) {
            tmp.at(col, row) = horizontal_total(image, col, row, radius) * w;
        }
    }
    Image out(image.width, image.height);
    for (int row = 0; row < image.height; ++row) {
        for (int col = 0; col < image.width; ++col) {
            float acc = 0.0f;
            for (int k = -radius; k <= radius; ++k) {
                acc += tmp.at(col, keep_inside(row + k, image.height));
            }
            out.at(col, row) = acc * w;
        }
    }
    return out;
}

// Task 3: a histogram with `bins` equally wide bins over [0, 1]; the value 1 falls into the last bin.
std::vector<int> histogram(const Image& image, int bins)
{
    std::vector<int> h(std::size_t(bins), 0);
    for (float p : image.pixels) {
        h[std::size_t(which_bucket(p, bins))] += 1;
    }
    return h;
}

// Task 4: the image mirrored at its main diagonal.
Image transpose(const Image& image)
{
    Image t(image.height, image.width);
    for (int row = 0; row < image.height; ++row) {
        for (int col = 0; col < image.width; ++col) {
            t.at(row, col) = image.at(col, row);
        }
    }
    return t;
}

// Task 5: the median of all pixel values (the mean of the two middle values for an even count).
float median_value(const Image& image)
{
    if (image.pixels.empty()) {
        return 0.0f;
    }
    std::vector<float> v = image.pixels;
    std::sort(v.begin(), v.end());
    std::size_t mid = v.size() / 2;
    if (v.size() % 2 == 0) {
        return 0.5f * (v[mid - 1] + v[mid]);
    }
    return v[mid];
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
