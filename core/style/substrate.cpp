#include "style/substrate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace easel {
namespace {

uint32_t hash(uint32_t x, uint32_t y, uint32_t seed) {
    uint32_t h = x * 374761393u + y * 668265263u + seed * 2246822519u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return h ^ (h >> 16);
}

float lattice(int x, int y, int period, uint32_t seed) {
    auto wrap = [period](int v) { return static_cast<uint32_t>(((v % period) + period) % period); };
    return static_cast<float>(hash(wrap(x), wrap(y), seed) & 0xffffu) / 65535.0f;
}

// Tileable value noise with period `period` lattice cells.
float valueNoise(float x, float y, int period, uint32_t seed) {
    int xi = static_cast<int>(std::floor(x)), yi = static_cast<int>(std::floor(y));
    float fx = x - static_cast<float>(xi), fy = y - static_cast<float>(yi);
    float sx = fx * fx * (3.0f - 2.0f * fx), sy = fy * fy * (3.0f - 2.0f * fy);
    float a = lattice(xi, yi, period, seed), b = lattice(xi + 1, yi, period, seed);
    float c = lattice(xi, yi + 1, period, seed), d = lattice(xi + 1, yi + 1, period, seed);
    return (a + (b - a) * sx) * (1.0f - sy) + (c + (d - c) * sx) * sy;
}

} // namespace

Image paperFromHeight(const Image& height) {
    if (height.width < 1 || height.height < 1 || height.channels < 1)
        throw std::runtime_error("paper height map is empty");
    const int w = height.width, h = height.height;
    std::vector<float> grey(static_cast<size_t>(w) * static_cast<size_t>(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float g = height.channels >= 3 ? 0.2126f * height.at(x, y, 0) + 0.7152f * height.at(x, y, 1) +
                                                 0.0722f * height.at(x, y, 2)
                                           : height.at(x, y, 0);
            grey[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)] =
                std::isfinite(g) ? std::clamp(g, 0.0f, 1.0f) : 0.5f;
        }
    auto at = [&](int x, int y) {
        x = ((x % w) + w) % w;
        y = ((y % h) + h) % h;
        return grey[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
    };
    Image out;
    out.width = w;
    out.height = h;
    out.channels = 3;
    out.pixels.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
    const float slopeGain = 2.0f; // a height step of 1/4 over two texels reads as a full slope
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            size_t i = (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 3;
            float dx = (at(x + 1, y) - at(x - 1, y)) * 0.5f, dy = (at(x, y - 1) - at(x, y + 1)) * 0.5f;
            out.pixels[i + 0] = std::clamp(0.5f + dx * slopeGain, 0.0f, 1.0f);
            out.pixels[i + 1] = std::clamp(0.5f + dy * slopeGain, 0.0f, 1.0f);
            out.pixels[i + 2] = at(x, y);
        }
    return out;
}

Image makeProceduralPaper(int size, uint32_t seed) {
    size = std::clamp(size, 8, 4096);
    Image height;
    height.width = height.height = size;
    height.channels = 1;
    height.pixels.resize(static_cast<size_t>(size) * static_cast<size_t>(size));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float u = static_cast<float>(x) / static_cast<float>(size),
                  v = static_cast<float>(y) / static_cast<float>(size);
            // Grain: a few octaves at texel scale; fibres: noise stretched along x, all periodic over the
            // tile.
            float grain = 0.0f, amp = 0.5f, norm = 0.0f;
            for (int o = 0; o < 4; ++o) {
                int period = std::max(size >> (4 - o), 2); // size/16 .. size/2 lattice cells over the tile
                auto pf = static_cast<float>(period);
                grain += amp * valueNoise(u * pf, v * pf, period, seed + static_cast<uint32_t>(o));
                norm += amp;
                amp *= 1.25f; // fine grain dominates, as in cold-pressed paper
            }
            grain /= norm;
            int fp = std::max(size / 64, 2);
            float fibre =
                valueNoise(u * static_cast<float>(fp), v * static_cast<float>(fp * 8), fp, seed + 17u);
            float blotch = valueNoise(u * 8.0f, v * 8.0f, 8, seed + 31u);
            height.pixels[static_cast<size_t>(y) * static_cast<size_t>(size) + static_cast<size_t>(x)] =
                std::clamp(0.7f * grain + 0.15f * fibre + 0.15f * blotch, 0.0f, 1.0f);
        }
    return paperFromHeight(height);
}

} // namespace easel
