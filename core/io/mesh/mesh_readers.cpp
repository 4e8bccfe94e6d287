#include "io/mesh/mesh_readers.h"

#include "io/mesh/mesh_reader_support.h"

#include <string>

namespace easel {

MeshFileGeometry readMeshBytes(MeshFormat format, std::string_view bytes, const std::string& source,
                               const std::string& baseDir) {
    if (bytes.size() > kMaxMeshFileBytes)
        meshread::fail(source, "",
                       "file is " + std::to_string(bytes.size()) + " bytes, more than the limit of " +
                           std::to_string(kMaxMeshFileBytes));
    switch (format) {
    case MeshFormat::Obj:
        return meshread::readObj(bytes, source, baseDir);
    case MeshFormat::Ply:
        return meshread::readPly(bytes, source);
    case MeshFormat::Off:
        return meshread::readOff(bytes, source);
    case MeshFormat::Stl:
        return meshread::readStl(bytes, source);
    }
    meshread::fail(source, "", "unknown mesh format");
}

} // namespace easel
