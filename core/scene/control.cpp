#include "scene/control.h"

#include <cctype>

namespace easel {
namespace {
constexpr std::array<std::string_view, kControlChannelCount> kChannelNames = {
    "pigment.variation",      "pigment.application",    "pigment.density",   "substrate.distortion",
    "substrate.uInclination", "substrate.vInclination", "edge.intensity",    "edge.width",
    "edge.transition",        "abstraction.detail",     "abstraction.shape", "abstraction.blending"};
constexpr std::array<std::string_view, kControlMapCount> kMapNames = {"pigment", "substrate", "edge",
                                                                      "abstraction"};
} // namespace

std::string_view controlChannelName(ControlChannel c) {
    return kChannelNames[static_cast<size_t>(c.index())];
}

std::optional<ControlChannel> parseControlChannel(std::string_view name) {
    for (int i = 0; i < kControlChannelCount; ++i)
        if (kChannelNames[static_cast<size_t>(i)] == name) return ControlChannel::fromIndex(i);
    return std::nullopt;
}

std::string controlDefineStem(ControlChannel c) {
    std::string_view n = controlChannelName(c);
    std::string out;
    for (char ch : n) {
        if (ch == '.')
            out += '_';
        else if (std::isupper(static_cast<unsigned char>(ch))) {
            out += '_';
            out += ch;
        } else
            out += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    }
    return out;
}

std::string_view controlMapName(ControlMap m) {
    return kMapNames[static_cast<size_t>(m)];
}

std::optional<ControlMap> parseControlMap(std::string_view name) {
    for (int i = 0; i < kControlMapCount; ++i)
        if (kMapNames[static_cast<size_t>(i)] == name) return static_cast<ControlMap>(i);
    return std::nullopt;
}

} // namespace easel
