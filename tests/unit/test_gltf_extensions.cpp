// glTF files the importer used to refuse or lose parts of (a render TD's findings):
// - a scene without nodes, a file without scenes or nodes: an empty scene; meshes no node draws are kept
//   and saved again;
// - KHR_draco_mesh_compression: decoded, with the validator's triangle count; saved uncompressed;
// - extensions Easel does not interpret (KHR_materials_clearcoat, _specular, _transmission, vendor ones):
//   kept on load and written back on save, texture references still naming the same textures, and the
//   Khronos validator finding no new error.
// Files: tests/data/gltf (SceneWithoutNodes.gltf from assimp-testmodels; draco_sphere.gltf from
// tests/tools/make_draco_gltf.cpp; extensions.gltf from tests/data/gltf/make_extensions_gltf.py).
#include "gltf_test_support.h"
#include "io/scene_io.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <set>

using namespace easel;
using namespace easel::test;
namespace fs = std::filesystem;

namespace {

const std::string kData = std::string(EASEL_TEST_DATA) + "/gltf";
const std::string kModels = "/usr/share/assimp/models/glTF2";

json readJson(const std::string& path) {
    return json::parse(std::ifstream(path));
}

void writeJson(const json& doc, const std::string& path) {
    std::ofstream(path) << doc.dump(1);
}

bool warned(const Scene& s, const std::string& part) {
    return std::any_of(s.warnings.begin(), s.warnings.end(),
                       [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

std::string allWarnings(const Scene& s) {
    std::string out;
    for (const auto& w : s.warnings) out += w + "\n";
    return out;
}

std::set<std::string> names(const json& doc, const char* key) {
    std::set<std::string> out;
    if (doc.contains(key))
        for (const auto& n : doc[key]) out.insert(n.get<std::string>());
    return out;
}

std::vector<unsigned char> unbase64(const std::string& text) {
    std::vector<unsigned char> out;
    unsigned bits = 0, n = 0;
    for (char c : text) {
        const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const char* p = std::strchr(t, c);
        if (c == '=' || !p || !c) break;
        bits = (bits << 6) | static_cast<unsigned>(p - t);
        if ((n += 6) >= 8) out.push_back(static_cast<unsigned char>(bits >> (n -= 8)));
    }
    return out;
}

void writeGlb(const json& doc, std::vector<unsigned char> bin, const std::string& path) {
    std::string text = doc.dump();
    while (text.size() % 4) text.push_back(' ');
    while (bin.size() % 4) bin.push_back(0);
    std::vector<unsigned char> out;
    auto u32 = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
    };
    u32(0x46546C67u);
    u32(2);
    u32(static_cast<uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
    u32(static_cast<uint32_t>(text.size()));
    u32(0x4E4F534Au);
    out.insert(out.end(), text.begin(), text.end());
    u32(static_cast<uint32_t>(bin.size()));
    u32(0x004E4942u);
    out.insert(out.end(), bin.begin(), bin.end());
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
}

class GltfExtensions : public ::testing::Test {
  protected:
    std::string dir = tempDir("extensions");
    void TearDown() override { fs::remove_all(dir); }
};

// ---------------------------------------------------------------------------------------------------------
// 1. Scenes without nodes

TEST_F(GltfExtensions, ASceneWithoutNodesLoadsAsAnEmptySceneAndSaves) {
    std::vector<std::string> files = {kData + "/SceneWithoutNodes.gltf"};
    if (fs::exists(kModels)) files.push_back(kModels + "/TestNoRootNode/SceneWithoutNodes.gltf");
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        Scene s;
        ASSERT_NO_THROW(s = loadScene(file));
        EXPECT_TRUE(s.nodes.empty());
        EXPECT_TRUE(s.roots.empty());
        EXPECT_EQ(s.triangleCount(), 0u);
        EXPECT_FALSE(s.bounds().has_value());
        const json info = sceneInfo(s); // what `easel info` prints
        EXPECT_EQ(info["nodes"], 0);
        EXPECT_EQ(info["triangles"], 0);
        for (const char* ext : {".gltf", ".glb"}) {
            const std::string out = dir + "/empty" + ext;
            ASSERT_NO_THROW(saveScene(s, out));
            Scene again = loadScene(out);
            EXPECT_TRUE(again.nodes.empty());
            expectSameScene(s, again);
            if (auto r = validate(out)) {
                EXPECT_EQ(r->errors, 0) << ext << " " << r->codes;
            }
        }
        const json saved = readJson(dir + "/empty.gltf");
        ASSERT_EQ(saved["scenes"].size(), 1u);
        EXPECT_FALSE(saved["scenes"][0].contains("nodes")) << "glTF: scene.nodes has at least one element";
        EXPECT_FALSE(saved.contains("nodes"));
    }
}

// Meshes no node draws (a file with no scene and no nodes, as exporters write mesh libraries) are kept in the
// model, with a warning, and a save writes them back.
TEST_F(GltfExtensions, MeshesNoNodeDrawsAreKeptAndSaved) {
    GltfBuilder b;
    const std::vector<glm::vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    b.doc["meshes"] =
        json::array({{{"name", "Loose"},
                      {"primitives", json::array({{{"attributes", {{"POSITION", b.positions(quad)}}},
                                                   {"indices", b.indices16({0, 1, 2, 0, 2, 3})}}})}}});
    const std::string in = b.write(dir + "/loose.gltf");
    if (auto r = validate(in)) {
        EXPECT_EQ(r->errors, 0) << r->codes;
    }
    Scene s;
    ASSERT_NO_THROW(s = loadScene(in));
    EXPECT_TRUE(s.nodes.empty());
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].name, "Loose");
    EXPECT_EQ(s.triangleCount(), 2u);
    EXPECT_TRUE(warned(s, "/meshes/0: 1 of the 1 mesh(es) are drawn by no node")) << allWarnings(s);
    EXPECT_EQ(sceneInfo(s)["meshes"], 1);
    for (const char* ext : {".gltf", ".glb"}) {
        const std::string out = dir + "/loose_saved" + ext;
        saveScene(s, out);
        Scene again = loadScene(out);
        ASSERT_EQ(again.meshes.size(), 1u);
        EXPECT_EQ(again.meshes[0].name, "Loose");
        expectSameScene(s, again);
        if (auto r = validate(out)) {
            EXPECT_EQ(r->errors, 0) << ext << " " << r->codes;
            EXPECT_EQ(r->triangles, 2); // the validator counts the triangles of every mesh
        }
    }
}

// A scene that lists no nodes although the file has some: the scene is empty, the nodes are kept outside it,
// and the saved file says the same (the exporter does not promote them to roots).
TEST_F(GltfExtensions, AnEmptySceneStaysEmptyWhenTheFileHasNodes) {
    GltfBuilder b;
    b.single({{"attributes", {{"POSITION", b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})}}}});
    b.doc["scenes"] = json::array({json::object()});
    Scene s = loadScene(b.write(dir + "/outside.gltf"));
    EXPECT_EQ(s.nodes.size(), 1u);
    EXPECT_TRUE(s.roots.empty());
    EXPECT_TRUE(warned(s, "/scenes/0/nodes: the scene has no nodes")) << allWarnings(s);
    const std::string out = dir + "/outside_saved.gltf";
    saveScene(s, out);
    const json saved = readJson(out);
    EXPECT_FALSE(saved["scenes"][0].contains("nodes"));
    EXPECT_EQ(saved["nodes"].size(), 1u);
    Scene again = loadScene(out);
    EXPECT_TRUE(again.roots.empty());
    EXPECT_EQ(again.nodes.size(), 1u);
    if (auto r = validate(out)) {
        EXPECT_EQ(r->errors, 0) << r->codes;
    }

    // Nodes but no scene at all: every parentless node is shown, as before.
    b.doc.erase("scenes");
    b.doc.erase("scene");
    Scene noScene = loadScene(b.write(dir + "/noscene.gltf"));
    EXPECT_EQ(noScene.roots, std::vector<int>{0});
    EXPECT_TRUE(warned(noScene, "the file has no scene; every parentless node is shown"));

    // Nothing at all but the asset: an empty scene.
    GltfBuilder bare;
    Scene nothing;
    ASSERT_NO_THROW(nothing = loadScene(bare.write(dir + "/bare.gltf")));
    EXPECT_TRUE(nothing.nodes.empty() && nothing.meshes.empty());
}

