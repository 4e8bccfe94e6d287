#pragma once
// What changed since the renderer last looked: painted vertex ranges per primitive and map, parameters,
// materials, transforms, scene structure, keys and time. Every edit (brush dabs, commands, undo, redo,
// keyframe playback) marks it; the renderer uploads only what is marked, renders only when `any()`, then
// calls clear(). `counter` increases with every mark, so other observers (panels) can poll it.
#include "paint/dab.h"

#include <cstdint>
#include <set>
#include <vector>

namespace easel {

struct SceneChanges {
    uint64_t counter = 0;
    std::vector<VertexRange> painted; // merged: at most one range per (mesh, primitive, map)
    bool stylization = false;         // style name or global parameters
    std::set<int> materials;          // material indices
    bool transforms = false;          // node transforms or visibility
    bool structure = false;           // nodes, meshes or materials added or removed: rebuild GPU meshes
    bool keys = false;                // paint or parameter keys (the timeline panel redraws)
    bool time = false;                // the timeline time

    void markPainted(const VertexRange& r);
    // The whole map of a primitive (allocated, freed or replaced).
    void markPaintedAll(int mesh, int primitive, ControlMap map, size_t vertexCount);
    void markStylization() { stylization = true, ++counter; }
    void markMaterial(int m) { materials.insert(m), ++counter; }
    void markTransforms() { transforms = true, ++counter; }
    void markStructure() { structure = true, ++counter; }
    void markKeys() { keys = true, ++counter; }
    void markTime() { time = true, ++counter; }
    bool any() const;
    // Forgets what was marked; the counter keeps counting.
    void clear();
};

} // namespace easel
