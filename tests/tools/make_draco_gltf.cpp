// Writes the KHR_draco_mesh_compression test file tests/data/gltf/draco_sphere.gltf: a UV sphere of radius 1
// (16 segments, 8 rings: 224 triangles, 114 vertices) with POSITION and NORMAL, Draco-compressed
// (edgebreaker, 14-bit positions, 10-bit normals) into one buffer view of an embedded (data: URI) buffer.
// The accessor counts, the POSITION min/max and the index count are those of the mesh Draco decodes back.
//
//   g++ -std=c++17 -O1 tests/tools/make_draco_gltf.cpp -ldraco -o /tmp/make_draco_gltf
//   /tmp/make_draco_gltf tests/data/gltf/draco_sphere.gltf
//
// Needs libdraco-dev (third_party/bootstrap.sh installs it) and nlohmann-json3-dev. The output is
// deterministic for one Draco version (1.5.5 made the committed file).
#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

std::string base64(const char* data, size_t n) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto* in = reinterpret_cast<const unsigned char*>(data);
    std::string out;
    size_t i = 0;
    for (; i + 2 < n; i += 3) {
        unsigned v = (in[i] << 16) | (in[i + 1] << 8) | in[i + 2];
        out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += t[v & 63];
    }
    if (i + 1 == n) {
        unsigned v = in[i] << 16;
        out += t[v >> 18], out += t[(v >> 12) & 63], out += "==";
    } else if (i + 2 == n) {
        unsigned v = (in[i] << 16) | (in[i + 1] << 8);
        out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += '=';
    }
    return out;
}

struct V3 {
    float x, y, z;
};

V3 onSphere(int ring, int seg, int rings, int segs) {
    const double theta = M_PI * ring / rings, phi = 2.0 * M_PI * seg / segs;
    return {static_cast<float>(std::sin(theta) * std::cos(phi)), static_cast<float>(std::cos(theta)),
            static_cast<float>(std::sin(theta) * std::sin(phi))};
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT.gltf\n", argv[0]);
        return 2;
    }
    const int segs = 16, rings = 8;
    std::vector<std::array<V3, 3>> tris;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segs; ++s) {
            V3 a = onSphere(r, s, rings, segs), b = onSphere(r + 1, s, rings, segs);
            V3 c = onSphere(r + 1, s + 1, rings, segs), d = onSphere(r, s + 1, rings, segs);
            if (r == 0) a = d = onSphere(0, 0, rings, segs);             // one north pole
            if (r == rings - 1) b = c = onSphere(rings, 0, rings, segs); // one south pole
            if (s + 1 == segs)
                c = onSphere(r + 1, 0, rings, segs), d = r == 0 ? d : onSphere(r, 0, rings, segs);
            if (r != rings - 1) tris.push_back({a, b, c});
            if (r != 0) tris.push_back({a, c, d});
        }
    draco::TriangleSoupMeshBuilder builder;
    builder.Start(static_cast<int>(tris.size()));
    const int pos = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    const int nrm = builder.AddAttribute(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32);
    for (size_t f = 0; f < tris.size(); ++f) {
        const auto& t = tris[f];
        builder.SetAttributeValuesForFace(pos, draco::FaceIndex(static_cast<uint32_t>(f)), &t[0], &t[1],
                                          &t[2]);
        builder.SetAttributeValuesForFace(nrm, draco::FaceIndex(static_cast<uint32_t>(f)), &t[0], &t[1],
                                          &t[2]);
    }
    std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    if (!mesh) return std::fprintf(stderr, "cannot build the mesh\n"), 1;
    const uint32_t posId = mesh->attribute(pos)->unique_id(), nrmId = mesh->attribute(nrm)->unique_id();

    draco::Encoder encoder;
    encoder.SetSpeedOptions(5, 5);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, 10);
    encoder.SetEncodingMethod(draco::MESH_EDGEBREAKER_ENCODING);
    draco::EncoderBuffer encoded;
    if (!encoder.EncodeMeshToBuffer(*mesh, &encoded).ok()) return std::fprintf(stderr, "cannot encode\n"), 1;

    // What a reader gets back: counts and bounds of the decoded mesh.
    draco::DecoderBuffer in;
    in.Init(encoded.data(), encoded.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&in);
    if (!decoded.ok()) return std::fprintf(stderr, "cannot decode\n"), 1;
    const draco::Mesh& back = *decoded.value();
    const draco::PointAttribute* bp = back.GetAttributeByUniqueId(posId);
    std::vector<float> lo(3, 1e30f), hi(3, -1e30f);
    for (uint32_t i = 0; i < back.num_points(); ++i) {
        float v[3];
        bp->ConvertValue<float>(bp->mapped_index(draco::PointIndex(i)), 3, v);
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
    }

    using nlohmann::json;
    const size_t bytes = encoded.size();
    json doc = {
        {"asset", {{"version", "2.0"}, {"generator", "Easel tests/tools/make_draco_gltf.cpp (Draco 1.5.5)"}}},
        {"extensionsUsed", {"KHR_draco_mesh_compression"}},
        {"extensionsRequired", {"KHR_draco_mesh_compression"}},
        {"buffers",
         json::array({{{"byteLength", bytes},
                       {"uri", "data:application/octet-stream;base64," + base64(encoded.data(), bytes)}}})},
        {"bufferViews", json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", bytes}}})},
        {"accessors",
         json::array({{{"componentType", 5126},
                       {"count", back.num_points()},
                       {"type", "VEC3"},
                       {"min", lo},
                       {"max", hi}},
                      {{"componentType", 5126}, {"count", back.num_points()}, {"type", "VEC3"}},
                      {{"componentType", 5123}, {"count", back.num_faces() * 3}, {"type", "SCALAR"}}})},
        {"meshes",
         json::array(
             {{{"name", "DracoSphere"},
               {"primitives",
                json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}},
                              {"indices", 2},
                              {"mode", 4},
                              {"extensions",
                               {{"KHR_draco_mesh_compression",
                                 {{"bufferView", 0},
                                  {"attributes", {{"POSITION", posId}, {"NORMAL", nrmId}}}}}}}}})}}})},
        {"nodes", json::array({{{"name", "Sphere"}, {"mesh", 0}}})},
        {"scenes", json::array({{{"nodes", {0}}}})},
        {"scene", 0}};
    std::ofstream(argv[1]) << doc.dump(1) << "\n";
    std::printf("%s: %u triangles, %u points, %zu Draco bytes\n", argv[1], back.num_faces(),
                back.num_points(), bytes);
    return 0;
}
