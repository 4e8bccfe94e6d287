#include "scene/mesh.h"

namespace easel {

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
