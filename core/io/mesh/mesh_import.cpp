#include "io/mesh/mesh_import.h"

#include "io/files.h"
#include "io/mesh/mesh_readers.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace easel {

bool isMeshFormat(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl";
}

std::optional<MeshFormat> meshFormatOf(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".obj") return MeshFormat::Obj;
    if (ext == ".ply") return MeshFormat::Ply;
    if (ext == ".off") return MeshFormat::Off;
    if (ext == ".stl") return MeshFormat::Stl;
    return std::nullopt;
}

Scene importMeshFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::optional<MeshFormat> format = meshFormatOf(path);
    if (!format) throw std::runtime_error(path + ": not a mesh file (.obj, .ply, .off or .stl)");
    requireRegularFile(path);
    std::error_code ec;
    if (fs::file_size(path, ec) == 0 && !ec) throw std::runtime_error(path + ": file is empty");
    const std::string bytes = readFileText(path, kMaxMeshFileBytes);
    return importMeshBytes(*format, bytes, path, absoluteDir(path));
}

Scene importMeshBytes(MeshFormat format, std::string_view bytes, const std::string& source,
                      const std::string& baseDir) {
    namespace fs = std::filesystem;
    if (bytes.empty()) throw std::runtime_error(source + ": file is empty");
    MeshFileGeometry importer = readMeshBytes(format, bytes, source, baseDir);
    SourceGeometry& g = importer.g;
    if (g.positions.empty())
        throw std::runtime_error(source + ": the file has no vertices (empty or not a mesh file)");
    for (size_t i = 0; i < g.positions.size(); ++i)
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(g.positions[i][k]))
                throw std::runtime_error(source + ": vertex " + std::to_string(i) +
                                         " has a position that is not finite (NaN or Inf)");
    for (const auto& t : g.triangles)
        for (uint32_t v : t)
            if (v >= g.positions.size())
                throw std::runtime_error(source + ": a face refers to vertex " + std::to_string(v) +
                                         ", which does not exist (" + std::to_string(g.positions.size()) +
                                         " vertices)");

    if (importer.tooSmall && g.triangles.empty())
        throw std::runtime_error(source + ": none of its " + std::to_string(importer.tooSmall) +
                                 " face(s) has 3 or more vertices (invalid faces)");
    Scene scene;
    scene.name = fs::path(source).stem().string();
    for (std::string& w : importer.warnings) scene.warnings.push_back(std::move(w));
    if (importer.tooSmall)
        scene.warnings.push_back(std::to_string(importer.tooSmall) +
                                 " face(s) with fewer than 3 vertices skipped");
    if (importer.repeatedCorners)
        scene.warnings.push_back(std::to_string(importer.repeatedCorners) +
                                 " face(s) named a vertex twice (the repeats dropped)");
    if (importer.polygonsFanned)
        scene.warnings.push_back(std::to_string(importer.polygonsFanned) +
                                 " polygon(s) split into triangles");
    if (g.triangles.empty()) scene.warnings.push_back("the file has no faces (points only)");

    BuildStats stats;
    Mesh mesh;
    mesh.name = scene.name;
    buildPrimitive(std::move(g), stats, mesh.primitives.emplace_back());
    if (stats.separatedTriangles)
        scene.warnings.push_back(std::to_string(stats.separatedTriangles) +
                                 " non-manifold triangle(s) kept on duplicated vertices");
    if (stats.degenerateTriangles)
        scene.warnings.push_back(std::to_string(stats.degenerateTriangles) +
                                 " degenerate triangle(s) (repeated index) kept");
    scene.meshes.push_back(std::move(mesh));
    Node node;
    node.name = scene.name;
    node.mesh = 0;
    scene.nodes.push_back(node);
    scene.roots.push_back(0);
    return scene;
}

} // namespace easel
