#pragma once
// Which control channels can be non-zero anywhere in a frame of a scene ("live"). A style pass computes a
// channel's effect only where the channel is live (PassDecl::controls): where it is not, the value is 0 in
// every pixel, so the pass's program leaves that code out, or the pass is skipped. GL-free.
#include "scene/control.h"

#include <bitset>
#include <string>
#include <vector>

namespace easel {

struct Scene;

using ControlSet = std::bitset<kControlChannelCount>; // bit ControlChannel::index()

// A channel is live when any mesh holds a finite non-zero painted value in it (now or at any key), any
// material's NoiseFX drives it, or the scene-wide controls (a style preset's "controls") offset it or
// drive it by noise. Proxies are meshes with materials, so they count through the same two sources.
// Conservative: a value on a hidden node or on a material no primitive uses still counts. Non-finite
// values do not (the scene pass writes them as 0).
ControlSet liveControls(const Scene& scene);

// The canonical names of the channels in `set`, in channel order ("edge.intensity", ...).
std::vector<std::string> controlNames(const ControlSet& set);

} // namespace easel
