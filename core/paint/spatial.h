#pragma once
// Spatial indices for the brush, built per primitive in the primitive's local (object) space, so that they
// stay valid when node transforms change. Queries take world-space shapes and a node's world matrix.
//
// - PointBvh: a bounding-volume hierarchy over the vertices (median split on the longest axis, leaves of at
//   most kLeafSize points). A dab asks it for the vertices inside a world-space sphere: cost grows with
//   log(n) plus the vertices in reach, not with the mesh size.
// - TriangleBvh: the same over triangles, for exact ray hits (Moller-Trumbore, no tolerance on the edges
//   beyond float rounding). Degenerate triangles (zero area, NaN corners) never hit.
#include "scene/camera_view.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace easel {

struct Primitive;
struct Scene;

struct Aabb {
    glm::vec3 lo{1e30f}, hi{-1e30f};
    void grow(const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Aabb& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool overlaps(const Aabb& b) const {
        return lo.x <= b.hi.x && hi.x >= b.lo.x && lo.y <= b.hi.y && hi.y >= b.lo.y && lo.z <= b.hi.z &&
               hi.z >= b.lo.z;
    }
    bool valid() const { return lo.x <= hi.x; }
};

struct BvhNode {
    Aabb box;
    uint32_t first = 0; // leaf: first item in the item order; inner: index of the left child
    uint32_t count = 0; // leaf: number of items; inner: 0 (right child = left + 1)
};

class PointBvh {
  public:
    static constexpr uint32_t kLeafSize = 16;
    PointBvh() = default;
    explicit PointBvh(const std::vector<glm::vec3>& points); // non-finite points are left out
    // Calls visit(vertex) for every point inside the local-space box (candidates for a sphere query).
    template <class F> void forEachInBox(const Aabb& box, F&& visit) const;
    // Vertices within `radius` (world units) of `centre` (world), given the node's world matrix.
    void querySphere(const glm::mat4& world, const glm::vec3& centre, float radius,
                     std::vector<uint32_t>& out) const;
    size_t size() const { return order_.size(); }
    bool empty() const { return order_.empty(); }

  private:
    std::vector<BvhNode> nodes_;
    std::vector<uint32_t> order_;   // vertex ids in leaf order
    std::vector<glm::vec3> points_; // positions in leaf order (cache friendly)
};

struct RayHit {
    uint32_t triangle = 0;
    float t = 0.0f;     // along the local-space ray (same direction scale as given)
    glm::vec2 uv{0.0f}; // barycentrics of corners 1 and 2
};

class TriangleBvh {
  public:
    static constexpr uint32_t kLeafSize = 4;
    TriangleBvh() = default;
    TriangleBvh(const std::vector<glm::vec3>& points, const std::vector<std::array<uint32_t, 3>>& triangles);
    // Nearest hit with tMin < t < tMax of a local-space ray (direction need not be unit length).
    std::optional<RayHit> intersect(const glm::vec3& origin, const glm::vec3& dir, float tMin,
                                    float tMax) const;
    // Whether any triangle is hit with tMin < t < tMax (early exit), for occlusion tests.
    bool occluded(const glm::vec3& origin, const glm::vec3& dir, float tMin, float tMax) const;
    size_t size() const { return tris_.size(); }

  private:
    template <bool AnyHit>
    std::optional<RayHit> trace(const glm::vec3& origin, const glm::vec3& dir, float tMin, float tMax) const;
    struct Tri {
        glm::vec3 a, e1, e2;
        uint32_t id;
    };
    std::vector<BvhNode> nodes_;
    std::vector<Tri> tris_; // in leaf order
};

// Everything the brush needs about one primitive, built once from its mesh.
struct PrimitiveIndex {
    size_t vertexCount = 0, triangleCount = 0; // of the mesh it was built from (staleness check)
    std::vector<glm::vec3> points;             // local positions
    PointBvh vertices;
    TriangleBvh triangles;
    Aabb bounds; // local
};

std::unique_ptr<PrimitiveIndex> buildPrimitiveIndex(const Primitive& prim);

// Lazily built indices for every primitive of a scene. The app keeps one and calls invalidate() when
// geometry changes (a file is opened, topology is edited). Transforms and painted values never invalidate.
class SceneIndex {
  public:
    // Built on first use; rebuilt when the primitive's vertex or triangle count no longer matches.
    const PrimitiveIndex& get(const Scene& scene, int mesh, int primitive);
    void invalidate() { cache_.clear(); }
    void invalidate(int mesh);

  private:
    std::map<std::pair<int, int>, std::unique_ptr<PrimitiveIndex>> cache_;
};

template <class F> void PointBvh::forEachInBox(const Aabb& box, F&& visit) const {
    if (nodes_.empty()) return;
    uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode& n = nodes_[stack[--top]];
        if (!n.box.overlaps(box)) continue;
        if (n.count > 0) {
            for (uint32_t i = n.first; i < n.first + n.count; ++i) {
                const glm::vec3& p = points_[i];
                if (p.x >= box.lo.x && p.x <= box.hi.x && p.y >= box.lo.y && p.y <= box.hi.y &&
                    p.z >= box.lo.z && p.z <= box.hi.z)
                    visit(order_[i], p);
            }
        } else {
            stack[top++] = n.first;
            stack[top++] = n.first + 1;
        }
    }
}

} // namespace easel
