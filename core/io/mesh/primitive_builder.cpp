#include "io/mesh/primitive_builder.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <cmath>
#include <type_traits>

namespace easel {
namespace {

bool isDegenerate(const std::array<uint32_t, 3>& t) {
    return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
}

// OpenMesh reports every refused face on its error stream; the importer handles them, so silence it.
class QuietOpenMesh {
  public:
    QuietOpenMesh() : wasEnabled_(omerr().is_enabled()) { omerr().disable(); }
    ~QuietOpenMesh() {
        if (wasEnabled_) omerr().enable();
    }
    QuietOpenMesh(const QuietOpenMesh&) = delete;
    QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

  private:
    bool wasEnabled_;
};

} // namespace

std::vector<glm::vec3> angleWeightedNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<std::array<uint32_t, 3>>& triangles) {
    std::vector<glm::vec3> sum(positions.size(), glm::vec3(0.0f));
    for (const auto& t : triangles) {
        if (isDegenerate(t)) continue;
        const glm::vec3 p[3] = {positions[t[0]], positions[t[1]], positions[t[2]]};
        glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        float len = glm::length(n);
        if (!(len > 0.0f) || !std::isfinite(len)) continue;
        n /= len;
        for (int i = 0; i < 3; ++i) {
            glm::vec3 a = p[(i + 1) % 3] - p[i], b = p[(i + 2) % 3] - p[i];
            float la = glm::length(a), lb = glm::length(b);
            if (!(la > 0.0f) || !(lb > 0.0f)) continue;
            float c = glm::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f);
            sum[t[static_cast<size_t>(i)]] += n * std::acos(c);
        }
    }
    for (auto& n : sum) {
        float len = glm::length(n);
        n = (len > 0.0f && std::isfinite(len)) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return sum;
}

void buildPrimitive(SourceGeometry g, BuildStats& stats, Primitive& p) {
    const size_t n = g.positions.size();
    p.hasNormals = g.normals.size() == n && n > 0;
    p.hasTexcoords = g.texcoords.size() == n && n > 0;
    p.hasColors = g.colors.size() == n && n > 0;
    if (!p.hasNormals) g.normals = angleWeightedNormals(g.positions, g.triangles);
    const bool hasTangents = g.tangents.size() == n && n > 0;
    const bool hasTexcoords1 = g.texcoords1.size() == n && n > 0;

    TriMesh& m = p.mesh;
    // Edges = (3 faces + boundary edges) / 2; boundary edges are at most about one per vertex.
    m.reserve(n, g.triangles.size() * 3 / 2 + n / 2 + 16, g.triangles.size());
    p.sourceVertex.reserve(n);
    auto addVertex = [&](uint32_t s) {
        const glm::vec3& q = g.positions[s];
        auto vh = m.add_vertex(TriMesh::Point(q.x, q.y, q.z));
        const glm::vec3& nn = g.normals[s];
        m.set_normal(vh, TriMesh::Normal(nn.x, nn.y, nn.z));
        if (p.hasTexcoords) m.set_texcoord2D(vh, TriMesh::TexCoord2D(g.texcoords[s].x, g.texcoords[s].y));
        const glm::vec4 c = p.hasColors ? g.colors[s] : glm::vec4(1.0f);
        m.set_color(vh, TriMesh::Color(c.r, c.g, c.b, c.a));
        if (hasTangents) p.tangents.push_back(g.tangents[s]);
        if (hasTexcoords1) p.texcoords1.push_back(g.texcoords1[s]);
        p.sourceVertex.push_back(s);
        return vh;
    };
    for (uint32_t s = 0; s < n; ++s) addVertex(s);

    QuietOpenMesh quiet;
    p.triangles.reserve(g.triangles.size());
    for (const auto& t : g.triangles) {
        bool degenerate = isDegenerate(t);
        OpenMesh::FaceHandle fh;
        if (!degenerate)
            fh = m.add_face(OpenMesh::VertexHandle(static_cast<int>(t[0])),
                            OpenMesh::VertexHandle(static_cast<int>(t[1])),
                            OpenMesh::VertexHandle(static_cast<int>(t[2])));
        if (fh.is_valid()) {
            p.triangles.push_back(t);
            continue;
        }
        // Refused or degenerate: the triangle gets its own three vertices, so it is never lost.
        if (degenerate)
            ++stats.degenerateTriangles;
        else
            ++stats.separatedTriangles;
        stats.duplicatedVertices += 3;
        OpenMesh::VertexHandle v0 = addVertex(t[0]), v1 = addVertex(t[1]), v2 = addVertex(t[2]);
        m.add_face(v0, v1, v2);
        p.triangles.push_back({static_cast<uint32_t>(v0.idx()), static_cast<uint32_t>(v1.idx()),
                               static_cast<uint32_t>(v2.idx())});
    }

    // Per-vertex data of the source, given to every OpenMesh copy of its vertex.
    auto perVertex = [&](const auto& src) {
        std::decay_t<decltype(src)> dst;
        if (src.size() != n || n == 0) return dst;
        dst.reserve(p.sourceVertex.size());
        for (uint32_t s : p.sourceVertex) dst.push_back(src[s]);
        return dst;
    };
    p.joints = perVertex(g.joints);
    p.jointWeights = perVertex(g.jointWeights);
    if (p.joints.empty() || p.jointWeights.size() != p.joints.size())
        p.joints.clear(), p.jointWeights.clear();
    for (const MorphTarget& t : g.targets)
        p.targets.push_back({perVertex(t.positions), perVertex(t.normals)});

    for (int c = 0; c < kControlMapCount; ++c) {
        const auto& src = g.painted[static_cast<size_t>(c)];
        if (src.size() != n || n == 0) continue;
        auto& dst = p.painted.ensure(static_cast<ControlMap>(c), m.n_vertices());
        for (size_t v = 0; v < dst.size(); ++v) dst[v] = src[p.sourceVertex[v]];
    }
    p.sourceVertexCount = static_cast<uint32_t>(n);
    p.sourceTriangles = std::move(g.triangles);
}

bool hasSourceMapping(const Primitive& p) {
    if (p.sourceVertex.size() != p.mesh.n_vertices() || p.sourceTriangles.size() != p.triangles.size())
        return false;
    if (p.mesh.n_vertices() < p.sourceVertexCount) return false;
    for (size_t v = 0; v < p.sourceVertex.size(); ++v) {
        if (p.sourceVertex[v] >= p.sourceVertexCount) return false;
        if (v < p.sourceVertexCount && p.sourceVertex[v] != v) return false;
    }
    return true;
}

} // namespace easel
