#pragma once
// Helpers for the material and proxy GPU tests: an explicit camera, painted values from a function of the
// object position, variant counting.
#include "gpu/shader_library.h"
#include "scene/camera_view.h"
#include "scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <functional>
#include <string>

namespace easel::testing {

inline ViewCamera lookAtCamera(int w, int h, glm::vec3 eye, glm::vec3 centre, glm::vec3 up) {
    ViewCamera c;
    c.width = w;
    c.height = h;
    c.yfov = 0.9f;
    c.znear = 0.1f;
    c.zfar = 50.0f;
    c.view = glm::lookAt(eye, centre, up);
    c.projection = glm::perspective(c.yfov, static_cast<float>(w) / static_cast<float>(h), c.znear, c.zfar);
    return c;
}

// World-space ray through the centre of image pixel (x, y) (row 0 at the top, as readTarget returns).
inline void pixelRay(const ViewCamera& c, int x, int y, glm::vec3& origin, glm::vec3& dir) {
    glm::mat4 inv = glm::inverse(c.projection * c.view);
    float nx = 2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(c.width) - 1.0f;
    float ny = 1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(c.height);
    glm::vec4 a = inv * glm::vec4(nx, ny, -1.0f, 1.0f), b = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
    origin = glm::vec3(a) / a.w;
    dir = glm::normalize(glm::vec3(b) / b.w - origin);
}

// Paints every control map of a primitive with f(map, object position).
inline void paintAll(Primitive& p, const std::function<glm::vec3(int, glm::vec3)>& f) {
    for (int m = 0; m < kControlMapCount; ++m) {
        auto& values = p.painted.ensure(static_cast<ControlMap>(m), p.vertexCount());
        for (size_t v = 0; v < p.vertexCount(); ++v) {
            auto pt = p.mesh.point(TriMesh::VertexHandle(static_cast<int>(v)));
            values[v] = f(m, glm::vec3(pt[0], pt[1], pt[2]));
        }
    }
}

// Compiled material variants (programs of shaders/materials/ for the scene, shadow pass excluded).
inline std::vector<std::string> materialVariants(const gpu::ShaderLibrary& shaders) {
    std::vector<std::string> out;
    for (const auto& n : shaders.variantNames())
        if (n.rfind("materials/", 0) == 0 && n.rfind("materials/shadow", 0) != 0) out.push_back(n);
    return out;
}

inline Material& materialOf(Scene& s, int node) {
    const Primitive& p = s.meshes[static_cast<size_t>(s.nodes[static_cast<size_t>(node)].mesh)].primitives[0];
    return s.materials[static_cast<size_t>(p.material)];
}

inline Primitive& primitiveOf(Scene& s, int node) {
    return s.meshes[static_cast<size_t>(s.nodes[static_cast<size_t>(node)].mesh)].primitives[0];
}

} // namespace easel::testing
