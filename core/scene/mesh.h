#pragma once
// Triangle meshes of the scene: OpenMesh topology plus Easel's art-direction data.
#include "scene/control.h"
#include "scene/instance_serial.h"
#include "scene/kept_extensions.h"
#include "scene/painted.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <optional>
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

// A glTF morph target: per-vertex deltas added to the rest pose, scaled by the target's weight.
struct MorphTarget {
    std::vector<glm::vec3> positions; // per OpenMesh vertex; empty = no position deltas
    std::vector<glm::vec3> normals;   // per OpenMesh vertex; empty = no normal deltas
    friend bool operator==(const MorphTarget&, const MorphTarget&) = default;
};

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

    // Skinning (glTF JOINTS_0 / WEIGHTS_0), per OpenMesh vertex: four joints (indices into the skin of the
    // node that draws the mesh) and their weights. Both empty when the primitive is not skinned.
    std::vector<glm::u16vec4> joints;
    std::vector<glm::vec4> jointWeights;
    std::vector<MorphTarget> targets; // morph targets; the weights live on the mesh and its nodes

    // The current pose (scene/deform.h): positions and normals after morph targets and skinning, per
    // OpenMesh vertex. Empty when the primitive is drawn as stored; `mesh` always keeps the rest pose, which
    // is what export writes. `poseVersion` changes whenever the pose does (the renderer re-uploads then).
    std::vector<glm::vec3> posedPositions, posedNormals;
    uint64_t poseVersion = 0;
    bool deformable() const { return !targets.empty() || !joints.empty(); }
    // Position of OpenMesh vertex `v` as drawn (the pose when there is one).
    glm::vec3 drawnPosition(size_t v) const;

    PaintedChannels painted; // sized to mesh.n_vertices() on first paint only
    PaintKeys keys;          // sparse keyframes of painted values

    InstanceSerial serial;     // which primitive object this is (for caches keyed by address)
    KeptExtensions extensions; // the glTF primitive's other extensions (not Draco: it is decoded), kept

    size_t vertexCount() const { return mesh.n_vertices(); }
    size_t triangleCount() const { return triangles.size(); }
    // Rebuild `triangles` from the OpenMesh faces (after editing topology).
    void rebuildTriangleList();
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
    std::vector<float> weights; // default morph-target weights (glTF mesh.weights); empty = all 0
    // What the primitives' current pose was computed from (scene/deform.h): a frame whose inputs are the
    // same computes and uploads nothing.
    struct PoseInputs {
        std::vector<float> weights;
        std::vector<glm::mat4> joints;
        friend bool operator==(const PoseInputs&, const PoseInputs&) = default;
    };
    std::optional<PoseInputs> pose;
    KeptExtensions extensions; // the glTF mesh's extensions, written back as they were
};

} // namespace easel
