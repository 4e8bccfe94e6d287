#include "io/gltf/gltf_animation.h"

#include "io/gltf/gltf_accessor.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace easel {
namespace {

[[noreturn]] void fail(const std::string& message) {
    throw std::runtime_error(message);
}

std::string at(const char* collection, size_t i) {
    return std::string("/") + collection + "/" + std::to_string(i);
}

// A sampler's accessor through the importer's one checked reader (io/gltf/gltf_accessor.h), the same
// path as mesh, skin and morph-target accessors: every range is proven to lie inside the buffer view and
// the buffer, in 64-bit arithmetic, before anything is allocated or read. FLOAT components, or normalised
// integers where glTF allows them (rotations and morph weights).
std::vector<float> readFloats(const gltfread::AccessorReader& reader, int index, int components,
                              bool allowInts, const std::string& what) {
    std::vector<int> allowed = {TINYGLTF_COMPONENT_TYPE_FLOAT};
    if (allowInts)
        allowed.insert(allowed.end(),
                       {TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                        TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT});
    int got = 0;
    return reader.floats(index, {components}, allowed, what, got);
}

} // namespace

void importAnimations(const tinygltf::Model& model, Scene& scene) {
    const gltfread::AccessorReader reader(model);
    for (size_t ai = 0; ai < model.animations.size(); ++ai) {
        const tinygltf::Animation& ga = model.animations[ai];
        const std::string ap = at("animations", ai);
        Animation anim;
        anim.name = ga.name;
        // Samplers are read lazily: only those a supported channel uses, each once, under a new index.
        std::vector<int> samplerIndex(ga.samplers.size(), -1);
        std::vector<AnimationPath> samplerPath(ga.samplers.size(), AnimationPath::Translation);
        for (size_t ci = 0; ci < ga.channels.size(); ++ci) {
            const tinygltf::AnimationChannel& gc = ga.channels[ci];
            const std::string cp = ap + "/channels/" + std::to_string(ci);
            if (gc.sampler < 0 || static_cast<size_t>(gc.sampler) >= ga.samplers.size())
                fail(cp + "/sampler: sampler " + std::to_string(gc.sampler) + " does not exist (" +
                     std::to_string(ga.samplers.size()) + " samplers)");
            if (gc.target_node < 0) continue; // a channel without a node is ignored (glTF allows it)
            if (static_cast<size_t>(gc.target_node) >= scene.nodes.size())
                fail(cp + "/target/node: node " + std::to_string(gc.target_node) + " does not exist (" +
                     std::to_string(scene.nodes.size()) + " nodes)");
            auto path = parseAnimationPath(gc.target_path);
            if (!path) {
                scene.warnings.push_back(cp + ": path '" + gc.target_path +
                                         "' is not animated (channel skipped)");
                continue;
            }
            const bool weights = *path == AnimationPath::Weights;
            const size_t targets = weights ? nodeMorphTargets(scene, gc.target_node) : 0;
            if (weights && targets == 0)
                fail(cp + "/target/node: node " + std::to_string(gc.target_node) +
                     " has no mesh with morph targets (a weights channel needs them)");
            if (!weights && scene.nodes[static_cast<size_t>(gc.target_node)].transform.useMatrix)
                fail(cp + "/target/node: node " + std::to_string(gc.target_node) +
                     " has a matrix; glTF animates only nodes with TRS");
            const size_t si = static_cast<size_t>(gc.sampler);
            if (samplerIndex[si] >= 0 && samplerPath[si] != *path)
                fail(cp + "/sampler: sampler " + std::to_string(si) + " drives both " +
                     animationPathName(samplerPath[si]) + " and " + animationPathName(*path));
            if (samplerIndex[si] < 0) {
                const tinygltf::AnimationSampler& gs = ga.samplers[si];
                const std::string sp = ap + "/samplers/" + std::to_string(si);
                AnimationSampler s;
                auto interp = parseAnimationInterpolation(gs.interpolation);
                if (!interp)
                    fail(sp + "/interpolation: unknown interpolation '" + gs.interpolation +
                         "' (STEP, LINEAR or CUBICSPLINE)");
                s.interpolation = *interp;
                s.input = readFloats(reader, gs.input, 1, false, sp + "/input");
                // Weights are a SCALAR accessor holding every target's weight per key.
                s.output = readFloats(reader, gs.output, weights ? 1 : animationComponents(*path),
                                      *path == AnimationPath::Rotation || weights, sp + "/output");
                if (auto err = checkAnimationSampler(s, *path, targets)) fail(sp + ": " + *err);
                samplerIndex[si] = static_cast<int>(anim.samplers.size());
                samplerPath[si] = *path;
                anim.samplers.push_back(std::move(s));
            } else if (weights) { // a sampler shared by weights channels of meshes with other target counts
                if (auto err = checkAnimationSampler(anim.samplers[static_cast<size_t>(samplerIndex[si])],
                                                     *path, targets))
                    fail(ap + "/samplers/" + std::to_string(si) + ": " + *err + " (for " + cp + ")");
            }
            anim.channels.push_back({samplerIndex[si], gc.target_node, *path});
        }
        if (!anim.channels.empty()) scene.animations.push_back(std::move(anim));
    }
}

nlohmann::json exportAnimations(const Scene& scene, const AddFloatAccessor& addAccessor) {
    nlohmann::json out = nlohmann::json::array();
    for (const Animation& a : scene.animations) {
        // Channels on nodes that no longer exist (or a sampler that is not valid) are left out, and so are
        // the samplers only they used.
        nlohmann::json channels = nlohmann::json::array(), samplers = nlohmann::json::array();
        std::vector<int> written(a.samplers.size(), -1);
        for (const AnimationChannel& c : a.channels) {
            if (c.node < 0 || static_cast<size_t>(c.node) >= scene.nodes.size()) continue;
            if (c.sampler < 0 || static_cast<size_t>(c.sampler) >= a.samplers.size()) continue;
            const AnimationSampler& s = a.samplers[static_cast<size_t>(c.sampler)];
            const bool weights = c.path == AnimationPath::Weights;
            if (checkAnimationSampler(s, c.path, weights ? nodeMorphTargets(scene, c.node) : 0)) continue;
            int& w = written[static_cast<size_t>(c.sampler)];
            if (w < 0) {
                int input = addAccessor(s.input, 1, true);
                int output = addAccessor(s.output, weights ? 1 : animationComponents(c.path), false);
                samplers.push_back({{"input", input},
                                    {"output", output},
                                    {"interpolation", animationInterpolationName(s.interpolation)}});
                w = static_cast<int>(samplers.size() - 1);
            }
            channels.push_back(
                {{"sampler", w}, {"target", {{"node", c.node}, {"path", animationPathName(c.path)}}}});
        }
        if (channels.empty()) continue;
        nlohmann::json j = {{"channels", channels}, {"samplers", samplers}};
        if (!a.name.empty()) j["name"] = a.name;
        out.push_back(j);
    }
    return out;
}

} // namespace easel
