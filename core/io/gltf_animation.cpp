#include "io/gltf_animation.h"

#include "io/gltf_accessor.h"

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

size_t componentBytes(int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

// The bytes of a buffer view, checked against its buffer.
const unsigned char* viewBytes(const tinygltf::Model& m, int index, const std::string& where, size_t& length,
                               size_t& stride) {
    if (index < 0 || static_cast<size_t>(index) >= m.bufferViews.size())
        fail(where + ": buffer view " + std::to_string(index) + " does not exist");
    const auto& v = m.bufferViews[static_cast<size_t>(index)];
    if (v.buffer < 0 || static_cast<size_t>(v.buffer) >= m.buffers.size())
        fail(at("bufferViews", static_cast<size_t>(index)) + ": buffer " + std::to_string(v.buffer) +
             " does not exist");
    const auto& b = m.buffers[static_cast<size_t>(v.buffer)];
    if (v.byteOffset + v.byteLength > b.data.size())
        fail(at("bufferViews", static_cast<size_t>(index)) + ": lies outside buffer " +
             std::to_string(v.buffer) + " (missing or truncated buffer?)");
    length = v.byteLength;
    stride = v.byteStride;
    return b.data.data() + v.byteOffset;
}

// A float accessor of `components` per element; integer types only when normalised and `allowInts`.
std::vector<float> readFloats(const tinygltf::Model& m, int index, int components, bool allowInts,
                              const std::string& what) {
    if (index < 0 || static_cast<size_t>(index) >= m.accessors.size())
        fail(what + ": accessor " + std::to_string(index) + " does not exist (" +
             std::to_string(m.accessors.size()) + " accessors)");
    const auto& a = m.accessors[static_cast<size_t>(index)];
    const std::string where = what + " (" + at("accessors", static_cast<size_t>(index)) + ")";
    const int n = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    if (n != components)
        fail(where + ": wrong accessor type (" + std::to_string(n) + " components, expected " +
             std::to_string(components) + ")");
    const size_t cs = componentBytes(a.componentType);
    if (cs == 0) fail(where + ": wrong component type " + std::to_string(a.componentType));
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && (!allowInts || !a.normalized))
        fail(where + ": component type must be FLOAT" +
             std::string(allowInts ? " or normalized integers" : ""));
    const size_t elem = cs * static_cast<size_t>(n);
    std::vector<float> out(a.count * static_cast<size_t>(n), 0.0f);
    auto decode = [&](const unsigned char* src, size_t i) {
        for (int c = 0; c < n; ++c)
            out[i * static_cast<size_t>(n) + static_cast<size_t>(c)] =
                gltfread::decodeComponent(src + static_cast<size_t>(c) * cs, a.componentType);
    };
    if (a.bufferView >= 0) {
        size_t length = 0, stride = 0;
        const unsigned char* base = viewBytes(m, a.bufferView, where, length, stride);
        if (stride == 0) stride = elem;
        if (stride < elem) fail(where + ": byteStride is smaller than an element");
        if (a.count > 0 && a.byteOffset + stride * (a.count - 1) + elem > length)
            fail(where + ": " + std::to_string(a.count) + " elements do not fit in buffer view " +
                 std::to_string(a.bufferView));
        for (size_t i = 0; i < a.count; ++i) decode(base + a.byteOffset + i * stride, i);
    }
    if (a.sparse.isSparse) {
        const size_t count = static_cast<size_t>(a.sparse.count);
        size_t ilen = 0, istride = 0, vlen = 0, vstride = 0;
        const unsigned char* ib =
            viewBytes(m, a.sparse.indices.bufferView, where + " sparse indices", ilen, istride);
        const unsigned char* vb =
            viewBytes(m, a.sparse.values.bufferView, where + " sparse values", vlen, vstride);
        const size_t isz = componentBytes(a.sparse.indices.componentType);
        const bool unsignedIndex = a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                   a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                                   a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        const size_t indexBytes =
            a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT ? 4 : isz;
        if (!unsignedIndex || indexBytes == 0) fail(where + ": sparse indices have a wrong component type");
        if (static_cast<size_t>(a.sparse.indices.byteOffset) + count * indexBytes > ilen ||
            static_cast<size_t>(a.sparse.values.byteOffset) + count * elem > vlen)
            fail(where + ": sparse data does not fit in its buffer views");
        for (size_t k = 0; k < count; ++k) {
            const unsigned char* ip = ib + a.sparse.indices.byteOffset + k * indexBytes;
            uint32_t target = 0;
            if (indexBytes == 1)
                target = *ip;
            else if (indexBytes == 2) {
                uint16_t v;
                std::memcpy(&v, ip, 2);
                target = v;
            } else
                std::memcpy(&target, ip, 4);
            if (target >= a.count)
                fail(where + ": sparse index " + std::to_string(target) + " is out of range (" +
                     std::to_string(a.count) + " elements)");
            decode(vb + a.sparse.values.byteOffset + k * elem, target);
        }
    }
    for (size_t i = 0; i < out.size(); ++i)
        if (!std::isfinite(out[i]))
            fail(where + ": element " + std::to_string(i / static_cast<size_t>(n)) +
                 " is not a finite number");
    return out;
}

} // namespace

void importAnimations(const tinygltf::Model& model, Scene& scene) {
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
                s.input = readFloats(model, gs.input, 1, false, sp + "/input");
                // Weights are a SCALAR accessor holding every target's weight per key.
                s.output = readFloats(model, gs.output, weights ? 1 : animationComponents(*path),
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
