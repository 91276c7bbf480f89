// tinygltf's implementation, for the builds whose tinygltf is the header alone (vcpkg).
// Debian ships it as a library, and this file is not compiled there.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
