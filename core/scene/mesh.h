#pragma once
// Triangle meshes of the scene: OpenMesh topology plus Easel's art-direction data.
#include "scene/control.h"
#include "scene/painted.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace easel {

struct MeshTraits : public OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3f;
    using Normal = OpenMesh::Vec3f;
    using TexCoord2D = OpenMesh::Vec2f;
    using Color = OpenMesh::Vec4f;
    VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::TexCoord2D |
                     OpenMesh::Attributes::Color | OpenMesh::Attributes::Status);
    FaceAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
    EdgeAttributes(OpenMesh::Attributes::Status);
    HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

// One glTF primitive (or one file of a mesh format) as an OpenMesh triangle mesh.
//
// OpenMesh refuses faces on non-manifold edges and vertices. The importer never drops such a triangle: it
// duplicates the offending vertices and records, per OpenMesh vertex, the index it had in the source
// (`sourceVertex`). Export writes `sourceVertexCount` vertices and `sourceTriangles` back, so the file's
// topology survives a round trip.
struct Primitive {
    TriMesh mesh;
    int material = -1; // index into Scene::materials, -1 = default material

    bool hasNormals = false; // normals came from the file (else computed, angle-weighted)
    bool hasTexcoords = false;
    bool hasColors = false;
    std::vector<glm::vec4> tangents;   // per OpenMesh vertex; empty when the file has none
    std::vector<glm::vec2> texcoords1; // TEXCOORD_1 per OpenMesh vertex (kept for round trips); empty if none

    std::vector<uint32_t> sourceVertex;                   // OpenMesh vertex -> source vertex
    uint32_t sourceVertexCount = 0;                       // vertices in the source primitive
    std::vector<std::array<uint32_t, 3>> sourceTriangles; // triangles in source vertex indices, file order
    // OpenMesh vertex indices per triangle, in the same order as sourceTriangles (the render index buffer).
    std::vector<std::array<uint32_t, 3>> triangles;

    PaintedChannels painted; // sized to mesh.n_vertices() on first paint only
    PaintKeys keys;          // sparse keyframes of painted values

    size_t vertexCount() const { return mesh.n_vertices(); }
    size_t triangleCount() const { return triangles.size(); }
    // Rebuild `triangles` from the OpenMesh faces (after editing topology).
    void rebuildTriangleList();
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
};

} // namespace easel
