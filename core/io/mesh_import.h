#pragma once
// OBJ, PLY, OFF and STL through OpenMesh's readers. The file becomes a scene with one node, one mesh and
// one primitive; polygons are fanned into triangles and no triangle is lost (see primitive_builder.h).
#include "scene/scene.h"

#include <string>

namespace easel {

bool isMeshFormat(const std::string& path); // by extension: .obj .ply .off .stl
// Throws std::runtime_error naming the file and the problem.
Scene importMeshFile(const std::string& path);

} // namespace easel
