#include "style/substrate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace easel {
namespace {

// SplitMix64: a small, portable generator (the paper must be the same on every platform).
struct Rng {
    uint64_t state;
    float uniform() {
        state += 0x9e3779b97f4a7c15ull;
        uint64_t z = state;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        z ^= z >> 31;
        return static_cast<float>(static_cast<double>(z >> 40) / 16777216.0);
    }
    float gauss() {
        float u = std::max(uniform(), 1e-7f), v = uniform();
        return std::sqrt(-2.0f * std::log(u)) * std::cos(6.2831853f * v);
    }
};

using Field = std::vector<float>;

size_t index(int x, int y, int n) {
    return static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x);
}

// Periodic Gaussian blur of an n x n field along x or y (wrap-around: the tile stays seamless).
void blur(Field& f, int n, float sigma, bool alongX) {
    if (sigma < 0.3f) return;
    const int r = static_cast<int>(std::ceil(3.0f * sigma));
    std::vector<float> k(static_cast<size_t>(2 * r + 1));
    float sum = 0.0f;
    for (int i = -r; i <= r; ++i)
        sum += k[static_cast<size_t>(i + r)] = std::exp(-0.5f * static_cast<float>(i * i) / (sigma * sigma));
    for (float& v : k) v /= sum;
    Field out(f.size());
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            float a = 0.0f;
            for (int i = -r; i <= r; ++i) {
                int xx = alongX ? ((x + i) % n + n) % n : x, yy = alongX ? y : ((y + i) % n + n) % n;
                a += k[static_cast<size_t>(i + r)] * f[index(xx, yy, n)];
            }
            out[index(x, y, n)] = a;
        }
    f.swap(out);
}

// To zero mean and unit standard deviation.
void standardise(Field& f) {
    double s = 0.0, s2 = 0.0;
    for (float v : f) {
        s += v;
        s2 += static_cast<double>(v) * v;
    }
    double m = s / static_cast<double>(f.size());
    double sd = std::sqrt(std::max(s2 / static_cast<double>(f.size()) - m * m, 1e-12));
    for (float& v : f) v = static_cast<float>((v - m) / sd);
}

struct Octave {
    float sigmaX, sigmaY, weight; // blur in texels (x = along the fibres), relative weight
};

// Sum of standardised octaves of blurred white noise.
Field noiseHeight(const std::vector<Octave>& octaves, int n, Rng& rng) {
    Field h(static_cast<size_t>(n) * static_cast<size_t>(n), 0.0f);
    for (const Octave& o : octaves) {
        Field f(h.size());
        for (float& v : f) v = rng.gauss();
        blur(f, n, o.sigmaX, true);
        blur(f, n, o.sigmaY, false);
        standardise(f);
        for (size_t i = 0; i < f.size(); ++i) h[i] += o.weight * f[i];
    }
    standardise(h);
    return h;
}

// A plain weave: warp (vertical) and weft (horizontal) threads, period 8 texels, alternating over and
// under; each thread is a rounded ridge that bulges between the crossings.
Field weave(int n) {
    const float period = 8.0f, pi = 3.14159265f;
    Field h(static_cast<size_t>(n) * static_cast<size_t>(n));
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            float u = (static_cast<float>(x) + 0.5f) / period, v = (static_cast<float>(y) + 0.5f) / period;
            float fu = u - std::floor(u), fv = v - std::floor(v);
            bool weftOver = ((static_cast<int>(std::floor(u)) + static_cast<int>(std::floor(v))) & 1) == 0;
            float across = weftOver ? std::sin(pi * fv) : std::sin(pi * fu); // the thread's round profile
            float along = weftOver ? std::sin(pi * fu) : std::sin(pi * fv);  // its bulge between crossings
            h[index(x, y, n)] = across * (0.6f + 0.4f * along);
        }
    standardise(h);
    return h;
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

const std::vector<std::string>& paperKindNames() {
    static const std::vector<std::string> names = {"coldPress", "hotPress", "rough", "canvas"};
    return names;
}

