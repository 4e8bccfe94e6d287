#pragma once
// The one place that configures tinygltf. Images are not decoded by tinygltf (no stb): Easel keeps the
// encoded bytes and decodes them with OpenImageIO. Every file that includes tiny_gltf.h goes through here,
// so declarations match the implementation compiled in gltf_import.cpp.
#ifndef TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE
#endif
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#include <tiny_gltf.h>

namespace easel {
// Image "loader" for tinygltf: keeps the encoded bytes in image->image, undecoded (as_is).
bool keepEncodedImage(tinygltf::Image* image, const int imageIndex, std::string* err, std::string* warn,
                      int reqWidth, int reqHeight, const unsigned char* bytes, int size, void* userData);
} // namespace easel
