// Save and load again: the same node tree, transforms, geometry, materials, and bit-identical painted
// values and keys; saved files pass the Khronos validator; non-manifold meshes keep their topology;
// a failed save leaves the file on disk untouched.
#include "gltf_test_support.h"
#include "io/atomic_file.h"
#include "io/gltf/gltf_import.h"
#include "io/image.h"
#include "io/scene_io.h"

#include <algorithm>
#include <filesystem>
#include <random>

using namespace easel;
using namespace easel::test;
namespace fs = std::filesystem;

namespace {

const std::string kModels = "/usr/share/assimp/models/glTF2";

// Values chosen to catch any loss: denormals, negative zero, values with no short decimal form.
std::vector<glm::vec3> awkwardValues(size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> d(-1.0f, 1.0f);
    std::vector<glm::vec3> v(n);
    for (auto& x : v) x = {d(rng), d(rng) / 3.0f, d(rng) * 1e-3f};
    if (n > 2) {
        v[0] = {1e-40f, -0.0f, 0.1f};
        v[1] = {1.0f / 3.0f, -1.0f, 3.4e38f};
    }
    return v;
}

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0);
}

Scene art(Scene s) {
    Primitive& p = s.meshes[0].primitives[0];
    const size_t n = p.mesh.n_vertices();
    p.painted.ensure(ControlMap::Pigment, n) = awkwardValues(n, 1);
    p.painted.ensure(ControlMap::Abstraction, n) = awkwardValues(n, 2);
    PaintKey k0;
    k0.time = 0.1;
    k0.interpolation = Interpolation::Step;
    k0.vertices = {0, 2};
    k0.values = {{1e-40f, -0.0f, 0.3f}, {0.7f, 1.0f / 7.0f, -2.0f}};
    PaintKey k1;
    k1.time = 1.0 / 3.0;
    k1.interpolation = Interpolation::Smooth; // an all-zero key: no vertices stored
    p.keys.maps[static_cast<size_t>(ControlMap::Edge)] = {k0, k1};
    PaintKey k2 = k0;
    k2.time = 2.5;
    k2.interpolation = Interpolation::Linear;
    p.keys.maps[static_cast<size_t>(ControlMap::Substrate)] = {k2};

    if (s.materials.empty()) s.materials.push_back({});
    Material& m = s.materials[0];
    m.kind = MaterialKind::Proxy;
    m.painterly["diffuseFactor"] = 0.1;
    m.painterly["shadeColor"] = glm::vec3(0.2f, 1.0f / 3.0f, 0.0f);
    m.painterly["enableSpecular"] = true;
    m.painterly["pattern"] = std::string("paper/rough.png");
    m.noise[4] = {true, NoiseSpace::World, 2.5f, 0.3f, -0.1f};
    if (!s.textures.empty()) m.cookieTexture.texture = 0;
    for (auto& prim : s.meshes[0].primitives) prim.material = 0;

    s.stylization.style = "oil";
    s.stylization.params = {
        {"bleedingRadius", 0.1 + 0.2}, {"substrateColor", glm::vec3(0.9f, 0.85f, 0.8f)}, {"grain", false}};
    ParamTrack t;
    t.target = "material:0";
    t.param = "diffuseFactor";
    t.keys = {{0.0, 0.25, Interpolation::Step}, {1.0 / 24.0, 1.0 / 3.0, Interpolation::Smooth}};
    s.paramTracks.push_back(t);
    s.timeline = {30.0, 5, 250, 1.0 / 3.0};
    if (!s.nodes.empty()) s.nodes.back().visible = false;
    return s;
}

void expectPaintBits(const Scene& a, const Scene& b) {
    for (size_t m = 0; m < a.meshes.size(); ++m)
        for (size_t p = 0; p < a.meshes[m].primitives.size(); ++p) {
            const Primitive &x = a.meshes[m].primitives[p], &y = b.meshes[m].primitives[p];
            for (int c = 0; c < kControlMapCount; ++c) {
                auto map = static_cast<ControlMap>(c);
                EXPECT_EQ(x.painted.painted(map), y.painted.painted(map));
                EXPECT_TRUE(sameBits(x.painted.values(map), y.painted.values(map))) << "painted map " << c;
                const auto &kx = x.keys.maps[static_cast<size_t>(c)],
                           &ky = y.keys.maps[static_cast<size_t>(c)];
                ASSERT_EQ(kx.size(), ky.size());
                for (size_t k = 0; k < kx.size(); ++k) {
                    EXPECT_TRUE(bitEqual(kx[k].time, ky[k].time));
                    EXPECT_EQ(kx[k].vertices, ky[k].vertices);
                    EXPECT_TRUE(sameBits(kx[k].values, ky[k].values));
                }
            }
        }
}

