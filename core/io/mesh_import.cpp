#include "io/mesh_import.h"

#include "io/primitive_builder.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace easel {
namespace {

using namespace OpenMesh;

// Collects what a reader delivers, without OpenMesh's topology checks: the polygons are triangulated and
// added by buildPrimitive, which keeps the faces OpenMesh would refuse.
class CollectingImporter : public IO::BaseImporter {
  public:
    SourceGeometry g;
    std::vector<bool> hasNormal, hasTexcoord, hasColor;
    size_t faces = 0, polygonsFanned = 0, tooSmall = 0;
    long firstBadVertex = -1; // a face refers to a vertex that does not exist

    VertexHandle add_vertex(const Vec3f& p) override {
        g.positions.emplace_back(p[0], p[1], p[2]);
        g.normals.emplace_back(0.0f);
        g.texcoords.emplace_back(0.0f);
        g.colors.emplace_back(1.0f);
        hasNormal.push_back(false);
        hasTexcoord.push_back(false);
        hasColor.push_back(false);
        return VertexHandle(static_cast<int>(g.positions.size() - 1));
    }
    VertexHandle add_vertex() override { return add_vertex(Vec3f(0.0f, 0.0f, 0.0f)); }
    HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
    FaceHandle add_face(const VHandles& v) override {
        if (v.size() < 3) {
            ++tooSmall;
            return FaceHandle();
        }
        for (const auto& h : v)
            if (h.idx() < 0 || static_cast<size_t>(h.idx()) >= g.positions.size()) {
                if (firstBadVertex < 0) firstBadVertex = h.idx() < 0 ? 0x7fffffff : h.idx();
                return FaceHandle();
            }
        if (v.size() > 3) ++polygonsFanned;
        for (size_t i = 1; i + 1 < v.size(); ++i)
            g.triangles.push_back({static_cast<uint32_t>(v[0].idx()), static_cast<uint32_t>(v[i].idx()),
                                   static_cast<uint32_t>(v[i + 1].idx())});
        return FaceHandle(static_cast<int>(faces++));
    }
    FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
    void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
    void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
    void set_face_texindex(FaceHandle, int) override {}
    void set_point(VertexHandle v, const Vec3f& p) override {
        if (valid(v)) g.positions[idx(v)] = {p[0], p[1], p[2]};
    }
    void set_halfedge(VertexHandle, HalfedgeHandle) override {}
    void set_normal(VertexHandle v, const Vec3f& n) override {
        if (!valid(v)) return;
        g.normals[idx(v)] = {n[0], n[1], n[2]};
        hasNormal[idx(v)] = true;
    }
    void set_normal(VertexHandle v, const Vec3d& n) override { set_normal(v, Vec3f(n)); }
    void set_color(VertexHandle v, const Vec3uc& c) override {
        setColor(v, glm::vec4(glm::vec3(c[0], c[1], c[2]) / 255.0f, 1.0f));
    }
    void set_color(VertexHandle v, const Vec4uc& c) override {
        setColor(v, glm::vec4(c[0], c[1], c[2], c[3]) / 255.0f);
    }
    void set_color(VertexHandle v, const Vec3f& c) override {
        setColor(v, glm::vec4(c[0], c[1], c[2], 1.0f));
    }
    void set_color(VertexHandle v, const Vec4f& c) override {
        setColor(v, glm::vec4(c[0], c[1], c[2], c[3]));
    }
    void set_texcoord(VertexHandle v, const Vec2f& t) override {
        if (!valid(v)) return;
        g.texcoords[idx(v)] = {t[0], t[1]};
        hasTexcoord[idx(v)] = true;
    }
    void set_status(VertexHandle, const Attributes::StatusInfo&) override {}
    void set_next(HalfedgeHandle, HalfedgeHandle) override {}
    void set_face(HalfedgeHandle, FaceHandle) override {}
    void request_face_texcoords2D() override {}
    void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
    void set_texcoord(VertexHandle v, const Vec3f& t) override { set_texcoord(v, Vec2f(t[0], t[1])); }
    void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
    void set_status(HalfedgeHandle, const Attributes::StatusInfo&) override {}
    void set_color(EdgeHandle, const Vec3uc&) override {}
    void set_color(EdgeHandle, const Vec4uc&) override {}
    void set_color(EdgeHandle, const Vec3f&) override {}
    void set_color(EdgeHandle, const Vec4f&) override {}
    void set_status(EdgeHandle, const Attributes::StatusInfo&) override {}
    void set_normal(FaceHandle, const Vec3f&) override {}
    void set_normal(FaceHandle, const Vec3d&) override {}
    void set_color(FaceHandle, const Vec3uc&) override {}
    void set_color(FaceHandle, const Vec4uc&) override {}
    void set_color(FaceHandle, const Vec3f&) override {}
    void set_color(FaceHandle, const Vec4f&) override {}
    void set_status(FaceHandle, const Attributes::StatusInfo&) override {}
    void add_texture_information(int, std::string) override {}
    bool is_triangle_mesh() const override { return false; }
    void reserve(unsigned int nV, unsigned int, unsigned int nF) override {
        g.positions.reserve(nV);
        g.triangles.reserve(nF);
    }
    size_t n_vertices() const override { return g.positions.size(); }
    size_t n_faces() const override { return faces; }
    size_t n_edges() const override { return 0; }

