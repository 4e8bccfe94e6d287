#pragma once
// Helpers for GPU tests: render a scene headless and inspect targets.
#include "io/image.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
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

inline bool allFinite(const Image& img) {
    for (float v : img.pixels)
        if (!std::isfinite(v)) return false;
    return true;
}

inline glm::vec4 pixel(const Image& img, int x, int y) {
    return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2), img.channels > 3 ? img.at(x, y, 3) : 1.0f};
}

} // namespace easel::testing