// ---------------------------------------------------------------------------------------------------------
// 2. KHR_draco_mesh_compression

TEST_F(GltfExtensions, DracoMeshesLoadWithTheirTriangles) {
    const std::string file = kData + "/draco_sphere.gltf";
    if (auto r = validate(file)) {
        EXPECT_EQ(r->errors, 0) << r->codes;
        EXPECT_EQ(r->triangles, 224);
    }
    Scene s;
    ASSERT_NO_THROW(s = loadScene(file));
    ASSERT_EQ(s.meshes.size(), 1u);
    ASSERT_EQ(s.meshes[0].primitives.size(), 1u);
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_EQ(s.triangleCount(), 224u); // 16 segments x 8 rings, one vertex per pole
    EXPECT_EQ(p.sourceVertexCount, 114u);
    EXPECT_TRUE(p.hasNormals);
    for (auto v : p.mesh.vertices()) { // 14-bit positions on the unit sphere; normals = positions
        const auto& q = p.mesh.point(v);
        EXPECT_NEAR(q.norm(), 1.0f, 2e-3f);
        EXPECT_GT((p.mesh.normal(v) | q), 0.99f);
    }
    EXPECT_FALSE(warned(s, "draco")) << allWarnings(s);
    EXPECT_FALSE(warned(s, "KHR_draco")) << allWarnings(s);

    // The same file as a GLB (the Draco data in the BIN chunk) loads the same mesh.
    {
        json d = readJson(file);
        const std::string uri = d["buffers"][0]["uri"];
        const std::vector<unsigned char> bin = unbase64(uri.substr(uri.find(',') + 1));
        d["buffers"][0].erase("uri");
        const std::string glb = dir + "/sphere_draco.glb";
        writeGlb(d, bin, glb);
        if (auto r = validate(glb)) {
            EXPECT_EQ(r->errors, 0) << r->codes;
        }
        Scene g;
        ASSERT_NO_THROW(g = loadScene(glb));
        expectSameScene(s, g);
    }

    // Saved uncompressed, and the file does not claim the extension.
    for (const char* ext : {".gltf", ".glb"}) {
        const std::string out = dir + "/sphere" + ext;
        saveScene(s, out);
        Scene again = loadScene(out);
        EXPECT_EQ(again.triangleCount(), 224u);
        expectSameScene(s, again);
        if (auto r = validate(out)) {
            EXPECT_EQ(r->errors, 0) << ext << " " << r->codes;
            EXPECT_EQ(r->triangles, 224);
        }
    }
    const json saved = readJson(dir + "/sphere.gltf");
    EXPECT_FALSE(names(saved, "extensionsUsed").count("KHR_draco_mesh_compression"));
    EXPECT_FALSE(saved.contains("extensionsRequired"));
    EXPECT_FALSE(saved["meshes"][0]["primitives"][0].contains("extensions"));
    EXPECT_TRUE(saved["accessors"][saved["meshes"][0]["primitives"][0]["indices"].get<size_t>()].contains(
        "bufferView"));
}

