#pragma once
// Readers for the four mesh formats, from bytes, with no library reader in between: OBJ, PLY (ASCII and
// both binary byte orders), OFF (ASCII) and STL (ASCII and binary). Every count a file declares is checked
// against the bytes that are there before anything is reserved, every index against what exists, every
// number for being a finite float; a refusal is one std::runtime_error
// "<source>: <line N | element E | triangle T>: <problem>". Polygons are fanned into triangles here; the
// geometry then goes through buildPrimitive (primitive_builder.h) like a glTF primitive.
#include "io/mesh/primitive_builder.h"

#include <string>
#include <string_view>
#include <vector>

namespace easel {

enum class MeshFormat { Obj, Ply, Off, Stl };

struct MeshFileGeometry {
    SourceGeometry g;           // normals / texcoords / colors: one per position, or empty
    size_t faces = 0;           // faces read with 3 or more vertices
    size_t polygonsFanned = 0;  // faces of more than 3 vertices
    size_t tooSmall = 0;        // faces of fewer than 3 vertices (skipped)
    size_t repeatedCorners = 0; // faces that named a vertex twice (the repeats dropped)
    std::vector<std::string> warnings;
};

// Files larger than this are refused before they are read (stated in docs/reliability.md).
inline constexpr uint64_t kMaxMeshFileBytes = uint64_t{2} << 30;

// `source` names the bytes in messages (the file's path); `baseDir` is the folder OBJ `mtllib` names must
// stay inside ("" = no folder: every mtllib is refused unless it is a plain relative name).
MeshFileGeometry readMeshBytes(MeshFormat format, std::string_view bytes, const std::string& source,
                               const std::string& baseDir);

} // namespace easel
