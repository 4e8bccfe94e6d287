#pragma once
// Shared by the fuzz harnesses: what counts as a finding. A parser may refuse its input only with
// std::runtime_error (the one-line "<file>: <where>: <problem>" message); any other exception (a raw
// library error such as nlohmann's type_error, std::out_of_range, std::length_error) is reported and
// aborts, so libFuzzer keeps the input. Crashes, sanitizer reports, hangs (-timeout) and memory blow-ups
// (-rss_limit_mb, -malloc_limit_mb) are libFuzzer's.
#include "scene/deform.h"
#include "scene/primitives.h"
#include "scene/scene.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unistd.h>

namespace easel::fuzz {

template <class F> void expectCleanRefusal(F&& f) {
    try {
        f();
    } catch (const std::runtime_error&) {
        // A clean refusal.
    } catch (const std::exception& e) {
        std::fprintf(stderr, "easel fuzz: a refusal that is not std::runtime_error: %s\n", e.what());
        std::abort();
    } catch (...) {
        std::fprintf(stderr, "easel fuzz: a non-std exception escaped\n");
        std::abort();
    }
}

inline std::string_view asText(const uint8_t* data, size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// A private folder for harnesses whose parser reads files (glTF): removed at exit. The path lives on the
// heap and is never freed, so that the exit handler can still read it after static destructors ran.
inline const std::string& scratchDir() {
    static const std::string* dir = [] {
        namespace fs = std::filesystem;
        fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
        auto* d = new std::string((base / ("easel-fuzz-" + std::to_string(::getpid()))).string());
        fs::create_directories(*d);
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(scratchDir(), ec);
        });
        return d;
    }();
    return *dir;
}

inline std::string writeScratch(const std::string& name, const uint8_t* data, size_t size) {
    const std::string path = scratchDir() + "/" + name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

// The small scene the seeds are made from (make_seeds.cpp) and the glTF harnesses keep beside their input
// (seed.bin, so that a mutated seed.gltf still finds its buffer).
inline Scene seedScene() {
    Scene s;
    s.name = "seed";
    addObject(s, "box", makeBox(glm::vec3(1.0f)), glm::vec3(0.8f, 0.3f, 0.2f), glm::vec3(0.0f));
    addProxy(s, "lens", makePlane(1.0f, 1.0f, 2), glm::vec3(0.0f, 1.0f, 0.0f));
    s.stylization.style = "watercolor";
    ParamTrack t;
    t.target = "style";
    t.param = "bleedingRadius";
    t.keys.push_back({0.0, ParamValue(4.0), Interpolation::Linear});
    t.keys.push_back({1.0, ParamValue(12.0), Interpolation::Step});
    s.paramTracks.push_back(t);
    return s;
}

// A skinned and morphed seed: a box whose top vertices follow a second joint, a morph target on its
// vertices, a weights animation and a rotation of the joint (skins, JOINTS_0 / WEIGHTS_0, targets).
inline Scene deformSeedScene() {
    Scene s = seedScene();
    Primitive& p = s.meshes[0].primitives[0];
    const size_t n = p.vertexCount();
    p.joints.assign(n, glm::u16vec4(0));
    p.jointWeights.assign(n, glm::vec4(1, 0, 0, 0));
    MorphTarget t;
    t.positions.assign(n, glm::vec3(0.0f));
    for (size_t v = 0; v < n; ++v)
        if (p.drawnPosition(v).y > 0.0f) p.joints[v] = {1, 0, 0, 0}, t.positions[v] = {0.0f, 0.5f, 0.0f};
    p.targets.push_back(t);
    s.meshes[0].weights = {0.25f};
    const int joint0 = addSkin(s, 0, 2);
    s.skins[0].hasInverseBindMatrices = true;
    Animation a;
    AnimationSampler w, r;
    w.input = r.input = {0.0f, 1.0f};
    w.output = {0.0f, 1.0f};
    r.output = {0, 0, 0, 1, 0, 0, 0.3826834f, 0.9238795f};
    a.samplers = {w, r};
    a.channels.push_back({0, 0, AnimationPath::Weights});
    a.channels.push_back({1, joint0 + 1, AnimationPath::Rotation});
    s.animations.push_back(a);
    return s;
}

} // namespace easel::fuzz
