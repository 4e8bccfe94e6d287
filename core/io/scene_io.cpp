#include "io/scene_io.h"

#include "io/files.h"
#include "io/gltf/gltf_export.h"
#include "io/gltf/gltf_import.h"
#include "io/mesh/mesh_import.h"
#include "scene/animation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace easel {
namespace {

// A glTF file with an unusual name is still recognised by its content.
bool looksLikeGltf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char head[64] = {};
    in.read(head, sizeof head);
    std::string s(head, static_cast<size_t>(in.gcount()));
    if (s.rfind("glTF", 0) == 0) return true;
    size_t first = s.find_first_not_of(" \t\r\n");
    return first != std::string::npos && s[first] == '{' && s.find("\"asset\"") != std::string::npos;
}

} // namespace

Scene loadScene(const std::string& path) {
    if (path.empty()) throw std::runtime_error("no file name given");
    const std::string ext = lowerExtension(path);
    // A .gltf + .bin save that was killed after it committed is finished first (gltf_export.h).
    if (ext == ".gltf") recoverInterruptedSave(path);
    // Regular files only, before anything opens it: a FIFO would block the open, a device never ends.
    requireRegularFile(path);
    try {
        if (ext == ".gltf" || ext == ".glb") return importGltf(path);
        if (isMeshFormat(path)) return importMeshFile(path);
        if (looksLikeGltf(path)) return importGltf(path);
    } catch (const std::bad_alloc&) {
        throw std::runtime_error(path + ": out of memory while reading");
    }
    throw std::runtime_error(path + ": unsupported file format '" + ext +
                             "' (Easel reads .gltf, .glb, .obj, .ply, .off and .stl)");
}

void saveScene(const Scene& scene, const std::string& path) {
    if (path.empty()) throw std::runtime_error("no file name given");
    exportGltf(scene, path);
}

nlohmann::json sceneInfo(const Scene& scene) {
    using nlohmann::json;
    size_t keyframes = 0;
    json meshes = json::array();
    for (const Mesh& m : scene.meshes) {
        size_t vertices = 0, triangles = 0, meshKeys = 0;
        std::vector<std::string> painted;
        json keyCounts = json::object();
        for (const Primitive& p : m.primitives) {
            vertices += p.vertexCount();
            triangles += p.triangleCount();
            meshKeys += p.keys.keyCount();
            for (int c = 0; c < kControlMapCount; ++c) {
                const ControlMap map = static_cast<ControlMap>(c);
                const std::string name(controlMapName(map));
                if (p.painted.painted(map) &&
                    std::find(painted.begin(), painted.end(), name) == painted.end())
                    painted.push_back(name);
                if (!p.keys.maps[static_cast<size_t>(c)].empty())
                    keyCounts[name] =
                        keyCounts.value(name, size_t{0}) + p.keys.maps[static_cast<size_t>(c)].size();
            }
        }
        keyframes += meshKeys;
        meshes.push_back({{"name", m.name},
                          {"primitives", m.primitives.size()},
                          {"vertices", vertices},
                          {"triangles", triangles},
                          {"paintedChannels", painted},
                          {"keyframes", meshKeys},
                          {"keyframesPerChannel", keyCounts}});
    }
    size_t trackKeys = 0;
    for (const auto& t : scene.paramTracks) trackKeys += t.keys.size();
    auto nodeName = [&](int n) {
        return n >= 0 && static_cast<size_t>(n) < scene.nodes.size()
                   ? json(scene.nodes[static_cast<size_t>(n)].name)
                   : json(nullptr);
    };
    const double fps = scene.timeline.fps > 0.0 ? scene.timeline.fps : 24.0;
    json animations = json::array();
    for (size_t a = 0; a < scene.animations.size(); ++a) {
        const Animation& anim = scene.animations[a];
        json channels = json::array();
        for (const AnimationChannel& c : anim.channels) {
            const bool ok = c.sampler >= 0 && static_cast<size_t>(c.sampler) < anim.samplers.size();
            const AnimationSampler* smp = ok ? &anim.samplers[static_cast<size_t>(c.sampler)] : nullptr;
            channels.push_back({{"node", nodeName(c.node)},
                                {"path", animationPathName(c.path)},
                                {"interpolation", smp ? animationInterpolationName(smp->interpolation) : ""},
                                {"keys", smp ? smp->input.size() : 0}});
        }
        json entry = {{"index", a}, {"name", anim.name}, {"channels", channels}};
        if (auto r = animationTimeRange({anim})) {
            entry["start"] = r->first;
            entry["end"] = r->second;
            // The frames a render of this clip alone covers at the timeline's fps (app/shot.h).
            entry["frames"] = {static_cast<long long>(std::floor(r->first * fps + 1e-6)),
                               static_cast<long long>(std::ceil(r->second * fps - 1e-6))};
        }
        animations.push_back(entry);
    }
    json skins = json::array();
    for (const Skin& sk : scene.skins) {
        json joints = json::array();
        for (int j : sk.joints) joints.push_back(nodeName(j));
        skins.push_back({{"name", sk.name}, {"joints", sk.joints.size()}, {"jointNames", joints}});
    }
    json morphs = json::array();
    for (const Mesh& m : scene.meshes) {
        size_t targets = 0;
        for (const Primitive& p : m.primitives) targets = std::max(targets, p.targets.size());
        if (targets > 0) morphs.push_back({{"mesh", m.name}, {"targets", targets}, {"weights", m.weights}});
    }
    json cameras = json::array();
    for (size_t c = 0; c < scene.cameras.size(); ++c) {
        const Camera& cam = scene.cameras[c];
        json nodes = json::array();
        for (size_t n = 0; n < scene.nodes.size(); ++n)
            if (scene.nodes[n].camera == static_cast<int>(c)) nodes.push_back(scene.nodes[n].name);
        json entry = {{"index", c},         {"name", cam.name},
                      {"nodes", nodes},     {"projection", cam.orthographic ? "orthographic" : "perspective"},
                      {"znear", cam.znear}, {"zfar", cam.zfar}};
        if (cam.orthographic)
            entry["xmag"] = cam.xmag, entry["ymag"] = cam.ymag;
        else
            entry["yfov"] = cam.yfov;
        cameras.push_back(entry);
    }
    return json{{"name", scene.name},
                {"nodes", scene.nodes.size()},
                {"meshes", scene.meshes.size()},
                {"vertices", scene.vertexCount()},
                {"triangles", scene.triangleCount()},
                {"materials", scene.materials.size()},
                {"textures", scene.textures.size()},
                {"lights", scene.lights.size()},
                {"cameras", scene.cameras.size()},
                {"style", scene.stylization.style},
                {"paintKeyframes", keyframes},
                {"paramTracks", scene.paramTracks.size()},
                {"paramKeyframes", trackKeys},
                {"meshList", meshes},
                {"animations", animations},
                {"skins", skins},
                {"morphTargets", morphs},
                {"cameraList", cameras},
                {"timeline",
                 {{"fps", scene.timeline.fps},
                  {"firstFrame", scene.timeline.firstFrame},
                  {"lastFrame", scene.timeline.lastFrame},
                  {"setByFile", scene.timeline.fromFile}}},
                {"warnings", scene.warnings}};
}

} // namespace easel
