#pragma once
// glTF 2.0 export: .gltf (+ .bin beside it) or .glb by extension, atomic. Geometry goes back in the
// source topology (sourceVertexCount vertices, sourceTriangles) while the primitive's mapping still fits;
// painted maps become _EASEL_* vertex attributes; everything else Easel's goes into EASEL_stylization.
#include "scene/scene.h"

#include <string>

namespace easel {

// Throws std::runtime_error naming the file and the problem; the file already on disk is then unchanged.
void exportGltf(const Scene& scene, const std::string& path);

} // namespace easel
