// Uses the installed cglib: filters a small image and checks that a constant stays constant,
// then writes and reads it as PNG (through the installed OpenImageIO module).
#include <cglib/core/image.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>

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
    try {
        const std::string path = (std::filesystem::temp_directory_path() / "cglib_consumer.png").string();
        result.save(path);
        const Image back = Image::load(path);
        std::filesystem::remove(path);
        if (back.width() != 5 || back.height() != 4) {
            std::printf("consumer: PNG read back as %dx%d\n", back.width(), back.height());
            return 1;
        }
    } catch (const std::exception& e) {
        std::printf("consumer: %s\n", e.what());
        return 1;
    }
    std::printf("consumer: ok\n");
    return 0;
}