TEST_F(GltfExtensions, TheAssimpDracoEngineLoadsWithTheValidatorsCount) {
    const std::string file = kModels + "/draco/2CylinderEngine.gltf";
    if (!fs::exists(file)) GTEST_SKIP() << "assimp-testmodels not installed";
    Scene s;
    ASSERT_NO_THROW(s = loadScene(file));
    EXPECT_EQ(s.triangleCount(), 65311u); // gltf-validator 2.0.0-dev.3.10, info.totalTriangleCount
    if (auto r = validate(file)) {
        EXPECT_EQ(static_cast<long>(s.triangleCount()), r->triangles);
    }
    const std::string out = dir + "/engine.glb";
    saveScene(s, out);
    EXPECT_EQ(loadScene(out).triangleCount(), s.triangleCount());
    if (auto r = validate(out)) {
        EXPECT_EQ(r->errors, 0) << r->codes;
        EXPECT_EQ(r->triangles, 65311);
    }
}

// Broken Draco data or references are refused with the file, the field and the problem.
TEST_F(GltfExtensions, BrokenDracoIsRefusedNamingTheField) {
    const json good = readJson(kData + "/draco_sphere.gltf");
    const std::string ext = "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression";
    struct Case {
        const char* name;
        std::string expect;
        std::function<void(json&)> edit;
    };
    const std::vector<Case> cases = {
        {"garbage", ext + "/bufferView: buffer view 0 is not a Draco mesh",
         [](json& d) {
             const size_t n = d["buffers"][0]["byteLength"].get<size_t>();
             d["buffers"][0]["uri"] =
                 "data:application/octet-stream;base64," + base64(std::vector<unsigned char>(n, 0x5a));
         }},
        {"noattribute", ext + "/attributes/NORMAL: the Draco mesh (buffer view 0) has no attribute 7",
         [&](json& d) {
             d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]
              ["NORMAL"] = 7;
         }},
        {"count",
         "/meshes/0/primitives/0/attributes/POSITION: accessor 0 has 113 elements, the Draco mesh has "
         "114 points",
         [](json& d) { d["accessors"][0]["count"] = 113; }},
        {"indices", "/meshes/0/primitives/0/indices: accessor 2 has 3 elements, the Draco mesh",
         [](json& d) { d["accessors"][2]["count"] = 3; }},
        {"view", ext + "/bufferView: buffer view 4 does not exist (1)",
         [&](json& d) {
             d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["bufferView"] = 4;
         }},
        {"name", ext + "/attributes/TEXCOORD_0: the primitive has no TEXCOORD_0 attribute",
         [&](json& d) {
             d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]
              ["TEXCOORD_0"] = 0;
         }},
        {"components", ext + "/attributes/NORMAL: the Draco attribute has 3 components, accessor 1",
         [](json& d) { d["accessors"][1]["type"] = "VEC2"; }},
        {"type", ext + "/attributes: expected an object",
         [&](json& d) {
             d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"] = 3;
         }},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        json d = good;
        c.edit(d);
        const std::string path = dir + "/" + c.name + ".gltf";
        writeJson(d, path);
        const std::string err = loadError(path);
        ASSERT_FALSE(err.empty()) << "loaded";
        EXPECT_EQ(err.rfind(path + ": ", 0), 0u) << err;
        EXPECT_NE(err.find(c.expect), std::string::npos) << err;
        EXPECT_EQ(err.find('\n'), std::string::npos) << err;
    }
}