  private:
    bool valid(VertexHandle v) const {
        return v.idx() >= 0 && static_cast<size_t>(v.idx()) < g.positions.size();
    }
    static size_t idx(VertexHandle v) { return static_cast<size_t>(v.idx()); }
    void setColor(VertexHandle v, glm::vec4 c) {
        if (!valid(v)) return;
        g.colors[idx(v)] = c;
        hasColor[idx(v)] = true;
    }
};

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// A whole attribute is kept only when the reader delivered it for every vertex.
template <typename T> void keepIfComplete(std::vector<T>& values, const std::vector<bool>& present) {
    if (values.empty() || !std::all_of(present.begin(), present.end(), [](bool b) { return b; }))
        values.clear();
}

} // namespace

bool isMeshFormat(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl";
}

Scene importMeshFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) throw std::runtime_error(path + ": file not found");
    if (fs::is_directory(path, ec)) throw std::runtime_error(path + ": is a directory, not a mesh file");
    if (fs::file_size(path, ec) == 0) throw std::runtime_error(path + ": file is empty");

    CollectingImporter importer;
    IO::Options options = IO::Options::VertexNormal | IO::Options::VertexTexCoord | IO::Options::VertexColor;
    bool ok = false;
    {
        // OpenMesh's readers print their complaints; the error below says what matters.
        const bool wasEnabled = omerr().is_enabled();
        omerr().disable();
        omlog().disable();
        ok = IO::IOManager().read(path, importer, options);
        if (wasEnabled) omerr().enable();
        omlog().enable();
    }
    if (!ok)
        throw std::runtime_error(path + ": not a readable " + lowerExtension(path).substr(1) +
                                 " mesh (OpenMesh's reader failed)");

    if (importer.firstBadVertex >= 0)
        throw std::runtime_error(path + ": face " + std::to_string(importer.faces) + " refers to vertex " +
                                 std::to_string(importer.firstBadVertex) + ", which does not exist (" +
                                 std::to_string(importer.g.positions.size()) + " vertices)");
    SourceGeometry& g = importer.g;
    if (g.positions.empty())
        throw std::runtime_error(path + ": the file has no vertices (empty or not a mesh file)");
    for (size_t i = 0; i < g.positions.size(); ++i)
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(g.positions[i][k]))
                throw std::runtime_error(path + ": vertex " + std::to_string(i) +
                                         " has a position that is not finite (NaN or Inf)");
    keepIfComplete(g.normals, importer.hasNormal);
    keepIfComplete(g.texcoords, importer.hasTexcoord);
    keepIfComplete(g.colors, importer.hasColor);

    if (importer.tooSmall && g.triangles.empty())
        throw std::runtime_error(path + ": none of its " + std::to_string(importer.tooSmall) +
                                 " face(s) has 3 or more vertices (invalid faces)");
    Scene scene;
    scene.name = fs::path(path).stem().string();
    if (importer.tooSmall)
        scene.warnings.push_back(std::to_string(importer.tooSmall) +
                                 " face(s) with fewer than 3 vertices skipped");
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
