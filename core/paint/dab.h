#pragma once
// Applying the brush to painted values: one dab, flood and reset, with sparse before/after records.
#include "paint/brush.h"
#include "paint/spatial.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <map>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace easel {

struct Scene;
struct Primitive;

// A primitive as painted through one node (its world matrix places the brush; mirror works in its space).
struct PaintTarget {
    int node = -1, mesh = -1, primitive = -1;
    friend bool operator==(const PaintTarget&, const PaintTarget&) = default;
};

// Changed vertices of one control map of one primitive: [first, last] inclusive. The renderer uploads
// only that range.
struct VertexRange {
    int mesh = -1, primitive = -1;
    ControlMap map = ControlMap::Pigment;
    uint32_t first = 0, last = 0;
};

// Sparse before/after values of one control map of one primitive. `allocated` says the edit allocated the
// map (it held no memory before), so that undo frees it again.
struct PaintDelta {
    int mesh = -1, primitive = -1;
    ControlMap map = ControlMap::Pigment;
    bool allocated = false;
    std::vector<uint32_t> vertices; // ascending
    std::vector<glm::vec3> before, after;
    size_t bytes() const;
    void apply(Scene& scene) const;  // writes `after`
    void revert(Scene& scene) const; // writes `before` (frees the map when `allocated`)
    VertexRange range() const;
};

// Collects the first "before" value of every vertex a stroke touches, across all its dabs.
class StrokeRecorder {
  public:
    // Call before writing vertex v of (mesh, primitive, map); the first call per map also notes whether
    // the map held memory before the stroke.
    void touch(const Primitive& prim, int mesh, int primitive, ControlMap map, uint32_t v);
    bool empty() const { return maps_.empty(); }
    // The merged deltas, with "after" values read from the scene. Vertices whose value ends where it began
    // (bit for bit) are dropped.
    std::vector<PaintDelta> finish(const Scene& scene);

  private:
    struct Record {
        bool allocated = false;
        std::unordered_map<uint32_t, uint32_t> slot; // vertex -> index in vertices/before
        std::vector<uint32_t> vertices;
        std::vector<glm::vec3> before;
    };
    std::map<std::tuple<int, int, int>, Record> maps_;
};

// What the dab sees from: for perspective, the eye position; for orthographic, any point on the camera
// plane plus the viewing direction.
struct DabView {
    glm::vec3 eye{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // unit, world space
    bool orthographic = false;
};

struct DabResult {
    std::vector<VertexRange> changed; // one per (mesh, primitive, map) that changed
    size_t inReach = 0;               // vertices within the radius (all copies, before facing tests)
    size_t written = 0;               // vertices whose value changed
};

// Applies one dab at world-space `centre` with world `radius` to the targets' vertices in reach (spatial
// query). Non-finite centre/radius or radius <= 0 do nothing. See docs/brush.md for mirror and
// front-faces-only. The map is allocated only when some value actually changes.
DabResult applyDab(Scene& scene, SceneIndex& index, const BrushSettings& brush,
                   const std::vector<PaintTarget>& targets, const glm::vec3& centre, float radius,
                   const DabView& view, StrokeRecorder* recorder);

// Adds value * kFloodScale to the channel on every vertex of the primitives (MNPR's flood).
std::vector<PaintDelta> floodChannel(Scene& scene, const std::vector<PaintTarget>& prims,
                                     ControlChannel channel, float value);
// Sets the channel to 0 on every vertex of the primitives (maps never painted stay unallocated).
std::vector<PaintDelta> resetChannel(Scene& scene, const std::vector<PaintTarget>& prims,
                                     ControlChannel channel);

} // namespace easel
