#pragma once
// Helpers for GPU tests: render a scene headless and inspect targets.
#include "io/image.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace easel::testing {

inline std::string shaderRoot() {
    return std::string(EASEL_SOURCE_DIR) + "/shaders";
}

inline ViewCamera framedView(const Scene& scene, int w, int h) {
    OrbitCamera orbit = framedCamera(scene);
    float radius = 1.0f;
    if (auto b = scene.bounds()) radius = glm::length(b->max - b->min) * 0.5f;
    return orbit.view(w, h, radius);
}

// Paints every vertex of a node's primitives with `value` in one control map.
inline void paint(Scene& scene, int node, ControlMap map, glm::vec3 value) {
    Mesh& mesh = scene.meshes[static_cast<size_t>(scene.nodes[static_cast<size_t>(node)].mesh)];
    for (Primitive& prim : mesh.primitives) {
        auto& values = prim.painted.ensure(map, prim.vertexCount());
        std::fill(values.begin(), values.end(), value);
    }
}

// A straight-on view (no yaw or pitch) that fits the scene's width, so side-by-side objects fill the frame.
inline ViewCamera frontView(const Scene& scene, int w, int h) {
    auto b = scene.bounds();
    glm::vec3 lo = b ? b->min : glm::vec3(-1.0f), hi = b ? b->max : glm::vec3(1.0f);
    OrbitCamera orbit;
    orbit.target = 0.5f * (lo + hi);
    orbit.yaw = 0.0f;
    orbit.pitch = 0.0f;
    float aspect = static_cast<float>(w) / static_cast<float>(h);
    float tanHalfY = std::tan(0.5f * orbit.yfov), tanHalfX = tanHalfY * aspect;
    glm::vec3 half = 0.5f * (hi - lo);
    orbit.distance = std::max(half.x * 1.08f / tanHalfX, half.y * 1.08f / tanHalfY) + half.z;
    return orbit.view(w, h, glm::length(half));
}

inline float lumaOf(glm::vec3 c) {
    return glm::dot(c, glm::vec3(0.241f, 0.691f, 0.068f));
}

// EASEL_TEST_DUMP=dir writes the images a test looks at (for judging the look by eye), alpha made opaque.
inline void dumpImage(const Image& img, const std::string& name) {
    if (const char* dir = std::getenv("EASEL_TEST_DUMP")) {
        Image rgb = img;
        if (rgb.channels > 3)
            for (size_t i = 3; i < rgb.pixels.size(); i += static_cast<size_t>(rgb.channels))
                rgb.pixels[i] = 1.0f;
        writeImage(std::string(dir) + "/" + name + ".png", rgb);
    }
}

inline bool allFinite(const Image& img) {
    for (float v : img.pixels)
        if (!std::isfinite(v)) return false;
    return true;
}

// Mean absolute difference over every channel value of two images of the same size.
inline double meanAbsDifference(const Image& a, const Image& b) {
    if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return 1.0;
    double diff = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i) diff += std::abs(a.pixels[i] - b.pixels[i]);
    return diff / static_cast<double>(a.pixels.size());
}

inline glm::vec4 pixel(const Image& img, int x, int y) {
    return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2), img.channels > 3 ? img.at(x, y, 3) : 1.0f};
}

} // namespace easel::testing
