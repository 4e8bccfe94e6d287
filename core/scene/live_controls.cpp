#include "scene/live_controls.h"

#include "scene/scene.h"

#include <cmath>

namespace easel {
namespace {

bool live(float v) {
    return std::isfinite(v) && v != 0.0f;
}

// Marks the channels of map `m` that `v` makes live.
void mark(ControlSet& set, ControlMap m, const glm::vec3& v) {
    for (int c = 0; c < 3; ++c)
        if (live(v[c])) set.set(static_cast<size_t>(ControlChannel{m, c}.index()));
}

bool allOfMap(const ControlSet& set, ControlMap m) {
    for (int c = 0; c < 3; ++c)
        if (!set.test(static_cast<size_t>(ControlChannel{m, c}.index()))) return false;
    return true;
}

} // namespace

ControlSet liveControls(const Scene& scene) {
    ControlSet set;
    for (const Mesh& mesh : scene.meshes)
        for (const Primitive& prim : mesh.primitives)
            for (int mi = 0; mi < kControlMapCount; ++mi) {
                const auto m = static_cast<ControlMap>(mi);
                // Stop scanning a map as soon as its three channels are known to be live.
                for (const glm::vec3& v : prim.painted.values(m)) {
                    mark(set, m, v);
                    if (allOfMap(set, m)) break;
                }
                for (const PaintKey& key : prim.keys.maps[static_cast<size_t>(mi)]) {
                    if (allOfMap(set, m)) break;
                    for (const glm::vec3& v : key.values) mark(set, m, v);
                }
            }
    for (const Material& material : scene.materials)
        for (size_t i = 0; i < material.noise.size(); ++i)
            if (material.noise[i].enabled) set.set(i);
    const Stylization::Controls& ctl = scene.stylization.controls;
    for (size_t i = 0; i < ctl.offset.size(); ++i)
        if (live(ctl.offset[i]) || ctl.noise[i].enabled) set.set(i);
    return set;
}

std::vector<std::string> controlNames(const ControlSet& set) {
    std::vector<std::string> out;
    for (int i = 0; i < kControlChannelCount; ++i)
        if (set.test(static_cast<size_t>(i)))
            out.emplace_back(controlChannelName(ControlChannel::fromIndex(i)));
    return out;
}

} // namespace easel