class RoundTrip : public ::testing::Test {
  protected:
    std::string dir = tempDir("roundtrip");
    void TearDown() override { fs::remove_all(dir); }

    Scene handMade() {
        GltfBuilder b;
        std::vector<glm::vec3> grid;
        std::vector<uint32_t> idx;
        const int n = 6;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) grid.push_back({x * 0.1f, y / 3.0f, std::sin(x * 0.7f) * 0.01f});
        for (int y = 0; y + 1 < n; ++y)
            for (int x = 0; x + 1 < n; ++x) {
                uint32_t a = static_cast<uint32_t>(y * n + x);
                idx.insert(idx.end(), {a, a + 1, a + static_cast<uint32_t>(n), a + 1,
                                       a + 1 + static_cast<uint32_t>(n), a + static_cast<uint32_t>(n)});
            }
        b.single({{"attributes", {{"POSITION", b.positions(grid)}}}, {"indices", b.indices32(idx)}});
        b.doc["meshes"][0]["name"] = "grid";
        b.doc["nodes"] = json::array({{{"name", "top"}, {"children", {1, 2}}, {"scale", {1, 2, 0.5f}}},
                                      {{"name", "grid"},
                                       {"mesh", 0},
                                       {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1f, 0.2f, 0.3f, 1}}},
                                      {{"name", "camera"}, {"camera", 0}, {"translation", {0, 0, 5}}}});
        b.doc["cameras"] =
            json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7f}, {"znear", 0.05f}}}}});
        b.doc["extensions"]["KHR_lights_punctual"]["lights"] =
            json::array({{{"type", "point"}, {"intensity", 3.5f}}});
        b.doc["nodes"][0]["extensions"]["KHR_lights_punctual"]["light"] = 0;
        b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
        return loadScene(b.write(dir + "/grid.gltf"));
    }
};

} // namespace

TEST_F(RoundTrip, PaintedValuesKeysMaterialsAndStylizationSurviveBitExactly) {
    Scene original = art(handMade());
    original.lights[0].castShadows = false;
    for (const char* ext : {".gltf", ".glb"}) {
        SCOPED_TRACE(ext);
        const std::string path = dir + "/art" + ext;
        saveScene(original, path);
        Scene again = loadScene(path);
        expectSameScene(original, again);
        expectPaintBits(original, again);
        EXPECT_FALSE(again.nodes.back().visible);
        EXPECT_FALSE(again.lights[0].castShadows);
        // And once more: a saved file saves to the same bytes (same name, in another folder).
        fs::create_directories(dir + "/again");
        const std::string path2 = dir + "/again/art" + ext;
        saveScene(again, path2);
        EXPECT_EQ(fileBytes(path), fileBytes(path2));
        if (std::string(ext) == ".gltf") {
            EXPECT_EQ(fileBytes(dir + "/art.bin"), fileBytes(dir + "/again/art.bin"));
        }
        if (auto r = validate(path)) {
            EXPECT_EQ(r->errors, 0) << r->codes;
        }
    }
}

TEST_F(RoundTrip, FileCarriesStandardAttributesAndTheExtension) {
    Scene s = art(handMade());
    const std::string path = dir + "/check.gltf";
    saveScene(s, path);
    json doc = json::parse(std::ifstream(path));
    const json& attrs = doc["meshes"][0]["primitives"][0]["attributes"];
    EXPECT_TRUE(attrs.contains("_EASEL_PIGMENT"));
    EXPECT_TRUE(attrs.contains("_EASEL_ABSTRACTION"));
    EXPECT_FALSE(attrs.contains("_EASEL_EDGE")); // only painted maps are written
    EXPECT_FALSE(attrs.contains("_EASEL_SUBSTRATE"));
    EXPECT_EQ(doc["accessors"][attrs["_EASEL_PIGMENT"].get<size_t>()]["type"], "VEC3");
    EXPECT_EQ(doc["accessors"][attrs["_EASEL_PIGMENT"].get<size_t>()]["componentType"], 5126);
    const auto used = doc["extensionsUsed"].get<std::vector<std::string>>();
    EXPECT_NE(std::find(used.begin(), used.end(), "EASEL_stylization"), used.end());
    EXPECT_FALSE(doc.contains("extensionsRequired")); // ordinary viewers still open the file
    EXPECT_EQ(doc["extensions"]["EASEL_stylization"]["style"], "oil");
    EXPECT_EQ(doc["materials"][0]["extensions"]["EASEL_stylization"]["kind"], "proxy");
    EXPECT_TRUE(
        doc["meshes"][0]["primitives"][0]["extensions"]["EASEL_stylization"]["keys"].contains("edge"));
    EXPECT_TRUE(fs::exists(dir + "/check.bin"));
}