// Mutated Draco data (bytes of the compressed buffer view flipped, truncated Draco streams): every mutant
// loads or is refused with a message that starts with the file, never a crash or another exception.
TEST_F(GltfExtensions, MutatedDracoDataLoadsOrIsRefusedReadably) {
    json d = readJson(kData + "/draco_sphere.gltf");
    const std::string uri = d["buffers"][0]["uri"];
    const std::vector<unsigned char> bin = unbase64(uri.substr(uri.find(',') + 1));
    d["buffers"][0].erase("uri");
    std::mt19937 rng(7);
    size_t loaded = 0, refused = 0;
    for (int i = 0; i < 400; ++i) {
        std::vector<unsigned char> b = bin;
        json m = d;
        if (i % 4 == 3) { // a truncated stream
            const size_t n = 1 + rng() % (b.size() - 1);
            m["bufferViews"][0]["byteLength"] = n;
        } else {
            for (int k = 0; k <= i % 3; ++k)
                b[rng() % b.size()] ^= static_cast<unsigned char>(1u << (rng() % 8));
        }
        const std::string path = dir + "/mutant.glb";
        writeGlb(m, b, path);
        try {
            Scene s = loadScene(path);
            ++loaded;
        } catch (const std::runtime_error& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
            ++refused;
        } catch (const std::exception& e) {
            ADD_FAILURE() << "not a clean refusal: " << e.what();
        }
    }
    std::printf("Draco mutants: %zu loaded, %zu refused readably\n", loaded, refused);
    EXPECT_EQ(loaded + refused, 400u);
}

