#pragma once
// glTF 2.0 import (.gltf with external or data-URI buffers, .glb) through tinygltf into OpenMesh primitives.
#include "scene/scene.h"

#include <string>

namespace easel {

// Names of the painted-value vertex attributes, by ControlMap.
inline constexpr const char* kPaintedAttributeNames[kControlMapCount] = {"_EASEL_PIGMENT", "_EASEL_SUBSTRATE",
                                                                         "_EASEL_EDGE", "_EASEL_ABSTRACTION"};
inline constexpr const char* kEaselExtension = "EASEL_stylization";

// Reads a glTF file. Throws std::runtime_error whose message starts with the path and names the problem
// (and the JSON pointer of the offending property where there is one). Warnings end up in Scene::warnings.
Scene importGltf(const std::string& path);

} // namespace easel
