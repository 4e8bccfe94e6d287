#pragma once
// A float image in memory: the model's pixel buffer (paper, render targets read back, decoded files).
// Reading and writing image files is io/image.h.
#include <cstddef>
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

} // namespace easel
