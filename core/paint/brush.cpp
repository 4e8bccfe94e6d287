#include "paint/brush.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace easel {

float falloffWeight(Falloff f, float d) {
    if (!(d >= 0.0f && d <= 1.0f)) return 0.0f;
    switch (f) {
    case Falloff::Constant:
        return 1.0f;
    case Falloff::Linear:
        return 1.0f - d;
    case Falloff::Smooth:
        return 1.0f - d * d * (3.0f - 2.0f * d);
    }
    return 0.0f;
}

float brushValue(const BrushSettings& b, float w, float current, float neighbourMean) {
    float a = b.strength * w;
    float capped = std::min(a, 1.0f);
    float r = current;
    switch (b.mode) {
    case BrushMode::Add:
        r = current + b.value * a;
        break;
    case BrushMode::Subtract:
        r = current - b.value * a;
        break;
    case BrushMode::Set:
        r = current + (b.value - current) * capped;
        break;
    case BrushMode::Smooth:
        r = current + (neighbourMean - current) * capped;
        break;
    case BrushMode::Erase:
        r = current * (1.0f - capped);
        break;
    }
    if (!std::isfinite(r)) return current;
    return std::clamp(r, -kPaintValueLimit, kPaintValueLimit);
}

std::optional<std::string> sanitizeBrush(BrushSettings& b) {
    if (!std::isfinite(b.radius)) return std::string("brush radius is not a finite number");
    if (!std::isfinite(b.strength)) return std::string("brush strength is not a finite number");
    if (!std::isfinite(b.value)) return std::string("brush value is not a finite number");
    if (b.channel.component < 0 || b.channel.component > 2 || static_cast<int>(b.channel.map) < 0 ||
        static_cast<int>(b.channel.map) >= kControlMapCount)
        return std::string("brush channel is out of range");
    b.radius = std::max(b.radius, 0.0f);
    b.strength = std::clamp(b.strength, 0.0f, kMaxStrength);
    b.value = std::clamp(b.value, -kPaintValueLimit, kPaintValueLimit);
    return std::nullopt;
}

namespace {
constexpr std::array<std::string_view, 5> kModes = {"add", "subtract", "set", "smooth", "erase"};
constexpr std::array<std::string_view, 3> kFalloffs = {"smooth", "linear", "constant"};
} // namespace

std::string_view brushModeName(BrushMode m) {
    return kModes[static_cast<size_t>(m)];
}
std::optional<BrushMode> parseBrushMode(std::string_view s) {
    for (size_t i = 0; i < kModes.size(); ++i)
        if (kModes[i] == s) return static_cast<BrushMode>(i);
    return std::nullopt;
}
std::string_view falloffName(Falloff f) {
    return kFalloffs[static_cast<size_t>(f)];
}
std::optional<Falloff> parseFalloff(std::string_view s) {
    for (size_t i = 0; i < kFalloffs.size(); ++i)
        if (kFalloffs[i] == s) return static_cast<Falloff>(i);
    return std::nullopt;
}

} // namespace easel
