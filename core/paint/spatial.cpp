#include "paint/spatial.h"

#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace easel {
namespace {

bool finite(const glm::vec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Builds a BVH over items with centroids `centre` and bounds `boundsOf(item)`. Children of an inner node
// are stored next to each other, so a node needs only one child index. Iterative to bound the stack.
template <class BoundsOf>
void buildBvh(std::vector<BvhNode>& nodes, std::vector<uint32_t>& items, const std::vector<glm::vec3>& centre,
              uint32_t leafSize, BoundsOf&& boundsOf) {
    nodes.clear();
    if (items.empty()) return;
    nodes.reserve(2 * items.size() / leafSize + 2);
    nodes.push_back({});
    struct Task {
        uint32_t node, first, count;
    };
    std::vector<Task> tasks{{0, 0, static_cast<uint32_t>(items.size())}};
    while (!tasks.empty()) {
        Task t = tasks.back();
        tasks.pop_back();
        Aabb box, cbox;
        for (uint32_t i = t.first; i < t.first + t.count; ++i) {
            box.grow(boundsOf(items[i]));
            cbox.grow(centre[items[i]]);
        }
        nodes[t.node].box = box;
        glm::vec3 ext = cbox.hi - cbox.lo;
        if (t.count <= leafSize || !(ext.x > 0.0f || ext.y > 0.0f || ext.z > 0.0f)) {
            // All centroids coincide: splitting cannot separate them, so keep a (possibly large) leaf.
            nodes[t.node].first = t.first;
            nodes[t.node].count = t.count;
            continue;
        }
        int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
        uint32_t half = t.count / 2;
        auto b = items.begin() + t.first;
        std::nth_element(b, b + half, b + t.count,
                         [&](uint32_t l, uint32_t r) { return centre[l][axis] < centre[r][axis]; });
        auto left = static_cast<uint32_t>(nodes.size());
        nodes.push_back({});
        nodes.push_back({});
        nodes[t.node].first = left;
        nodes[t.node].count = 0;
        tasks.push_back({left, t.first, half});
        tasks.push_back({left + 1, t.first + half, t.count - half});
    }
}

// Local-space box that contains a world-space sphere seen through `world`: the sphere maps to an ellipsoid
// whose half extent along local axis i is radius * |row i of the inverse's linear part|.
Aabb localBoxOfSphere(const glm::mat4& world, const glm::vec3& centre, float radius) {
    glm::mat4 inv = glm::inverse(world);
    glm::vec3 c = glm::vec3(inv * glm::vec4(centre, 1.0f));
    glm::mat3 a(inv);
    glm::vec3 half;
    for (int i = 0; i < 3; ++i) half[i] = radius * glm::length(glm::vec3(a[0][i], a[1][i], a[2][i]));
    Aabb b;
    b.lo = c - half;
    b.hi = c + half;
    return b;
}

} // namespace

PointBvh::PointBvh(const std::vector<glm::vec3>& points) {
    std::vector<uint32_t> items;
    items.reserve(points.size());
    for (uint32_t i = 0; i < points.size(); ++i)
        if (finite(points[i])) items.push_back(i);
    buildBvh(nodes_, items, points, kLeafSize, [&](uint32_t i) {
        Aabb b;
        b.grow(points[i]);
        return b;
    });
    order_ = std::move(items);
    points_.resize(order_.size());
    for (size_t i = 0; i < order_.size(); ++i) points_[i] = points[order_[i]];
}

void PointBvh::querySphere(const glm::mat4& world, const glm::vec3& centre, float radius,
                           std::vector<uint32_t>& out) const {
    out.clear();
    if (!(radius > 0.0f) || !std::isfinite(radius) || !finite(centre)) return;
    Aabb box = localBoxOfSphere(world, centre, radius);
    if (!finite(box.lo) || !finite(box.hi)) return;
    float r2 = radius * radius;
    forEachInBox(box, [&](uint32_t v, const glm::vec3& p) {
        glm::vec3 w = glm::vec3(world * glm::vec4(p, 1.0f));
        glm::vec3 d = w - centre;
        if (glm::dot(d, d) <= r2) out.push_back(v);
    });
}

TriangleBvh::TriangleBvh(const std::vector<glm::vec3>& points,
                         const std::vector<std::array<uint32_t, 3>>& triangles) {
    std::vector<uint32_t> items;
    std::vector<glm::vec3> centre(triangles.size());
    items.reserve(triangles.size());
    for (uint32_t i = 0; i < triangles.size(); ++i) {
        const auto& t = triangles[i];
        if (t[0] >= points.size() || t[1] >= points.size() || t[2] >= points.size()) continue;
        const glm::vec3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
        if (!finite(a) || !finite(b) || !finite(c)) continue;
        if (glm::dot(glm::cross(b - a, c - a), glm::cross(b - a, c - a)) <= 0.0f) continue; // degenerate
        centre[i] = (a + b + c) / 3.0f;
        items.push_back(i);
    }
    buildBvh(nodes_, items, centre, kLeafSize, [&](uint32_t i) {
        Aabb b;
        for (uint32_t v : triangles[i]) b.grow(points[v]);
        return b;
    });
    tris_.reserve(items.size());
    for (uint32_t i : items) {
        const auto& t = triangles[i];
        tris_.push_back({points[t[0]], points[t[1]] - points[t[0]], points[t[2]] - points[t[0]], i});
    }
    // Leaves refer to positions in `items`, which is now the order of tris_.
}

namespace {
bool rayBox(const Aabb& b, const glm::vec3& o, const glm::vec3& invD, float tMin, float tMax) {
    for (int i = 0; i < 3; ++i) {
        float t0 = (b.lo[i] - o[i]) * invD[i];
        float t1 = (b.hi[i] - o[i]) * invD[i];
        if (t0 > t1) std::swap(t0, t1);
        // NaN (0 * inf on a slab boundary) must not reject the box: max/min with NaN keep the other side.
        tMin = t0 > tMin ? t0 : tMin;
        tMax = t1 < tMax ? t1 : tMax;
        if (tMax < tMin) return false;
    }
    return true;
}
} // namespace

template <bool AnyHit>
std::optional<RayHit> TriangleBvh::trace(const glm::vec3& o, const glm::vec3& d, float tMin,
                                         float tMax) const {
    if (nodes_.empty() || !finite(o) || !finite(d) || glm::dot(d, d) <= 0.0f) return std::nullopt;
    glm::vec3 invD(1.0f / d.x, 1.0f / d.y, 1.0f / d.z);
    std::optional<RayHit> best;
    uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode& n = nodes_[stack[--top]];
        if (!rayBox(n.box, o, invD, tMin, tMax)) continue;
        if (n.count == 0) {
            stack[top++] = n.first;
            stack[top++] = n.first + 1;
            continue;
        }
        for (uint32_t i = n.first; i < n.first + n.count; ++i) {
            const Tri& tri = tris_[i];
            // Moller-Trumbore.
            glm::vec3 p = glm::cross(d, tri.e2);
            float det = glm::dot(tri.e1, p);
            if (det == 0.0f || !std::isfinite(det)) continue;
            float invDet = 1.0f / det;
            glm::vec3 s = o - tri.a;
            float u = glm::dot(s, p) * invDet;
            if (u < 0.0f || u > 1.0f) continue;
            glm::vec3 q = glm::cross(s, tri.e1);
            float v = glm::dot(d, q) * invDet;
            if (v < 0.0f || u + v > 1.0f) continue;
            float t = glm::dot(tri.e2, q) * invDet;
            if (!(t > tMin && t < tMax)) continue;
            best = RayHit{tri.id, t, {u, v}};
            if constexpr (AnyHit) return best;
            tMax = t;
        }
    }
    return best;
}

