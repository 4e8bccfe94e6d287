#include "aov.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace easel::app {
namespace {

int channelCount(TargetFormat f) {
    switch (f) {
    case TargetFormat::R16F:
    case TargetFormat::Depth32F:
        return 1;
    case TargetFormat::RG16F:
        return 2;
    default:
        return 4;
    }
}

// 16 bits or fewer per channel: half floats hold them exactly enough.
bool halfSuffices(TargetFormat f) {
    return f != TargetFormat::RGBA32F && f != TargetFormat::Depth32F;
}

// Each delivered pixel's footprint [d * n / m, (d + 1) * n / m) over the source's n pixels, as (pixel,
// weight) pairs whose weights sum to 1.
std::vector<std::vector<std::pair<int, float>>> footprints(int n, int m) {
    std::vector<std::vector<std::pair<int, float>>> out(static_cast<size_t>(m));
    const double scale = static_cast<double>(n) / static_cast<double>(m);
    for (int d = 0; d < m; ++d) {
        const double a = d * scale, b = (d + 1) * scale;
        auto& f = out[static_cast<size_t>(d)];
        for (int s = static_cast<int>(std::floor(a)); s < static_cast<int>(std::ceil(b)) && s < n; ++s) {
            const double w = std::min<double>(b, s + 1) - std::max<double>(a, s);
            if (w > 1e-12) f.emplace_back(s, static_cast<float>(w / (b - a)));
        }
        if (f.empty()) f.emplace_back(std::clamp(static_cast<int>(a), 0, n - 1), 1.0f);
    }
    return out;
}

int nearestIndex(int d, int n, int m) {
    return std::clamp(static_cast<int>(std::floor((d + 0.5) * n / m)), 0, n - 1);
}

} // namespace

const render::TargetInfo* targetInfo(const render::PassGraph& graph, const std::string& name) {
    for (const auto& t : graph.targets())
        if (t.name == name) return &t;
    return nullptr;
}

std::vector<std::string> aovTargets(const render::PassGraph& graph, const std::string& first,
                                    const std::vector<std::string>& requested) {
    std::vector<std::string> out{first};
    auto add = [&](const std::string& n) {
        for (const auto& o : out)
            if (o == n) return;
        out.push_back(n);
    };
    for (const auto& r : requested) {
        if (r == "all") {
            for (const auto& t : graph.targets())
                if (t.size != TargetSize::Fixed) add(t.name);
            continue;
        }
        const render::TargetInfo* t = targetInfo(graph, r);
        if (!t) {
            std::string names;
            for (const auto& g : graph.targets())
                if (g.size != TargetSize::Fixed) names += (names.empty() ? "" : ", ") + g.name;
            throw std::runtime_error("--aov: no target '" + r + "' (available: " + names + ", all)");
        }
        if (t->size == TargetSize::Fixed)
            throw std::runtime_error(
                "--aov: '" + r + "' is a " + std::to_string(t->extent.width) + "x" +
                std::to_string(t->extent.height) +
                " lookup texture, not an image of the frame (write it alone with --target)");
        add(r);
    }
    return out;
}

Image resampleTarget(const Image& src, int w, int h, TargetKind kind) {
    if ((src.width == w && src.height == h) || src.width <= 0 || src.height <= 0 || w <= 0 || h <= 0)
        return src;
    const int ch = src.channels;
    const size_t C = static_cast<size_t>(ch);
    Image out;
    out.width = w;
    out.height = h;
    out.channels = ch;
    out.pixels.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * C, 0.0f);
    auto px = [&](const Image& im, int x, int y) {
        return &im.pixels[(static_cast<size_t>(y) * static_cast<size_t>(im.width) + static_cast<size_t>(x)) *
                          C];
    };
    auto dst = [&](int x, int y) {
        return &out.pixels[(static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * C];
    };
    switch (kind) {
    case TargetKind::Colour:
    case TargetKind::Data: {
        // Separable box filter over each footprint: exactly the area average.
        const auto fx = footprints(src.width, w), fy = footprints(src.height, h);
        Image rows;
        rows.width = w;
        rows.height = src.height;
        rows.channels = ch;
        rows.pixels.assign(static_cast<size_t>(w) * static_cast<size_t>(src.height) * C, 0.0f);
        for (int y = 0; y < src.height; ++y)
            for (int x = 0; x < w; ++x) {
                float* o =
                    &rows.pixels[(static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) *
                                 C];
                for (const auto& [s, wt] : fx[static_cast<size_t>(x)]) {
                    const float* p = px(src, s, y);
                    for (size_t c = 0; c < C; ++c) o[c] += p[c] * wt;
                }
            }
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                float* o = dst(x, y);
                for (const auto& [s, wt] : fy[static_cast<size_t>(y)]) {
                    const float* p = px(rows, x, s);
                    for (size_t c = 0; c < C; ++c) o[c] += p[c] * wt;
                }
            }
        break;
    }
    case TargetKind::Depth: {
        // The nearest surface over the footprint (a NaN stays visible, as computed).
        const auto fx = footprints(src.width, w), fy = footprints(src.height, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                float* o = dst(x, y);
                for (size_t c = 0; c < C; ++c) o[c] = INFINITY;
                for (const auto& [sy, wy] : fy[static_cast<size_t>(y)])
                    for (const auto& [sx, wx] : fx[static_cast<size_t>(x)]) {
                        const float* p = px(src, sx, sy);
                        for (size_t c = 0; c < C; ++c)
                            o[c] = std::isnan(p[c]) || std::isnan(o[c]) ? NAN : std::min(o[c], p[c]);
                    }
            }
        break;
    }
    case TargetKind::Control:
    case TargetKind::Motion: {
        const float sx = static_cast<float>(w) / static_cast<float>(src.width);
        const float sy = static_cast<float>(h) / static_cast<float>(src.height);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const float* p = px(src, nearestIndex(x, src.width, w), nearestIndex(y, src.height, h));
                float* o = dst(x, y);
                std::copy(p, p + C, o);
                if (kind == TargetKind::Motion && C >= 2) o[0] *= sx, o[1] *= sy;
            }
        break;
    }
    }
    return out;
}

