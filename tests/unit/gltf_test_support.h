#pragma once
// Helpers for the scene I/O tests: hand-made glTF files (data-URI buffers), scene comparison, the Khronos
// validator (node + tests/tools/node_modules/gltf-validator, installed by `npm install --prefix
// tests/tools`).
#include "io/scene_io.h"
#include "scene/scene.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <unistd.h>
#include <vector>

namespace easel::test {

using nlohmann::json;

// loadScene's error message for `path`, or "" when it loads.
inline std::string loadError(const std::string& path) {
    try {
        loadScene(path);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

inline std::string base64(const std::vector<unsigned char>& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        unsigned v = (in[i] << 16) | (in[i + 1] << 8) | in[i + 2];
        out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += t[v & 63];
    }
    if (i + 1 == in.size()) {
        unsigned v = in[i] << 16;
        out += t[v >> 18], out += t[(v >> 12) & 63], out += "==";
    } else if (i + 2 == in.size()) {
        unsigned v = (in[i] << 16) | (in[i + 1] << 8);
        out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += '=';
    }
    return out;
}

// Builds a glTF document with one embedded buffer.
struct GltfBuilder {
    json doc = {{"asset", {{"version", "2.0"}}}};
    std::vector<unsigned char> bin;

    int view(const void* data, size_t bytes) {
        while (bin.size() % 4) bin.push_back(0);
        doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}});
        auto* b = static_cast<const unsigned char*>(data);
        bin.insert(bin.end(), b, b + bytes);
        return static_cast<int>(doc["bufferViews"].size() - 1);
    }
    int accessor(const void* data, size_t count, int componentType, const char* type, size_t elemBytes) {
        int v = view(data, count * elemBytes);
        doc["accessors"].push_back(
            {{"bufferView", v}, {"componentType", componentType}, {"count", count}, {"type", type}});
        return static_cast<int>(doc["accessors"].size() - 1);
    }
    int positions(const std::vector<glm::vec3>& p) {
        int a = accessor(p.data(), p.size(), 5126, "VEC3", 12);
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (auto& q : p) lo = glm::min(lo, q), hi = glm::max(hi, q);
        doc["accessors"][static_cast<size_t>(a)]["min"] = {lo.x, lo.y, lo.z};
        doc["accessors"][static_cast<size_t>(a)]["max"] = {hi.x, hi.y, hi.z};
        return a;
    }
    int vec3s(const std::vector<glm::vec3>& p) { return accessor(p.data(), p.size(), 5126, "VEC3", 12); }
    int indices32(const std::vector<uint32_t>& i) { return accessor(i.data(), i.size(), 5125, "SCALAR", 4); }
    int indices16(const std::vector<uint16_t>& i) { return accessor(i.data(), i.size(), 5123, "SCALAR", 2); }
    int indices8(const std::vector<uint8_t>& i) { return accessor(i.data(), i.size(), 5121, "SCALAR", 1); }

    // One mesh, one node, one scene around the primitive.
    void single(json primitive) {
        doc["meshes"] = json::array({{{"primitives", json::array({primitive})}}});
        doc["nodes"] = json::array({{{"mesh", 0}}});
        doc["scenes"] = json::array({{{"nodes", {0}}}});
        doc["scene"] = 0;
    }

    std::string write(const std::string& path) {
        json d = doc;
        if (!bin.empty())
            d["buffers"] = json::array({{{"byteLength", bin.size()},
                                         {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
        std::ofstream(path) << d.dump(1);
        return path;
    }
};

inline std::string tempDir(const std::string& name) {
    auto dir =
        std::filesystem::temp_directory_path() / ("easel_io_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir.string();
}

inline std::vector<unsigned char> fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <typename T> bool bitEqual(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Geometry, as a file would hold it: per source vertex positions etc., and the source triangles.
inline void expectSamePrimitive(const Primitive& a, const Primitive& b, const std::string& where) {
    SCOPED_TRACE(where);
    ASSERT_EQ(a.mesh.n_vertices(), b.mesh.n_vertices());
    ASSERT_EQ(a.triangles, b.triangles);
    EXPECT_EQ(a.sourceTriangles, b.sourceTriangles);
    EXPECT_EQ(a.sourceVertex, b.sourceVertex);
    EXPECT_EQ(a.sourceVertexCount, b.sourceVertexCount);
    EXPECT_EQ(a.material, b.material);
    EXPECT_EQ(a.hasNormals, b.hasNormals);
    EXPECT_EQ(a.hasTexcoords, b.hasTexcoords);
    EXPECT_EQ(a.hasColors, b.hasColors);
    size_t bad = 0;
    for (auto v : a.mesh.vertices()) {
        bad += !bitEqual(a.mesh.point(v), b.mesh.point(v));
        bad += !bitEqual(a.mesh.normal(v), b.mesh.normal(v));
        if (a.hasTexcoords) bad += !bitEqual(a.mesh.texcoord2D(v), b.mesh.texcoord2D(v));
        if (a.hasColors) bad += !bitEqual(a.mesh.color(v), b.mesh.color(v));
    }
    EXPECT_EQ(bad, 0u) << "vertex attributes differ";
    EXPECT_EQ(a.tangents, b.tangents);
    EXPECT_EQ(a.texcoords1, b.texcoords1);
    EXPECT_TRUE(a.painted == b.painted);
    EXPECT_TRUE(a.keys == b.keys);
    EXPECT_EQ(a.joints, b.joints);
    EXPECT_EQ(a.jointWeights, b.jointWeights);
    EXPECT_TRUE(a.targets == b.targets);
}

inline void expectSameScene(const Scene& a, const Scene& b) {
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    EXPECT_EQ(a.roots, b.roots);
    for (size_t i = 0; i < a.nodes.size(); ++i) {
        SCOPED_TRACE("node " + std::to_string(i));
        const Node &x = a.nodes[i], &y = b.nodes[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.children, y.children);
        EXPECT_EQ(x.mesh, y.mesh);
        EXPECT_EQ(x.camera, y.camera);
        EXPECT_EQ(x.light, y.light);
        EXPECT_EQ(x.visible, y.visible);
        EXPECT_EQ(x.transform.useMatrix, y.transform.useMatrix);
        EXPECT_TRUE(bitEqual(x.transform.translation, y.transform.translation));
        EXPECT_TRUE(bitEqual(x.transform.rotation, y.transform.rotation));
        EXPECT_TRUE(bitEqual(x.transform.scale, y.transform.scale));
        EXPECT_TRUE(bitEqual(x.transform.matrix, y.transform.matrix));
        EXPECT_EQ(x.skin, y.skin);
        EXPECT_EQ(x.weights, y.weights);
    }
    EXPECT_TRUE(a.skins == b.skins);
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (size_t m = 0; m < a.meshes.size(); ++m) {
        EXPECT_EQ(a.meshes[m].name, b.meshes[m].name);
        EXPECT_EQ(a.meshes[m].weights, b.meshes[m].weights);
        ASSERT_EQ(a.meshes[m].primitives.size(), b.meshes[m].primitives.size());
        for (size_t p = 0; p < a.meshes[m].primitives.size(); ++p)
            expectSamePrimitive(a.meshes[m].primitives[p], b.meshes[m].primitives[p],
                                "mesh " + std::to_string(m) + " primitive " + std::to_string(p));
    }
    ASSERT_EQ(a.materials.size(), b.materials.size());
    for (size_t i = 0; i < a.materials.size(); ++i)
        EXPECT_TRUE(a.materials[i] == b.materials[i]) << "material " << i;
    ASSERT_EQ(a.textures.size(), b.textures.size());
    for (size_t i = 0; i < a.textures.size(); ++i) {
        EXPECT_EQ(a.textures[i].encoded, b.textures[i].encoded) << "texture " << i;
        EXPECT_EQ(a.textures[i].pixels, b.textures[i].pixels) << "texture " << i;
        EXPECT_EQ(a.textures[i].wrapS, b.textures[i].wrapS);
        EXPECT_EQ(a.textures[i].magFilter, b.textures[i].magFilter);
    }
    ASSERT_EQ(a.cameras.size(), b.cameras.size());
    for (size_t i = 0; i < a.cameras.size(); ++i) {
        EXPECT_EQ(a.cameras[i].orthographic, b.cameras[i].orthographic);
        EXPECT_TRUE(bitEqual(a.cameras[i].yfov, b.cameras[i].yfov));
        EXPECT_TRUE(bitEqual(a.cameras[i].znear, b.cameras[i].znear));
    }
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (size_t i = 0; i < a.lights.size(); ++i) {
        EXPECT_EQ(a.lights[i].type, b.lights[i].type);
        EXPECT_TRUE(bitEqual(a.lights[i].color, b.lights[i].color));
        EXPECT_TRUE(bitEqual(a.lights[i].intensity, b.lights[i].intensity));
        EXPECT_TRUE(bitEqual(a.lights[i].outerConeAngle, b.lights[i].outerConeAngle));
        EXPECT_EQ(a.lights[i].castShadows, b.lights[i].castShadows);
    }
    EXPECT_EQ(a.stylization.style, b.stylization.style);
    EXPECT_TRUE(a.stylization.params == b.stylization.params);
    EXPECT_TRUE(a.paramTracks == b.paramTracks);
    EXPECT_TRUE(bitEqual(a.timeline.fps, b.timeline.fps));
    EXPECT_EQ(a.timeline.firstFrame, b.timeline.firstFrame);
    EXPECT_EQ(a.timeline.lastFrame, b.timeline.lastFrame);
    EXPECT_TRUE(bitEqual(a.timeline.time, b.timeline.time));
}

// The Khronos validator's report for a file, or nullopt when node or the package is not installed.
struct ValidatorReport {
    int errors = -1;
    long triangles = -1;
    std::string codes;
};
inline bool validatorAvailable() {
    static const bool ok =
        std::system("node --version > /dev/null 2>&1") == 0 &&
        std::filesystem::exists(std::string(EASEL_SOURCE_DIR) + "/tests/tools/node_modules/gltf-validator");
    return ok;
}
inline std::optional<ValidatorReport> validate(const std::string& file) {
    if (!validatorAvailable()) return std::nullopt;
    const std::string out = file + ".validator.json";
    const std::string cmd = "node '" + std::string(EASEL_SOURCE_DIR) + "/tests/tools/validate.js' '" + file +
                            "' > '" + out + "' 2>/dev/null";
    int rc = std::system(cmd.c_str());
    (void)rc;
    std::ifstream in(out);
    json j = json::parse(in, nullptr, false);
    std::filesystem::remove(out);
    if (j.is_discarded() || !j.contains("errors"))
        return ValidatorReport{}; // errors = -1: the validator failed
    ValidatorReport r;
    r.errors = j["errors"].get<int>();
    r.triangles = j["triangles"].get<long>();
    r.codes = j["codes"].dump();
    return r;
}

} // namespace easel::test