PaperKind paperKindFromName(const std::string& name) {
    const auto& names = paperKindNames();
    for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<PaperKind>(i);
    return PaperKind::ColdPress;
}

Image makeProceduralPaper(PaperKind kind, int size, uint32_t seed) {
    size = (std::clamp(size, 8, 4096) + 7) / 8 * 8; // the weave's period divides the tile
    Rng rng{0x5eed0000ull + seed};
    Field h;
    float heightStd = 0.106f;
    switch (kind) {
    case PaperKind::ColdPress: // fitted to a cold-press scan (see the header)
        h = noiseHeight({{1.0f, 0.7f, 0.28f}, {3.0f, 1.2f, 0.6f}, {10.0f, 6.0f, 0.6f}}, size, rng);
        break;
    case PaperKind::HotPress: // pressed smooth: little tooth, faint long fibres, a gentle cockle
        h = noiseHeight({{1.0f, 0.7f, 0.08f}, {5.0f, 1.5f, 0.35f}, {24.0f, 16.0f, 0.8f}}, size, rng);
        heightStd = 0.05f;
        break;
    case PaperKind::Rough: // deep, rounded tooth a few texels across
        h = noiseHeight({{1.2f, 1.0f, 0.25f}, {4.0f, 3.0f, 0.8f}, {12.0f, 9.0f, 0.35f}}, size, rng);
        heightStd = 0.15f;
        break;
    case PaperKind::Canvas: {
        h = weave(size);
        Field grain = noiseHeight({{1.0f, 1.0f, 0.5f}, {6.0f, 6.0f, 0.5f}}, size, rng);
        for (size_t i = 0; i < h.size(); ++i) h[i] = 0.85f * h[i] + 0.35f * grain[i];
        standardise(h);
        heightStd = 0.07f;
        break;
    }
    }
    Image height;
    height.width = height.height = size;
    height.channels = 1;
    height.pixels.resize(h.size());
    for (size_t i = 0; i < h.size(); ++i) height.pixels[i] = std::clamp(0.5f + heightStd * h[i], 0.0f, 1.0f);
    return paperFromHeight(height);
}

PaperStats measurePaper(const Image& p) {
    PaperStats st;
    if (p.width < 2 || p.height < 1 || p.channels < 3) return st;
    double s[3] = {0, 0, 0}, s2[3] = {0, 0, 0}, d = 0.0;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                double v = p.at(x, y, c);
                s[c] += v;
                s2[c] += v * v;
            }
            d += std::abs(p.at((x + 1) % p.width, y, 0) - p.at(x, y, 0));
        }
    const double n = static_cast<double>(p.width) * p.height;
    auto sd = [&](int c) { return std::sqrt(std::max(s2[c] / n - (s[c] / n) * (s[c] / n), 0.0)); };
    st.slopeStdX = sd(0);
    st.slopeStdY = sd(1);
    st.heightStd = sd(2);
    st.meanDSlopeX = d / n;
    return st;
}

PaperPlacement cameraPaperPlacement(const ViewCamera& camera, glm::vec2 targetSize, glm::vec3 anchor) {
    PaperPlacement out;
    const glm::vec4 v = camera.view * glm::vec4(anchor, 1.0f);
    const glm::vec4 c = camera.projection * v;
    const float depth = -v.z;
    if (!(c.w > 0.0f) || (!camera.orthographic && !(depth > 0.0f))) return out;
    const glm::vec2 ndc = glm::vec2(c) / c.w;
    out.anchorPx = (ndc * 0.5f + 0.5f) * targetSize;
    // projection[1][1] = 1 / tan(yfov / 2) (perspective) or 2 / view height (orthographic).
    const float halfHeight = 0.5f * targetSize.y * camera.projection[1][1];
    out.pixelsPerUnit = camera.orthographic ? halfHeight : halfHeight / depth;
    out.valid = std::isfinite(out.anchorPx.x) && std::isfinite(out.anchorPx.y) &&
                std::isfinite(out.pixelsPerUnit) && out.pixelsPerUnit > 0.0f;
    return out;
}

} // namespace easel
