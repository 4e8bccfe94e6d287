#include "scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>

#include <cmath>
#include <limits>

namespace easel {

glm::mat4 Transform::local() const {
    if (useMatrix) return matrix;
    return glm::translate(glm::mat4(1.0f), translation) * glm::toMat4(rotation) *
           glm::scale(glm::mat4(1.0f), scale);
}

std::vector<glm::mat4> Scene::worldMatrices() const {
    std::vector<glm::mat4> world(nodes.size(), glm::mat4(1.0f));
    std::vector<char> visited(nodes.size(), 0);
    struct Item {
        int node;
        glm::mat4 parent;
    };
    std::vector<Item> stack;
    for (int r : roots)
        if (r >= 0 && static_cast<size_t>(r) < nodes.size()) stack.push_back({r, glm::mat4(1.0f)});
    while (!stack.empty()) {
        Item it = stack.back();
        stack.pop_back();
        auto n = static_cast<size_t>(it.node);
        if (visited[n]) continue; // guards against cycles in hand-built scenes
        visited[n] = 1;
        world[n] = it.parent * nodes[n].transform.local();
        for (int c : nodes[n].children)
            if (c >= 0 && static_cast<size_t>(c) < nodes.size()) stack.push_back({c, world[n]});
    }
    return world;
}

std::optional<Scene::Bounds> Scene::bounds() const {
    const auto world = worldMatrices();
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    bool any = false;
    for (size_t n = 0; n < nodes.size(); ++n) {
        const Node& node = nodes[n];
        if (!node.visible || node.mesh < 0 || static_cast<size_t>(node.mesh) >= meshes.size()) continue;
        for (const Primitive& p : meshes[static_cast<size_t>(node.mesh)].primitives) {
            if (p.material >= 0 && static_cast<size_t>(p.material) < materials.size() &&
                materials[static_cast<size_t>(p.material)].kind == MaterialKind::Proxy)
                continue; // proxies are invisible: they do not frame the scene
            for (size_t v = 0; v < p.mesh.n_vertices(); ++v) {
                glm::vec3 w = glm::vec3(world[n] * glm::vec4(p.drawnPosition(v), 1.0f));
                if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z)) continue;
                lo = glm::min(lo, w);
                hi = glm::max(hi, w);
                any = true;
            }
        }
    }
    if (!any) return std::nullopt;
    return Bounds{lo, hi};
}

size_t Scene::triangleCount() const {
    size_t n = 0;
    for (const auto& m : meshes)
        for (const auto& p : m.primitives) n += p.triangleCount();
    return n;
}

size_t Scene::vertexCount() const {
    size_t n = 0;
    for (const auto& m : meshes)
        for (const auto& p : m.primitives) n += p.vertexCount();
    return n;
}

} // namespace easel
