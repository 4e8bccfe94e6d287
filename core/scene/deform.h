#pragma once
// Skinning and morph targets on the CPU (GL-free): the pose of every deformable primitive at the scene's
// current node transforms and morph weights. The renderer uploads the posed vertices; the rest pose stays
// in the primitives' meshes (export writes it).
//
// Per mesh, the node that draws it first (lowest node index) gives its skin and its weights; a mesh drawn
// by several nodes shows that one pose on all of them (the importer warns when their skins or weights
// differ). For a vertex with rest position p0 and normal n0:
//   morph:  p = p0 + sum_i w_i dP_i,  n = n0 + sum_i w_i dN_i   (w = node.weights, else mesh.weights, else 0)
//   skin:   S = sum_k weight_k J[joint_k],  J[j] = inverse(meshNodeWorld) * jointWorld_j * inverseBind_j
//           p' = S p,  n' = normalise(mat3(S) n)
// A vertex whose skin weights sum to 0 keeps its morphed position; a skinned mesh whose node's world
// matrix cannot be inverted is drawn unskinned.
#include <glm/glm.hpp>

#include <vector>

namespace easel {

struct Scene;
struct Mesh;

// The morph weights node `node` draws its mesh with: node.weights, else mesh.weights, padded with zeros
// (or cut) to `count`.
std::vector<float> morphWeights(const Scene& scene, int node, size_t count);

// The number of morph targets of a mesh (the most of any of its primitives).
size_t morphTargetCount(const Mesh& mesh);

// The joint matrices of skin `skin` for a mesh drawn by `node`, given every node's world matrix. Joints
// that name no node get the identity. Empty when the node's world matrix is singular.
std::vector<glm::mat4> jointMatrices(const Scene& scene, int skin, int node,
                                     const std::vector<glm::mat4>& world);

// Adds `jointCount` joint nodes at the origin (the first a root, the others its children: glTF wants one
// common root) and a skin over them with identity inverse bind matrices, and gives it to node `meshNode`;
// returns the first joint's node index.
int addSkin(Scene& scene, int meshNode, size_t jointCount);

// Recomputes the pose of every deformable primitive whose inputs (weights, joint matrices) changed since
// the last call, and bumps its poseVersion. Returns whether any pose changed.
bool updatePoses(Scene& scene);

} // namespace easel
