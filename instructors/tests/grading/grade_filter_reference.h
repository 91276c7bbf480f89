// The inputs of the filter grades (grade_1b_test.cpp, grade_1c_test.cpp): random images and
// the cases of sizes and sigmas. Their oracles are cglib/oracles/filter.h and gaussian.h, so
// that task 1a's functions are never called.
#pragma once

#include <cglib/core/image.h>

#include <cmath>
#include <random>
#include <vector>

namespace grading {

inline Image random_image(int w, int h, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    Image image(w, h);
    for (glm::vec4& p : image.pixels())
        for (int c = 0; c < 4; ++c)
            p[c] = value(random);
    return image;
}

/// An image size, a kernel size and a sigma: odd, prime, degenerate (1x1, 1xN, Nx1) sizes,
/// and kernels several times wider than the image.
struct FilterCase {
    int width, height, kernel_size;
    float sigma;
};
const FilterCase filter_cases[] = {
    { 1, 1, 1, 1.0f },
    { 1, 1, 9, 2.0f },
    { 1, 13, 5, 1.0f },
    { 13, 1, 5, 1.0f },
    { 7, 5, 3, 1.0f },
    { 31, 17, 9, 5.0f },
    { 13, 7, 49, 10.0f },
    { 3, 2, 21, 4.0f },
    { 37, 41, 7, 1.5f },
    { 64, 48, 9, 5.0f },
};

} // namespace grading
