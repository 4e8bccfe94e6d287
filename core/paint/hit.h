#pragma once
// Ray hit tests against the scene in world space, through the per-primitive triangle BVHs.
#include "paint/spatial.h"
#include "scene/camera_view.h"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace easel {

struct SceneHit {
    int node = -1, mesh = -1, primitive = -1;
    uint32_t triangle = 0;  // index into Primitive::triangles
    glm::vec3 point{0.0f};  // world space
    glm::vec3 normal{0.0f}; // world-space geometric normal of the triangle, unit, facing the ray origin
    float distance = 0.0f;  // world units from the ray origin
};

struct HitOptions {
    bool includeProxies = true; // proxies are invisible but paintable
    std::vector<int> onlyNodes; // when not empty, only these nodes are tested
};

// Nearest hit of a world-space ray (direction need not be unit) against every visible node with a mesh,
// honouring world matrices (node visibility is per node; a hidden parent does not hide its children).
std::optional<SceneHit> hitTest(const Scene& scene, SceneIndex& index, const Ray& ray,
                                const HitOptions& opt = {});

// The visible nodes with a mesh (proxies too when `includeProxies`) any of whose vertices projects inside the
// viewport rectangle between the corners `a` and `b` (normalised, top left; any order): the marquee
// selection, which picks what the box touches, seen or hidden behind others.
std::vector<int> nodesInRect(const Scene& scene, const ViewCamera& camera, glm::vec2 a, glm::vec2 b,
                             bool includeProxies = true);

// Tests world-space segments against every visible, non-proxy primitive (proxies are invisible and hide
// nothing). Prepared once per dab: inverse matrices and indices are looked up in the constructor.
class OcclusionTester {
  public:
    OcclusionTester(const Scene& scene, SceneIndex& index, const std::vector<glm::mat4>& world);
    // Whether a triangle blocks the segment from `from` to `to`, ignoring hits closer than `epsilon` (world
    // units) to either end.
    bool occluded(const glm::vec3& from, const glm::vec3& to, float epsilon) const;

  private:
    struct Entry {
        glm::mat4 inverse;
        const PrimitiveIndex* index;
    };
    std::vector<Entry> entries_;
};

// Whether a primitive is drawn with a proxy material.
bool isProxy(const Scene& scene, const Primitive& prim);

} // namespace easel
