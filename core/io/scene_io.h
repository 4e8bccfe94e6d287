#pragma once
// Scene files: one entry point for reading any supported format and one for saving glTF/GLB.
#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <string>

namespace easel {

// Reads .gltf, .glb, .obj, .ply, .off or .stl. Throws std::runtime_error with one message naming the file
// and the problem; it never touches a scene the caller already holds (it returns a new one).
Scene loadScene(const std::string& path);

// Writes .gltf (+ .bin) or .glb by extension, atomically: a failure leaves the files on disk unchanged.
void saveScene(const Scene& scene, const std::string& path);

// Summary for `easel info`: counts of nodes, meshes, vertices, triangles, materials, textures, lights,
// cameras; painted channels and keyframe counts per mesh; the import warnings.
nlohmann::json sceneInfo(const Scene& scene);

} // namespace easel
