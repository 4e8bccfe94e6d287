#include "render/mesh_cache.h"

#include <vector>

namespace easel::render {

namespace {
constexpr GLuint kControlLocation = 4; // attributes 4..7: pigment, substrate, edge, abstraction
constexpr GLuint kTangentLocation = 8;
} // namespace

GpuPrimitive& MeshCache::get(const Primitive& p) {
    auto it = cache_.find(&p);
    if (it != cache_.end() && it->second.serial == p.serial.value()) {
        if (it->second.poseVersion != p.poseVersion) uploadPose(it->second, p);
        return it->second;
    }
    if (it != cache_.end()) {
        // Another primitive lived at this address (freed, or assigned over): its copy is not this one's.
        ++stats_.staleReplaced;
        it->second = GpuPrimitive{};
    }
    GpuPrimitive& g = cache_[&p];
    upload(g, p);
    return g;
}

void MeshCache::upload(GpuPrimitive& g, const Primitive& p) {
    const TriMesh& m = p.mesh;
    const size_t n = m.n_vertices();
    g.vertexCount = n;
    g.serial = p.serial.value();
    g.vao = gpu::VertexArray::create();
    static_assert(sizeof(TriMesh::Point) == 3 * sizeof(float) && sizeof(glm::vec3) == sizeof(TriMesh::Point));
    // A posed primitive draws its pose, in buffers that later poses update in place.
    const bool posed = p.posedPositions.size() == n && p.posedNormals.size() == n && n > 0;
    g.poseVersion = p.poseVersion;
    g.positions = gpu::Buffer(n * sizeof(TriMesh::Point),
                              posed ? static_cast<const void*>(p.posedPositions.data())
                              : n   ? static_cast<const void*>(m.points())
                                    : nullptr,
                              p.deformable());
    g.dynamicGeometry = p.deformable();
    g.vao.attribute(0, g.positions, 3, sizeof(TriMesh::Point));
    g.normals = gpu::Buffer(n * sizeof(TriMesh::Normal),
                            posed                         ? static_cast<const void*>(p.posedNormals.data())
                            : n && m.has_vertex_normals() ? static_cast<const void*>(m.vertex_normals())
                                                          : nullptr,
                            p.deformable());
    g.vao.attribute(1, g.normals, 3, sizeof(TriMesh::Normal));
    g.texcoords = gpu::Buffer(n * sizeof(TriMesh::TexCoord2D),
                              n && m.has_vertex_texcoords2D() ? m.texcoords2D() : nullptr, false);
    g.vao.attribute(2, g.texcoords, 2, sizeof(TriMesh::TexCoord2D));
    g.colors = gpu::Buffer(n * sizeof(TriMesh::Color),
                           n && m.has_vertex_colors() ? m.vertex_colors() : nullptr, false);
    g.vao.attribute(3, g.colors, 4, sizeof(TriMesh::Color));
    // Tangents at attribute 8 on their own binding index (12: clear of the control maps' 8..11).
    glDisableVertexArrayAttrib(g.vao.id(), kTangentLocation);
    size_t tangentBytes = 0;
    if (n && p.tangents.size() == n) {
        g.tangents = gpu::Buffer(n * sizeof(glm::vec4), p.tangents.data(), false);
        glVertexArrayVertexBuffer(g.vao.id(), 12, g.tangents.id(), 0, sizeof(glm::vec4));
        glEnableVertexArrayAttrib(g.vao.id(), kTangentLocation);
        glVertexArrayAttribFormat(g.vao.id(), kTangentLocation, 4, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(g.vao.id(), kTangentLocation, 12);
        tangentBytes = n * sizeof(glm::vec4);
    }
    size_t bytes = tangentBytes + n * (sizeof(TriMesh::Point) + sizeof(TriMesh::Normal) +
                                       sizeof(TriMesh::TexCoord2D) + sizeof(TriMesh::Color));
    std::vector<uint32_t> idx;
    idx.reserve(p.triangles.size() * 3);
    for (const auto& t : p.triangles)
        if (t[0] < n && t[1] < n && t[2] < n) idx.insert(idx.end(), t.begin(), t.end());
    g.indices = gpu::Buffer(idx.size() * sizeof(uint32_t), idx.data(), false);
    g.vao.indices(g.indices);
    g.indexCount = static_cast<GLsizei>(idx.size());
    bytes += idx.size() * sizeof(uint32_t);
    for (int c = 0; c < kControlMapCount; ++c) {
        auto map = static_cast<ControlMap>(c);
        g.controls[static_cast<size_t>(c)] = gpu::Buffer();
        // Disabled attribute arrays read the generic value 0 set by the scene pass: no buffer needed.
        glDisableVertexArrayAttrib(g.vao.id(), kControlLocation + static_cast<GLuint>(c));
        if (p.painted.painted(map) && p.painted.values(map).size() == n) {
            const auto& v = p.painted.values(map);
            g.controls[static_cast<size_t>(c)] = gpu::Buffer(n * sizeof(glm::vec3), v.data(), true);
            g.vao.attribute(kControlLocation + static_cast<GLuint>(c), g.controls[static_cast<size_t>(c)], 3,
                            sizeof(glm::vec3));
            bytes += n * sizeof(glm::vec3);
        }
    }
    ++stats_.primitivesUploaded;
    stats_.bytesUploaded += bytes;
}

void MeshCache::uploadPose(GpuPrimitive& g, const Primitive& p) {
    const size_t n = g.vertexCount;
    g.poseVersion = p.poseVersion;
    if (p.posedPositions.size() != n || p.posedNormals.size() != n || n == 0) return;
    if (!g.dynamicGeometry || n != p.vertexCount()) { // made before the primitive could deform: start over
        upload(g, p);
        return;
    }
    g.positions.update(0, n * sizeof(glm::vec3), p.posedPositions.data());
    g.normals.update(0, n * sizeof(glm::vec3), p.posedNormals.data());
    ++stats_.poseUploads;
    stats_.bytesUploaded += 2 * n * sizeof(glm::vec3);
}

void MeshCache::updateControls(const Primitive& p, ControlMap map, size_t first, size_t count) {
    auto it = cache_.find(&p);
    if (it == cache_.end() || it->second.serial != p.serial.value()) return; // uploaded in full when drawn
    GpuPrimitive& g = it->second;
    auto c = static_cast<size_t>(map);
    const auto& v = p.painted.values(map);
    if (v.size() != g.vertexCount) {
        // The map was cleared (or never painted): go back to the constant.
        g.controls[c] = gpu::Buffer();
        glDisableVertexArrayAttrib(g.vao.id(), kControlLocation + static_cast<GLuint>(c));
        return;
    }
    if (!g.controls[c]) {
        g.controls[c] = gpu::Buffer(g.vertexCount * sizeof(glm::vec3), v.data(), true);
        // A fresh binding index per map keeps the other attributes' bindings untouched.
        GLuint loc = kControlLocation + static_cast<GLuint>(c);
        GLuint binding = 8 + static_cast<GLuint>(c);
        glVertexArrayVertexBuffer(g.vao.id(), binding, g.controls[c].id(), 0, sizeof(glm::vec3));
        glEnableVertexArrayAttrib(g.vao.id(), loc);
        glVertexArrayAttribFormat(g.vao.id(), loc, 3, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(g.vao.id(), loc, binding);
        stats_.bytesUploaded += g.vertexCount * sizeof(glm::vec3);
        ++stats_.controlRangeUploads;
        return;
    }
    if (first >= v.size()) return;
    count = std::min(count, v.size() - first);
    g.controls[c].update(first * sizeof(glm::vec3), count * sizeof(glm::vec3), v.data() + first);
    stats_.bytesUploaded += count * sizeof(glm::vec3);
    ++stats_.controlRangeUploads;
}

void MeshCache::updateAllControls(const Primitive& p) {
    for (int c = 0; c < kControlMapCount; ++c)
        updateControls(p, static_cast<ControlMap>(c), 0, p.vertexCount());
}

size_t MeshCache::gpuBytes() const {
    size_t n = 0;
    for (const auto& [p, g] : cache_) {
        n += g.positions.size() + g.normals.size() + g.texcoords.size() + g.colors.size() + g.indices.size() +
             g.tangents.size();
        for (const auto& c : g.controls) n += c.size();
    }
    return n;
}

} // namespace easel::render
