#pragma once
// Image files through OpenImageIO: any format it reads; PNG for display images, EXR for float targets.
#include "io/exr_file.h"
#include "scene/image.h"
#include "scene/scene.h"

#include <string>
#include <vector>

namespace easel {

// Reads any image OpenImageIO understands. Throws std::runtime_error naming the file and the problem.
Image readImage(const std::string& path);
// Decodes an in-memory encoded image (PNG/JPEG bytes); `name` is used in error messages.
Image decodeImage(const std::vector<unsigned char>& bytes, const std::string& name);

// Decodes `texture.encoded` into its 8-bit pixels, width, height and channels (values clamped to 0..1 and
// rounded to nearest). Throws as decodeImage does, naming `name`; the texture is unchanged then.
void decodeTexture(Texture& texture, const std::string& name);

// Writes PNG (8-bit, values clamped to 0..1, an sRGB chunk) or EXR (half float, values kept, negatives
// included; channels R, G, B, A) according to the extension, with `meta` (io/exr_file.h). Atomic: written
// beside the target and renamed. Throws std::runtime_error on failure.
void writeImage(const std::string& path, const Image& image, const FileMetadata& meta = {});

// Loads a grey height map (any format readImage reads) as paper: style/substrate.h's paperFromHeight.
// Throws naming the file.
Image loadPaper(const std::string& path);

} // namespace easel
