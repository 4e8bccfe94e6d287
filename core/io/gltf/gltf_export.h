#pragma once
// glTF 2.0 export: .gltf (+ .bin beside it) or .glb by extension, atomic. Geometry goes back in the
// source topology (sourceVertexCount vertices, sourceTriangles) while the primitive's mapping still fits;
// painted maps become _EASEL_* vertex attributes; everything else Easel's goes into EASEL_stylization.
#include "scene/scene.h"

#include <string>

namespace easel {

// Throws std::runtime_error naming the file and the problem; the file already on disk is then unchanged.
// A .gltf + .bin pair is saved so that a kill at any moment leaves a pair that loads: the new .bin and the
// new .gltf are first written whole as ".NAME.bin.pending" and ".NAME.gltf.pending" (the pending .gltf,
// written last, is the commit point), then renamed onto their names, the .bin first.
void exportGltf(const Scene& scene, const std::string& path);

// The recovery rule for a .gltf save that was interrupted: when ".NAME.gltf.pending" exists the save had
// committed and is finished (its pending .bin, if still there, then the .gltf renamed into place); a pending
// .bin without a pending .gltf is an uncommitted save and is removed. loadScene and exportGltf apply it
// before touching a .gltf; a folder that cannot be written is left as it is. Returns true when a save was
// finished.
bool recoverInterruptedSave(const std::string& gltfPath);

} // namespace easel
