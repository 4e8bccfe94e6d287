#include "scene/mesh.h"

namespace easel {

glm::vec3 Primitive::drawnPosition(size_t v) const {
    if (posedPositions.size() == mesh.n_vertices()) return posedPositions[v];
    const auto& q = mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)));
    return {q[0], q[1], q[2]};
}

void Primitive::rebuildTriangleList() {
    triangles.clear();
    triangles.reserve(mesh.n_faces());
    for (auto f : mesh.faces()) {
        std::array<uint32_t, 3> t{};
        int i = 0;
        for (auto v : mesh.fv_range(f)) {
            if (i < 3) t[static_cast<size_t>(i)] = static_cast<uint32_t>(v.idx());
            ++i;
        }
        triangles.push_back(t);
    }
}

} // namespace easel
