#pragma once
// Test helpers: regular grid meshes built in code, so that expected brush results can be computed exactly.
#include "scene/scene.h"

#include <string>

namespace easel::testing {

// A grid of n x n vertices in the plane z = `z`, spacing `h`, centred on the origin. Triangles wind
// counter-clockwise seen from +Z (normal +Z) unless `flip`. Vertex (i, j) has index j * n + i, at
// x = (i - (n-1)/2) h, y = (j - (n-1)/2) h.
inline Primitive makeGridPrimitive(int n, float h, float z = 0.0f, bool flip = false) {
    Primitive p;
    std::vector<TriMesh::VertexHandle> vh;
    vh.reserve(static_cast<size_t>(n * n));
    float off = (static_cast<float>(n) - 1.0f) * 0.5f;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            vh.push_back(p.mesh.add_vertex(
                TriMesh::Point((static_cast<float>(i) - off) * h, (static_cast<float>(j) - off) * h, z)));
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            auto a = vh[static_cast<size_t>(j * n + i)], b = vh[static_cast<size_t>(j * n + i + 1)];
            auto c = vh[static_cast<size_t>((j + 1) * n + i + 1)],
                 d = vh[static_cast<size_t>((j + 1) * n + i)];
            if (!flip) {
                p.mesh.add_face(a, b, c);
                p.mesh.add_face(a, c, d);
            } else {
                p.mesh.add_face(a, c, b);
                p.mesh.add_face(a, d, c);
            }
        }
    p.mesh.update_normals();
    p.rebuildTriangleList();
    return p;
}

// Adds a node with a one-primitive mesh to the scene; returns the node index.
inline int addNode(Scene& scene, Primitive prim, const std::string& name,
                   glm::vec3 translation = glm::vec3(0.0f)) {
    Mesh m;
    m.name = name + "_mesh";
    m.primitives.push_back(std::move(prim));
    scene.meshes.push_back(std::move(m));
    Node n;
    n.name = name;
    n.mesh = static_cast<int>(scene.meshes.size()) - 1;
    n.transform.translation = translation;
    scene.nodes.push_back(n);
    int idx = static_cast<int>(scene.nodes.size()) - 1;
    scene.roots.push_back(idx);
    return idx;
}

inline glm::vec3 vertexPos(const Primitive& p, uint32_t v) {
    const auto& q = p.mesh.point(TriMesh::VertexHandle(static_cast<int>(v)));
    return {q[0], q[1], q[2]};
}

} // namespace easel::testing
