#include "edit/changes.h"

#include <algorithm>

namespace easel {

void SceneChanges::markPainted(const VertexRange& r) {
    ++counter;
    for (auto& p : painted)
        if (p.mesh == r.mesh && p.primitive == r.primitive && p.map == r.map) {
            p.first = std::min(p.first, r.first);
            p.last = std::max(p.last, r.last);
            return;
        }
    painted.push_back(r);
}

void SceneChanges::markPaintedAll(int mesh, int primitive, ControlMap map, size_t vertexCount) {
    uint32_t last = vertexCount > 0 ? static_cast<uint32_t>(vertexCount - 1) : 0;
    markPainted({mesh, primitive, map, 0, last});
}

bool SceneChanges::any() const {
    return !painted.empty() || stylization || !materials.empty() || transforms || structure || keys || time;
}

void SceneChanges::clear() {
    painted.clear();
    stylization = transforms = structure = keys = time = false;
    materials.clear();
}

} // namespace easel
