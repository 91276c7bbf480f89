// libFuzzer target: load_scene on any bytes, as .gltf text or (with the glTF magic) .glb.
// The work folder holds a 72-byte triangle.bin and a small texture.png, so inputs that name
// them reach the external-buffer code and the texture skipping.
#include "fuzz_input.h"

#include <cglib/rt/scene_file.h>

#include <fstream>
#include <stdexcept>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    const float triangle[18] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1 };
    std::ofstream(cglib_fuzz::work_dir() / "triangle.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(triangle), sizeof triangle);
    std::ofstream(cglib_fuzz::work_dir() / "texture.png", std::ios::binary) << "not read";
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = cglib_fuzz::write_input("scene.gltf", data, size);
    cglib::SceneLoadOptions options;
    options.max_bytes = 64u << 20; // keeps each run inside libFuzzer's memory limit
    try {
        const cglib::SceneFile scene = cglib::load_scene(path, options);
        float sum = 0.0f;
        for (const glm::vec3& v : scene.soup.vertices)
            sum += v.x;
        cglib_fuzz::sink = sum;
    } catch (const std::runtime_error&) {
    }
    return 0;
}
