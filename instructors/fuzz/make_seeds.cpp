// Writes the fuzzers' seed corpora from the shipped assets, small enough to mutate fast:
//   make_fuzz_seeds ASSETS_DIR OUT_DIR
// OUT_DIR/image: a 32x32 crop of astronaut.png as PNG, JPEG, OpenEXR, HDR, TGA and PFM;
// OUT_DIR/pfm: crops of mystery.pfm in both byte orders and both channel layouts;
// OUT_DIR/gltf: small_room.glb, and a text glTF with an embedded and an external buffer
// and a texture.
#include <cglib/core/image.h>
#include <cglib/core/pfm.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace {

Image crop(const Image& image, int size)
{
    Image out(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            out.setPixel(x, y, image.pixel(image.width() / 2 + x, image.height() / 2 + y));
    return out;
}

const char* text_gltf = R"({"asset": {"version": "2.0"},
  "buffers": [{"byteLength": 72, "uri": "triangle.bin"},
              {"byteLength": 12, "uri": "data:application/octet-stream;base64,AAABAAIAAAABAAIA"}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36},
                  {"buffer": 1, "byteLength": 6}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
                {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}],
  "images": [{"uri": "texture.png"}], "textures": [{"source": 0}],
  "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.6, 0.7, 1], "baseColorTexture": {"index": 0}}}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
  "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
  "nodes": [{"mesh": 0, "children": [1], "rotation": [0, 0, 0.7071068, 0.7071068]}, {"camera": 0, "translation": [0, 0, 3]}],
  "scenes": [{"nodes": [0]}], "scene": 0})";

} // namespace

int main(int argc, char** argv)
try {
    if (argc != 3) {
        std::cerr << "usage: make_fuzz_seeds ASSETS_DIR OUT_DIR\n";
        return 2;
    }
    const std::filesystem::path assets = argv[1], out = argv[2];
    for (const char* sub : { "image", "pfm", "gltf" })
        std::filesystem::create_directories(out / sub);

    const Image photo = crop(Image::load((assets / "astronaut.png").string()), 32);
    for (const char* name : { "seed.png", "seed.jpg", "seed.exr", "seed.hdr", "seed.tga", "seed.pfm" })
        photo.save((out / "image" / name).string());

    const Image spectrum = crop(Image::load((assets / "mystery.pfm").string()), 16);
    using cglib::PfmByteOrder, cglib::PfmChannels;
    cglib::write_pfm(
        spectrum, (out / "pfm" / "colour_le.pfm").string(), PfmByteOrder::LittleEndian, PfmChannels::Colour);
    cglib::write_pfm(spectrum, (out / "pfm" / "colour_be.pfm").string(), PfmByteOrder::BigEndian, PfmChannels::Colour);
    cglib::write_pfm(spectrum, (out / "pfm" / "grey_le.pfm").string(), PfmByteOrder::LittleEndian, PfmChannels::Grey);
    cglib::write_pfm(spectrum, (out / "pfm" / "grey_be.pfm").string(), PfmByteOrder::BigEndian, PfmChannels::Grey);

    std::filesystem::copy_file(assets / "scenes" / "small_room.glb", out / "gltf" / "small_room.glb",
        std::filesystem::copy_options::overwrite_existing);
    std::ofstream(out / "gltf" / "triangle.gltf") << text_gltf;
    return 0;
} catch (const std::exception& e) {
    std::cerr << "make_fuzz_seeds: " << e.what() << "\n";
    return 1;
}