// The editor's view is saved with the scene (issue 14) and comes back exactly; a view that does not read
// is dropped with a warning naming the field, and the scene still opens.
TEST_F(RoundTrip, TheEditorViewIsSavedWithTheScene) {
    Scene s = art(handMade());
    OrbitCamera view;
    view.target = {0.25f, -1.5f, 3.0f};
    view.distance = 7.125f;
    view.yaw = -2.5f;
    view.pitch = 0.75f;
    view.yfov = 0.5f;
    view.orthographic = true;
    s.editorView = view;
    const std::string path = dir + "/view.gltf";
    saveScene(s, path);
    Scene again = loadScene(path);
    ASSERT_TRUE(again.editorView.has_value());
    EXPECT_EQ(again.editorView->target, view.target);
    EXPECT_EQ(again.editorView->distance, view.distance);
    EXPECT_EQ(again.editorView->yaw, view.yaw);
    EXPECT_EQ(again.editorView->pitch, view.pitch);
    EXPECT_EQ(again.editorView->yfov, view.yfov);
    EXPECT_TRUE(again.editorView->orthographic);
    // No view saved: none loaded (the editor frames the scene).
    s.editorView.reset();
    saveScene(s, path);
    EXPECT_FALSE(loadScene(path).editorView.has_value());
    // A broken view: the scene opens, with a warning.
    s.editorView = view;
    saveScene(s, path);
    json doc = json::parse(std::ifstream(path));
    doc["extensions"]["EASEL_stylization"]["editorView"]["distance"] = -3;
    std::ofstream(path) << doc.dump();
    Scene broken = loadScene(path);
    EXPECT_FALSE(broken.editorView.has_value());
    bool warned = false;
    for (const auto& w : broken.warnings) warned |= w.find("editorView/distance") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST_F(RoundTrip, ViewBookmarksAreSavedWithTheSceneAndABrokenOneIsDropped) {
    Scene s = art(handMade());
    OrbitCamera front, top;
    front.yaw = 0.0f, front.distance = 4.5f;
    top.pitch = -1.5f, top.target = {1.0f, 2.0f, -3.0f}, top.orthographic = true;
    s.viewBookmarks = {{"Front", front}, {"Top", top}};
    const std::string path = dir + "/marks.gltf";
    saveScene(s, path);
    Scene again = loadScene(path);
    ASSERT_EQ(again.viewBookmarks.size(), 2u);
    EXPECT_EQ(again.viewBookmarks[0].name, "Front");
    EXPECT_EQ(again.viewBookmarks[0].camera.distance, 4.5f);
    EXPECT_EQ(again.viewBookmarks[1].camera.target, top.target);
    EXPECT_TRUE(again.viewBookmarks[1].camera.orthographic);
    json doc = json::parse(std::ifstream(path));
    doc["extensions"]["EASEL_stylization"]["viewBookmarks"][0]["view"]["pitch"] = 9;
    std::ofstream(path) << doc.dump();
    Scene broken = loadScene(path);
    ASSERT_EQ(broken.viewBookmarks.size(), 1u) << "the other bookmark stays";
    EXPECT_EQ(broken.viewBookmarks[0].name, "Top");
    bool warned = false;
    for (const auto& w : broken.warnings) warned |= w.find("viewBookmarks/0/view/pitch") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST_F(RoundTrip, AssimpModelsRoundTripAndPassTheValidator) {
    if (!fs::exists(kModels)) GTEST_SKIP() << "assimp-testmodels not installed";
    // Inputs the validator finds no errors in; their saved copies must have none either.
    for (std::string rel :
         {"BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-Binary/BoxTextured.glb",
          "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "cameras/Cameras.gltf",
          "textureTransform/TextureTransformTest.gltf", "BoxTexcoords-glTF/boxTexcoords.gltf",
          "simple_skin/simple_skin.gltf", "glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf",
          "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_13.gltf",
          "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_15.gltf"}) {
        SCOPED_TRACE(rel);
        Scene a = loadScene(kModels + "/" + rel);
        for (const char* ext : {".gltf", ".glb"}) {
            const std::string out = dir + "/model" + ext;
            saveScene(a, out);
            Scene b = loadScene(out);
            expectSameScene(a, b);
            EXPECT_EQ(a.triangleCount(), b.triangleCount());
            if (auto r = validate(out)) {
                EXPECT_EQ(r->errors, 0) << ext << " " << r->codes;
                EXPECT_EQ(r->triangles, static_cast<long>(a.triangleCount()));
            }
        }
    }
}

TEST_F(RoundTrip, NonManifoldMeshKeepsEveryTriangleAndItsTopology) {
    GltfBuilder b;
    // Three triangles on the edge 0-1 (a fin), a bow-tie at vertex 5, a degenerate triangle (repeated index),
    // and a triangle wound against its neighbour.
    std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, -1, 0}, {0.5f, 0, 1},
                                {3, 0, 0}, {4, 1, 0}, {4, -1, 0},   {2, 1, 0},     {2, -1, 0}};
    std::vector<uint16_t> idx = {0, 1, 2, 1, 0, 3, 0, 1, 4, 5, 6, 7, 5, 8, 9, 2, 2, 4, 0, 2, 1};
    b.single({{"attributes", {{"POSITION", b.positions(p)}}}, {"indices", b.indices16(idx)}});
    const std::string in = b.write(dir + "/fin.gltf");
    Scene s = loadScene(in);
    const Primitive& prim = s.meshes[0].primitives[0];
    EXPECT_EQ(prim.triangleCount(), idx.size() / 3);
    EXPECT_EQ(prim.mesh.n_faces(), idx.size() / 3); // every triangle is an OpenMesh face
    EXPECT_GT(prim.mesh.n_vertices(), p.size());    // ... thanks to copies
    EXPECT_EQ(prim.sourceVertexCount, p.size());
    for (size_t t = 0; t < prim.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(prim.sourceVertex[prim.triangles[t][static_cast<size_t>(k)]],
                      prim.sourceTriangles[t][static_cast<size_t>(k)]);
    bool warned = false;
    for (const auto& w : s.warnings) warned |= w.find("non-manifold") != std::string::npos;
    EXPECT_TRUE(warned);

    const std::string out = dir + "/fin_saved.gltf";
    saveScene(s, out);
    json doc = json::parse(std::ifstream(out));
    const json& prim0 = doc["meshes"][0]["primitives"][0];
    EXPECT_EQ(doc["accessors"][prim0["attributes"]["POSITION"].get<size_t>()]["count"], p.size());
    EXPECT_EQ(doc["accessors"][prim0["indices"].get<size_t>()]["count"], idx.size());
    Scene again = loadScene(out);
    EXPECT_EQ(again.meshes[0].primitives[0].sourceTriangles, prim.sourceTriangles);
    expectSameScene(s, again);
    if (auto r = validate(out)) {
        EXPECT_EQ(r->errors, 0) << r->codes;
    }
}

TEST_F(RoundTrip, AFailedSaveLeavesTheOldFilesByteIdentical) {
    Scene first = art(handMade());
    for (const char* ext : {".gltf", ".glb"}) {
        SCOPED_TRACE(ext);
        const std::string path = dir + "/keep" + ext;
        saveScene(first, path);
        const auto gltfBefore = fileBytes(path);
        const auto binBefore = fileBytes(dir + "/keep.bin");
        Scene second = first;
        second.meshes[0].primitives[0].painted.ensure(
            ControlMap::Edge, second.meshes[0].primitives[0].vertexCount())[0] = {1, 1, 1};
        second.stylization.style = "charcoal";
        simulateAtomicWriteFailureOnce();
        EXPECT_THROW(saveScene(second, path), std::runtime_error);
        EXPECT_EQ(fileBytes(path), gltfBefore);
        EXPECT_EQ(fileBytes(dir + "/keep.bin"), binBefore);
        for (const auto& e : fs::directory_iterator(dir))
            EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
                << "left behind: " << e.path();
        saveScene(second, path); // and the next save works
        EXPECT_EQ(loadScene(path).stylization.style, "charcoal");
    }
    EXPECT_THROW(saveScene(first, dir + "/no/such/dir/x.glb"), std::runtime_error);
    EXPECT_THROW(saveScene(first, dir + "/x.fbx"), std::runtime_error);
}

TEST_F(RoundTrip, SceneInfoCountsWhatIsThere) {
    Scene s = art(handMade());
    json info = sceneInfo(s);
    EXPECT_EQ(info["nodes"], 3);
    EXPECT_EQ(info["meshes"], 1);
    EXPECT_EQ(info["triangles"], 50);
    EXPECT_EQ(info["cameras"], 1);
    EXPECT_EQ(info["lights"], 1);
    EXPECT_EQ(info["materials"], 1);
    EXPECT_EQ(info["paintKeyframes"], 3);
    EXPECT_EQ(info["meshList"][0]["paintedChannels"], json({"pigment", "abstraction"}));
    EXPECT_EQ(info["meshList"][0]["keyframesPerChannel"]["edge"], 2);
    EXPECT_TRUE(info["warnings"].is_array());
}

// glTF emission: emissiveFactor, emissiveTexture (with its texCoord) and KHR_materials_emissive_strength are
// imported, and saved again as the same fields (the extension listed in extensionsUsed).
TEST_F(RoundTrip, EmissionIsImportedAndSavedAgain) {
    Image px;
    px.width = px.height = 2;
    px.channels = 3;
    px.pixels = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
    writeImage(dir + "/glow.png", px);
    GltfBuilder b;
    const std::vector<glm::vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const std::vector<glm::vec2> uv = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const int pos = b.positions(quad);
    const int tex = b.accessor(uv.data(), uv.size(), 5126, "VEC2", 8);
    b.single({{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", tex}, {"TEXCOORD_1", tex}}},
              {"indices", b.indices16({0, 1, 2, 0, 2, 3})},
              {"material", 0}});
    b.doc["images"] = json::array({{{"uri", "glow.png"}}});
    b.doc["textures"] = json::array({{{"source", 0}}});
    b.doc["materials"] =
        json::array({{{"name", "lamp"},
                      {"emissiveFactor", {1.0f, 0.5f, 0.25f}},
                      {"emissiveTexture", {{"index", 0}, {"texCoord", 1}}},
                      {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0f}}}}}}});
    b.doc["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    const Scene in = loadScene(b.write(dir + "/lamp.gltf"));
    ASSERT_EQ(in.materials.size(), 1u);
    const Material& m = in.materials[0];
    EXPECT_EQ(m.emissiveFactor, glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_EQ(m.emissiveTexture.texture, 0);
    EXPECT_EQ(m.emissiveTexture.texCoord, 1);
    EXPECT_EQ(m.emissiveStrength, 4.0f);
    for (const auto& w : in.warnings) EXPECT_EQ(w.find("emissive"), std::string::npos) << w;

    saveScene(in, dir + "/saved.gltf");
    const json saved = json::parse(std::ifstream(dir + "/saved.gltf"));
    const json& sm = saved["materials"][0];
    EXPECT_EQ(sm["emissiveFactor"], json({1.0f, 0.5f, 0.25f}));
    EXPECT_EQ(sm["emissiveTexture"]["texCoord"], 1);
    EXPECT_EQ(sm["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"], 4.0f);
    EXPECT_NE(std::find(saved["extensionsUsed"].begin(), saved["extensionsUsed"].end(),
                        "KHR_materials_emissive_strength"),
              saved["extensionsUsed"].end());
    const Scene again = loadScene(dir + "/saved.gltf");
    ASSERT_EQ(again.materials.size(), 1u);
    EXPECT_TRUE(again.materials[0] == m);

    // A negative strength is refused with the field named.
    b.doc["materials"][0]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = -1.0f;
    try {
        loadScene(b.write(dir + "/bad.gltf"));
        ADD_FAILURE() << "a negative emissiveStrength loaded";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("emissiveStrength"), std::string::npos) << e.what();
    }
}
