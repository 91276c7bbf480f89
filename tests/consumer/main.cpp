// Uses the installed cglib: filters a small image and checks that a constant stays constant.
#include <cglib/core/image.h>

#include <cmath>
#include <cstdio>

int main()
{
    Image image(5, 4);
    for (glm::vec4& p : image.pixels())
        p = glm::vec4(0.5f);
    const Image result = image.filter_separable(Image::create_gaussian_kernel_1d(3, 1.0f), Image::CLAMP);
    for (const glm::vec4& p : result.pixels())
        if (std::abs(p.r - 0.5f) > 1e-6f) {
            std::printf("consumer: filtered constant image changed to %g\n", p.r);
            return 1;
        }
    std::printf("consumer: ok\n");
    return 0;
}
