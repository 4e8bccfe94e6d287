#pragma once
// Internal to the glTF importer (gltf_import.cpp): skins, joint weights and morph targets, read through the
// one checked accessor reader (io/gltf/gltf_accessor.h) like every other accessor.
#include "io/gltf/gltf_accessor.h"
#include "io/mesh/primitive_builder.h"
#include "scene/scene.h"

#include <string>
#include <vector>

namespace easel::gltfread {

// JOINTS_0 / WEIGHTS_0 and the morph targets' POSITION and NORMAL deltas of a primitive of `n` vertices
// into `g`; what is ignored (JOINTS_1, other deltas) adds a warning.
void readDeformation(const AccessorReader& reader, const tinygltf::Primitive& gp, const std::string& ptr,
                     size_t n, SourceGeometry& g, std::vector<std::string>& warnings);

// mesh.weights or node.weights: as many as the mesh has morph targets, every one finite.
std::vector<float> morphWeightList(const std::vector<double>& in, const std::string& ptr, size_t targets,
                                   const char* owner);

// model.skins into scene.skins (the scene's nodes and meshes read first), then every skinned node checked
// against its skin.
void readSkins(const tinygltf::Model& model, const AccessorReader& reader, Scene& scene);

} // namespace easel::gltfread
