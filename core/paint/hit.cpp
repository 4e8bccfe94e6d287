#include "paint/hit.h"

#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace easel {

bool isProxy(const Scene& scene, const Primitive& prim) {
    return prim.material >= 0 && static_cast<size_t>(prim.material) < scene.materials.size() &&
           scene.materials[static_cast<size_t>(prim.material)].kind == MaterialKind::Proxy;
}

namespace {
bool finite3(const glm::vec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

bool matrixUsable(const glm::mat4& m) {
    float det = glm::determinant(m);
    return std::isfinite(det) && det != 0.0f;
}
} // namespace

std::optional<SceneHit> hitTest(const Scene& scene, SceneIndex& index, const Ray& ray,
                                const HitOptions& opt) {
    if (!finite3(ray.origin) || !finite3(ray.direction) || glm::dot(ray.direction, ray.direction) <= 0.0f)
        return std::nullopt;
    const glm::vec3 dirW = glm::normalize(ray.direction);
    const auto world = scene.worldMatrices();
    std::optional<SceneHit> best;
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
        const Node& node = scene.nodes[n];
        if (!node.visible || node.mesh < 0 || static_cast<size_t>(node.mesh) >= scene.meshes.size()) continue;
        if (!opt.onlyNodes.empty() &&
            std::find(opt.onlyNodes.begin(), opt.onlyNodes.end(), static_cast<int>(n)) == opt.onlyNodes.end())
            continue;
        if (!matrixUsable(world[n])) continue;
        glm::mat4 inv = glm::inverse(world[n]);
        // The local ray keeps the world parameterisation: local t equals world distance along dirW.
        glm::vec3 o = glm::vec3(inv * glm::vec4(ray.origin, 1.0f));
        glm::vec3 d = glm::vec3(inv * glm::vec4(dirW, 0.0f));
        const Mesh& mesh = scene.meshes[static_cast<size_t>(node.mesh)];
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const Primitive& prim = mesh.primitives[p];
            if (!opt.includeProxies && isProxy(scene, prim)) continue;
            const PrimitiveIndex& idx = index.get(scene, node.mesh, static_cast<int>(p));
            float tMax = best ? best->distance : std::numeric_limits<float>::max();
            auto h = idx.triangles.intersect(o, d, 0.0f, tMax);
            if (!h) continue;
            const auto& tri = prim.triangles[h->triangle];
            glm::vec3 a = idx.points[tri[0]], b = idx.points[tri[1]], c = idx.points[tri[2]];
            glm::vec3 wa = glm::vec3(world[n] * glm::vec4(a, 1.0f));
            glm::vec3 wb = glm::vec3(world[n] * glm::vec4(b, 1.0f));
            glm::vec3 wc = glm::vec3(world[n] * glm::vec4(c, 1.0f));
            glm::vec3 nrm = glm::cross(wb - wa, wc - wa);
            float len = glm::length(nrm);
            nrm = len > 0.0f ? nrm / len : -dirW;
            if (glm::dot(nrm, dirW) > 0.0f) nrm = -nrm;
            SceneHit hit;
            hit.node = static_cast<int>(n);
            hit.mesh = node.mesh;
            hit.primitive = static_cast<int>(p);
            hit.triangle = h->triangle;
            hit.point = ray.origin + dirW * h->t;
            hit.normal = nrm;
            hit.distance = h->t;
            best = hit;
        }
    }
    return best;
}

OcclusionTester::OcclusionTester(const Scene& scene, SceneIndex& index, const std::vector<glm::mat4>& world) {
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
        const Node& node = scene.nodes[n];
        if (!node.visible || node.mesh < 0 || static_cast<size_t>(node.mesh) >= scene.meshes.size()) continue;
        if (n >= world.size() || !matrixUsable(world[n])) continue;
        glm::mat4 inv = glm::inverse(world[n]);
        const Mesh& mesh = scene.meshes[static_cast<size_t>(node.mesh)];
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            if (isProxy(scene, mesh.primitives[p])) continue;
            const PrimitiveIndex& idx = index.get(scene, node.mesh, static_cast<int>(p));
            if (idx.triangles.size() > 0) entries_.push_back({inv, &idx});
        }
    }
}

bool OcclusionTester::occluded(const glm::vec3& from, const glm::vec3& to, float epsilon) const {
    glm::vec3 d = to - from;
    float len = glm::length(d);
    if (!(len > 2.0f * epsilon) || !std::isfinite(len)) return false;
    glm::vec3 dirW = d / len;
    for (const Entry& e : entries_) {
        // Local rays keep the world parameterisation (t = world distance).
        glm::vec3 o = glm::vec3(e.inverse * glm::vec4(from, 1.0f));
        glm::vec3 ld = glm::vec3(e.inverse * glm::vec4(dirW, 0.0f));
        if (e.index->triangles.occluded(o, ld, epsilon, len - epsilon)) return true;
    }
    return false;
}

std::vector<int> nodesInRect(const Scene& scene, const ViewCamera& camera, glm::vec2 a, glm::vec2 b,
                             bool includeProxies) {
    std::vector<int> out;
    const glm::vec2 lo = glm::min(a, b), hi = glm::max(a, b);
    if (!(lo.x <= hi.x && lo.y <= hi.y)) return out; // NaN corners select nothing
    const auto world = scene.worldMatrices();
    const glm::mat4 viewProj = camera.projection * camera.view;
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
        const Node& node = scene.nodes[n];
        if (!node.visible || node.mesh < 0 || static_cast<size_t>(node.mesh) >= scene.meshes.size()) continue;
        const glm::mat4 m = viewProj * world[n];
        bool inside = false;
        for (const Primitive& p : scene.meshes[static_cast<size_t>(node.mesh)].primitives) {
            const bool proxy = p.material >= 0 && static_cast<size_t>(p.material) < scene.materials.size() &&
                               scene.materials[static_cast<size_t>(p.material)].kind == MaterialKind::Proxy;
            if (proxy && !includeProxies) continue;
            for (auto v : p.mesh.vertices()) {
                const auto q = p.mesh.point(v);
                const glm::vec4 c = m * glm::vec4(q[0], q[1], q[2], 1.0f);
                if (!(c.w > 0.0f)) continue; // behind the camera (or not finite)
                const glm::vec2 uv(c.x / c.w * 0.5f + 0.5f, 0.5f - c.y / c.w * 0.5f);
                if (uv.x >= lo.x && uv.x <= hi.x && uv.y >= lo.y && uv.y <= hi.y) {
                    inside = true;
                    break;
                }
            }
            if (inside) break;
        }
        if (inside) out.push_back(static_cast<int>(n));
    }
    return out;
}

} // namespace easel
