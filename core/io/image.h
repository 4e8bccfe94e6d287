#pragma once
// Image files through OpenImageIO: any format it reads; PNG for display images, EXR for float targets.
#include <string>
#include <vector>

namespace easel {

// Float pixels, row 0 at the top, `channels` interleaved.
struct Image {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;
    float at(int x, int y, int c) const {
        return pixels[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
                          static_cast<size_t>(channels) +
                      static_cast<size_t>(c)];
    }
};

// Reads any image OpenImageIO understands. Throws std::runtime_error naming the file and the problem.
Image readImage(const std::string& path);
// Decodes an in-memory encoded image (PNG/JPEG bytes); `name` is used in error messages.
Image decodeImage(const std::vector<unsigned char>& bytes, const std::string& name);

// Writes PNG (8-bit, values clamped to 0..1) or EXR (half float, values kept, negatives included) according
// to the extension. Atomic: written beside the target and renamed. Throws std::runtime_error on failure.
void writeImage(const std::string& path, const Image& image);

} // namespace easel