// ---------------------------------------------------------------------------------------------------------
// 3. Extensions Easel does not interpret

// `name` of the texture a texture reference in `doc` names.
std::string textureName(const json& doc, const json& ref) {
    return doc["textures"][ref["index"].get<size_t>()].value("name", "");
}

TEST_F(GltfExtensions, UninterpretedExtensionsSurviveALoadAndASave) {
    const std::string file = kData + "/extensions.gltf";
    const json original = readJson(file);
    std::optional<ValidatorReport> before = validate(file);
    if (before) {
        EXPECT_EQ(before->errors, 0) << before->codes;
    }
    Scene s = loadScene(file);
    for (const auto& w : s.warnings) {
        EXPECT_EQ(w.find("not supported"), std::string::npos) << w;
        EXPECT_EQ(w.find("not kept"), std::string::npos) << w;
    }
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_NE(s.materials[0].extensions.find("KHR_materials_clearcoat"), std::string::npos);
    EXPECT_TRUE(s.materials[0].baseColorTexture.hasTransform); // still read by Easel
    EXPECT_EQ(s.extensionsRequired, std::vector<std::string>{"KHR_materials_transmission"});

    for (const char* ext : {".gltf", ".glb"}) {
        SCOPED_TRACE(ext);
        const std::string out = dir + "/kept" + ext;
        saveScene(s, out);
        if (auto r = validate(out)) {
            EXPECT_EQ(r->errors, 0) << r->codes;
            EXPECT_EQ(r->triangles, 2);
        }
        Scene again = loadScene(out);
        expectSameScene(s, again); // materials compare their kept extensions too
        EXPECT_EQ(again.extensions, s.extensions);
        EXPECT_EQ(again.sceneExtensions, s.sceneExtensions);
        EXPECT_EQ(again.nodes[0].extensions, s.nodes[0].extensions);
        EXPECT_EQ(again.meshes[0].extensions, s.meshes[0].extensions);
        EXPECT_EQ(again.meshes[0].primitives[0].extensions, s.meshes[0].primitives[0].extensions);
        EXPECT_EQ(again.cameras[0].extensions, s.cameras[0].extensions);
        EXPECT_EQ(again.textures[3].extensions, s.textures[3].extensions);
        // A second save writes the same bytes.
        fs::create_directories(dir + "/again");
        saveScene(again, dir + "/again/kept" + ext);
        EXPECT_EQ(fileBytes(out), fileBytes(dir + "/again/kept" + ext));
    }

    const json saved = readJson(dir + "/kept.gltf");
    // Every extension object comes back as it was.
    const json& om = original["materials"];
    const json& sm = saved["materials"];
    for (const char* e : {"KHR_materials_clearcoat", "KHR_materials_specular", "KHR_materials_ior"})
        EXPECT_EQ(sm[0]["extensions"][e], om[0]["extensions"][e]) << e;
    for (const char* e : {"KHR_materials_transmission", "KHR_materials_volume"})
        EXPECT_EQ(sm[1]["extensions"][e], om[1]["extensions"][e]) << e;
    EXPECT_EQ(saved["extensions"]["KHR_materials_variants"],
              original["extensions"]["KHR_materials_variants"]);
    EXPECT_EQ(saved["extensions"]["EXT_easel_test_root"], original["extensions"]["EXT_easel_test_root"]);
    EXPECT_EQ(saved["scenes"][0]["extensions"], original["scenes"][0]["extensions"]);
    EXPECT_EQ(saved["nodes"][0]["extensions"], original["nodes"][0]["extensions"]);
    EXPECT_EQ(saved["meshes"][0]["extensions"], original["meshes"][0]["extensions"]);
    EXPECT_EQ(saved["meshes"][0]["primitives"][0]["extensions"],
              original["meshes"][0]["primitives"][0]["extensions"]);
    EXPECT_EQ(saved["cameras"][0]["extensions"], original["cameras"][0]["extensions"]);
    EXPECT_EQ(saved["textures"][3]["extensions"], original["textures"][3]["extensions"]);
    const json& base = sm[0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"];
    EXPECT_EQ(base["EXT_easel_test_uv"],
              om[0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["EXT_easel_test_uv"]);
    EXPECT_TRUE(base.contains("KHR_texture_transform"));

    // Texture references inside kept extensions name the same textures (same name, same image bytes).
    const json& coat = sm[0]["extensions"]["KHR_materials_clearcoat"];
    EXPECT_EQ(textureName(saved, coat["clearcoatTexture"]), "coat");
    EXPECT_EQ(textureName(saved, coat["clearcoatNormalTexture"]), "coatNormal");
    EXPECT_EQ(textureName(saved, sm[0]["extensions"]["KHR_materials_specular"]["specularColorTexture"]),
              "coat");
    EXPECT_EQ(textureName(saved, sm[1]["extensions"]["KHR_materials_transmission"]["transmissionTexture"]),
              "transmission");
    Scene again = loadScene(dir + "/kept.gltf");
    for (size_t t = 0; t < s.textures.size(); ++t)
        EXPECT_EQ(again.textures[t].encoded, s.textures[t].encoded);

    // extensionsUsed lists every extension, extensionsRequired the required one.
    const std::set<std::string> used = names(saved, "extensionsUsed");
    for (const std::string& n : names(original, "extensionsUsed")) EXPECT_TRUE(used.count(n)) << n;
    EXPECT_TRUE(used.count("EASEL_stylization"));
    EXPECT_EQ(saved["extensionsRequired"], json({"KHR_materials_transmission"}));
}

// Extensions that cannot survive a save are dropped with a warning naming the field; a texture reference
// to a texture that does not exist drops its extension.
TEST_F(GltfExtensions, ExtensionsThatCannotSurviveASaveAreDroppedWithAWarning) {
    json d = readJson(kData + "/extensions.gltf");
    d["textures"][0]["extensions"]["EXT_texture_webp"] = {{"source", 1}};
    d["materials"][1]["extensions"]["KHR_materials_sheen"] = {{"sheenColorTexture", {{"index", 9}}}};
    d["samplers"][0]["extensions"]["EXT_easel_test_sampler"] = {{"x", 1}};
    d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"] = {{"attributes", {{"TRANSLATION", 0}}}};
    for (const char* e : {"EXT_texture_webp", "KHR_materials_sheen", "EXT_easel_test_sampler",
                          "EXT_mesh_gpu_instancing", "KHR_mesh_quantization"})
        d["extensionsUsed"].push_back(e);
    const std::string path = dir + "/dropped.gltf";
    writeJson(d, path);
    Scene s = loadScene(path);
    EXPECT_TRUE(warned(s, "/textures/0/extensions/EXT_texture_webp/source: not kept (it names an image"))
        << allWarnings(s);
    EXPECT_TRUE(warned(s,
                       "/materials/1/extensions/KHR_materials_sheen/sheenColorTexture/index: texture 9 does "
                       "not exist (4 textures); the extension is not kept"))
        << allWarnings(s);
    EXPECT_TRUE(warned(s, "/samplers/0/extensions/EXT_easel_test_sampler: not kept (Easel rewrites samplers"))
        << allWarnings(s);
    EXPECT_TRUE(warned(s, "/nodes/0/extensions/EXT_mesh_gpu_instancing: not kept (it names accessors"))
        << allWarnings(s);
    EXPECT_TRUE(warned(s, "/extensionsUsed: KHR_mesh_quantization is not supported and not kept"))
        << allWarnings(s);
    const std::string out = dir + "/dropped_saved.gltf";
    saveScene(s, out);
    const json saved = readJson(out);
    const std::set<std::string> used = names(saved, "extensionsUsed");
    for (const char* e : {"EXT_texture_webp", "KHR_materials_sheen", "EXT_easel_test_sampler",
                          "EXT_mesh_gpu_instancing", "KHR_mesh_quantization"})
        EXPECT_FALSE(used.count(e)) << e;
    EXPECT_TRUE(
        saved["materials"][1]["extensions"].contains("KHR_materials_transmission")); // the others stay
    if (auto r = validate(out)) {
        EXPECT_EQ(r->errors, 0) << r->codes;
    }
    // Required extensions Easel neither decodes nor keeps are still refused.
    d["extensionsRequired"].push_back("EXT_meshopt_compression");
    writeJson(d, path);
    EXPECT_NE(loadError(path).find("/extensionsRequired: requires the unsupported extension"),
              std::string::npos);
}

// Khronos' clear-coat test scene (assimp-testmodels): every material's clearcoat comes back, its textures
// are the same images, and the validator finds no error the original does not have.
TEST_F(GltfExtensions, TheClearCoatSampleRoundTripsWithoutNewValidatorErrors) {
    const std::string file = kModels + "/ClearCoat-glTF/ClearCoatTest.gltf";
    if (!fs::exists(file)) GTEST_SKIP() << "assimp-testmodels not installed";
    const json original = readJson(file);
    Scene s = loadScene(file);
    EXPECT_FALSE(warned(s, "KHR_materials_clearcoat")) << allWarnings(s);
    const std::string out = dir + "/ClearCoatTest.glb";
    saveScene(s, out);
    Scene again = loadScene(out);
    expectSameScene(s, again);
    saveScene(s, dir + "/ClearCoatTest.gltf");
    const json saved = readJson(dir + "/ClearCoatTest.gltf");
    ASSERT_EQ(saved["materials"].size(), original["materials"].size());
    size_t coated = 0;
    for (size_t m = 0; m < original["materials"].size(); ++m) {
        const json& o = original["materials"][m];
        if (!o.contains("extensions")) continue;
        ++coated;
        const json& oc = o["extensions"]["KHR_materials_clearcoat"];
        const json& sc = saved["materials"][m]["extensions"]["KHR_materials_clearcoat"];
        EXPECT_EQ(sc, oc) << "material " << m;
        for (const char* t : {"clearcoatTexture", "clearcoatRoughnessTexture", "clearcoatNormalTexture"})
            if (oc.contains(t)) {
                const size_t i = oc[t]["index"].get<size_t>();
                EXPECT_EQ(again.textures[i].encoded, s.textures[i].encoded) << "material " << m << " " << t;
            }
    }
    EXPECT_GT(coated, 0u);
    EXPECT_TRUE(names(saved, "extensionsUsed").count("KHR_materials_clearcoat"));
    auto before = validate(file);
    auto after = validate(out);
    if (before && after) {
        EXPECT_LE(after->errors, before->errors) << "before " << before->codes << " after " << after->codes;
        EXPECT_EQ(after->codes, before->codes);
        EXPECT_EQ(after->triangles, before->triangles);
    }
}

} // namespace
