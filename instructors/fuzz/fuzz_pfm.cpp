// libFuzzer target: cglib's own PFM reader on any bytes.
#include "fuzz_input.h"

#include <cglib/core/pfm.h>

#include <cstdlib>
#include <stdexcept>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    ::setenv("CGLIB_MAX_IMAGE_BYTES", "256M", 0);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = cglib_fuzz::write_input("input.pfm", data, size);
    try {
        const Image image = cglib::read_pfm(path);
        float sum = 0.0f;
        for (const glm::vec4& p : image.pixels())
            sum += p.r + p.g + p.b;
        cglib_fuzz::sink = sum;
    } catch (const std::runtime_error&) {
    }
    return 0;
}
