// libFuzzer target: Image::load on any bytes. The file is named .tga, so that bytes with
// no format's signature reach the TGA reader; PNG, JPEG, OpenEXR, Radiance HDR and PFM
// signatures choose their own readers. OpenImageIO and its libraries are not
// instrumented, but their memory errors and leaks are still caught by the sanitizers.
#include "fuzz_input.h"

#include <cglib/core/image.h>

#include <cstdlib>
#include <stdexcept>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    // Images of up to 256 MiB decoded: larger headers are refused before any allocation,
    // which keeps each run well inside libFuzzer's memory limit.
    ::setenv("CGLIB_MAX_IMAGE_BYTES", "256M", 0);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = cglib_fuzz::write_input("input.tga", data, size);
    try {
        const Image image = Image::load(path);
        // Touch every pixel, so a short buffer behind the image shows.
        float sum = 0.0f;
        for (const glm::vec4& p : image.pixels())
            sum += p.r + p.a;
        cglib_fuzz::sink = sum;
    } catch (const std::runtime_error&) {
        // A clean refusal is the expected answer to most inputs.
    }
    return 0;
}
