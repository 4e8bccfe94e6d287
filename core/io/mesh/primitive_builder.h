#pragma once
// Builds an OpenMesh primitive from indexed source geometry (a glTF primitive or a mesh file) without
// losing a triangle: faces OpenMesh refuses (non-manifold edges or vertices, inconsistent winding) and
// index-degenerate triangles (a repeated index) get their own copies of their vertices; the copies remember
// their source vertex so that export writes the original vertices and triangles back.
#include "scene/mesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace easel {

struct SourceGeometry {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;                               // empty, or one per position
    std::vector<glm::vec2> texcoords;                             // empty, or one per position
    std::vector<glm::vec4> colors;                                // empty, or one per position
    std::vector<glm::vec4> tangents;                              // empty, or one per position
    std::vector<glm::vec2> texcoords1;                            // TEXCOORD_1: empty, or one per position
    std::array<std::vector<glm::vec3>, kControlMapCount> painted; // each empty, or one per position
    std::vector<glm::u16vec4> joints;                             // JOINTS_0: empty, or one per position
    std::vector<glm::vec4> jointWeights;                          // WEIGHTS_0: as many as joints
    std::vector<MorphTarget> targets;                             // deltas: each empty or one per position
    std::vector<std::array<uint32_t, 3>> triangles; // source vertex indices, all < positions.size()
};

struct BuildStats {
    size_t separatedTriangles = 0;  // refused by OpenMesh (non-manifold), given their own vertices
    size_t degenerateTriangles = 0; // repeated index: kept, on their own vertices
    size_t duplicatedVertices = 0;
};

// Angle-weighted vertex normals of an indexed triangle list; degenerate triangles contribute nothing and a
// vertex without a usable triangle gets (0, 0, 1).
std::vector<glm::vec3> angleWeightedNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<std::array<uint32_t, 3>>& triangles);

// OpenMesh vertex i < positions.size() is source vertex i; copies follow. Computes normals when absent.
// Fills `p` (an empty primitive) in place: OpenMesh meshes have no move constructor, so a returned or
// moved Primitive would copy its whole mesh.
void buildPrimitive(SourceGeometry geometry, BuildStats& stats, Primitive& p);

// Source vertex -> its first OpenMesh vertex; returns false when the primitive's mapping no longer fits its
// mesh (topology edited since import), in which case export writes the OpenMesh vertices directly.
bool hasSourceMapping(const Primitive& p);

} // namespace easel
