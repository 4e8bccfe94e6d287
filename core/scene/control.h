#pragma once
// Control semantics shared by every style: four signed RGB control maps, twelve channels.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace easel {

enum class ControlMap : int { Pigment = 0, Substrate = 1, Edge = 2, Abstraction = 3 };
inline constexpr int kControlMapCount = 4;
inline constexpr int kControlChannelCount = 12;

// One of the twelve scalar control channels: a map and a component (0 = R, 1 = G, 2 = B).
struct ControlChannel {
    ControlMap map = ControlMap::Pigment;
    int component = 0;
    constexpr int index() const { return static_cast<int>(map) * 3 + component; }
    static constexpr ControlChannel fromIndex(int i) { return {static_cast<ControlMap>(i / 3), i % 3}; }
    friend constexpr bool operator==(ControlChannel, ControlChannel) = default;
};

// Canonical names: "pigment.variation", ... "abstraction.blending".
std::string_view controlChannelName(ControlChannel c);
std::optional<ControlChannel> parseControlChannel(std::string_view name);
// The preprocessor stem of a channel: "pigment.density" -> "PIGMENT_DENSITY", "substrate.uInclination"
// -> "SUBSTRATE_U_INCLINATION" (NoiseFX defines NOISE_<stem>_<SPACE>, style passes LIVE_<stem>).
std::string controlDefineStem(ControlChannel c);
// Map names: "pigment", "substrate", "edge", "abstraction".
std::string_view controlMapName(ControlMap m);
std::optional<ControlMap> parseControlMap(std::string_view name);

} // namespace easel