std::optional<RayHit> TriangleBvh::intersect(const glm::vec3& origin, const glm::vec3& dir, float tMin,
                                             float tMax) const {
    return trace<false>(origin, dir, tMin, tMax);
}

bool TriangleBvh::occluded(const glm::vec3& origin, const glm::vec3& dir, float tMin, float tMax) const {
    return trace<true>(origin, dir, tMin, tMax).has_value();
}

std::unique_ptr<PrimitiveIndex> buildPrimitiveIndex(const Primitive& prim) {
    auto idx = std::make_unique<PrimitiveIndex>();
    idx->vertexCount = prim.vertexCount();
    idx->triangleCount = prim.triangleCount();
    idx->points.resize(idx->vertexCount);
    for (auto v : prim.mesh.vertices()) {
        const auto& p = prim.mesh.point(v);
        glm::vec3 q(p[0], p[1], p[2]);
        idx->points[static_cast<size_t>(v.idx())] = q;
        if (finite(q)) idx->bounds.grow(q);
    }
    idx->vertices = PointBvh(idx->points);
    idx->triangles = TriangleBvh(idx->points, prim.triangles);
    return idx;
}

const PrimitiveIndex& SceneIndex::get(const Scene& scene, int mesh, int primitive) {
    const Primitive& prim =
        scene.meshes.at(static_cast<size_t>(mesh)).primitives.at(static_cast<size_t>(primitive));
    auto& slot = cache_[{mesh, primitive}];
    if (!slot || slot->vertexCount != prim.vertexCount() || slot->triangleCount != prim.triangleCount())
        slot = buildPrimitiveIndex(prim);
    return *slot;
}

void SceneIndex::invalidate(int mesh) {
    for (auto it = cache_.begin(); it != cache_.end();) {
        if (it->first.first == mesh)
            it = cache_.erase(it);
        else
            ++it;
    }
}

} // namespace easel
