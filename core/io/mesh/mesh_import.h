#pragma once
// OBJ, PLY, OFF and STL through Easel's own readers (mesh_readers.h: every count checked against the
// bytes, every index against what exists, every number for being finite). The file becomes a scene with one
// node, one mesh and one primitive; polygons are fanned into triangles and no triangle is lost (see
// primitive_builder.h).
#include "io/mesh/mesh_readers.h"
#include "scene/scene.h"

#include <optional>
#include <string>
#include <string_view>

namespace easel {

bool isMeshFormat(const std::string& path); // by extension: .obj .ply .off .stl
std::optional<MeshFormat> meshFormatOf(const std::string& path);

// Regular files only (a FIFO or a device is refused at once). Throws std::runtime_error naming the file,
// the line or element and the problem.
Scene importMeshFile(const std::string& path);
// The same from bytes in memory: `source` names them in messages and the scene; `baseDir` is the folder an
// OBJ's mtllib must stay inside.
Scene importMeshBytes(MeshFormat format, std::string_view bytes, const std::string& source,
                      const std::string& baseDir);

} // namespace easel