Image cameraDepth(const Image& hardwareDepth, const glm::mat4& projection) {
    Image z;
    z.width = hardwareDepth.width;
    z.height = hardwareDepth.height;
    z.channels = 1;
    const size_t n = static_cast<size_t>(z.width) * static_cast<size_t>(z.height);
    z.pixels.resize(n);
    const glm::mat4 inv = glm::inverse(projection);
    const size_t C = static_cast<size_t>(std::max(hardwareDepth.channels, 1));
    for (size_t i = 0; i < n; ++i) {
        const float d = hardwareDepth.pixels[i * C];
        float v = kBackgroundZ;
        if (d < 1.0f) {
            const glm::vec4 p = inv * glm::vec4(0.0f, 0.0f, 2.0f * d - 1.0f, 1.0f);
            const float dist = -p.z / p.w;
            if (std::isfinite(dist) && dist > 0.0f) v = dist;
        }
        z.pixels[i] = v;
    }
    return z;
}

Image deliveredTarget(const render::Renderer& renderer, const std::string& name) {
    const render::TargetInfo* t = targetInfo(renderer.graph(), name);
    Image img = renderer.readTarget(name);
    if (!t || t->size == TargetSize::Fixed) return img;
    const render::Extent out = renderer.graph().outputExtent();
    return resampleTarget(img, out.width, out.height, t->kind);
}

AovFrame readAovFrame(const render::Renderer& renderer, const std::vector<std::string>& targets) {
    AovFrame frame;
    for (const auto& name : targets) {
        const render::TargetInfo* t = targetInfo(renderer.graph(), name);
        if (!t) throw std::runtime_error("no render target '" + name + "'");
        frame.layers.push_back({name, t->format, t->kind, deliveredTarget(renderer, name)});
    }
    if (renderer.graph().has("depth") && renderer.holds("depth"))
        frame.z = cameraDepth(deliveredTarget(renderer, "depth"), renderer.camera().projection);
    return frame;
}

void writeAovExr(const std::string& path, const AovFrame& frame, const ColourTransform& colour,
                 const FileMetadata& meta) {
    if (frame.layers.empty()) throw std::runtime_error(path + ": no targets to write");
    static const char* suffix[4] = {"R", "G", "B", "A"};
    std::vector<ExrPart> parts;
    for (size_t l = 0; l < frame.layers.size(); ++l) {
        const AovLayer& layer = frame.layers[l];
        const bool first = l == 0;
        const int n = channelCount(layer.format);
        const bool addZ = first && !frame.z.pixels.empty() && frame.z.width == layer.image.width &&
                          frame.z.height == layer.image.height;
        Image img = layer.image;
        if (layer.kind == TargetKind::Colour) colour.apply(img);
        ExrPart part;
        part.name = first ? "rgba" : layer.name;
        part.width = img.width;
        part.height = img.height;
        for (int c = 0; c < n; ++c) {
            part.channels.push_back(first ? std::string(suffix[c]) : layer.name + "." + suffix[c]);
            part.half.push_back(halfSuffices(layer.format));
        }
        if (addZ) part.channels.push_back("Z"), part.half.push_back(false);
        const size_t stride = part.channels.size();
        const size_t count = static_cast<size_t>(img.width) * static_cast<size_t>(img.height);
        part.pixels.resize(count * stride);
        for (size_t i = 0; i < count; ++i) {
            // As computed: a non-finite value stays visible in the file.
            for (int c = 0; c < n; ++c)
                part.pixels[i * stride + static_cast<size_t>(c)] =
                    img.pixels[i * static_cast<size_t>(img.channels) + static_cast<size_t>(c)];
            if (addZ) part.pixels[i * stride + stride - 1] = frame.z.pixels[i];
        }
        parts.push_back(std::move(part));
    }
    writeExrParts(path, parts, meta);
}

} // namespace easel::app
