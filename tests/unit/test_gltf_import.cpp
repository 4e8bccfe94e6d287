// glTF import: the real models of Debian's assimp-testmodels (valid ones load with the validator's
// triangle count, broken ones fail with their reason), and hand-made files for each feature and error.
#include "gltf_test_support.h"
#include "io/gltf/gltf_import.h"
#include "io/scene_io.h"

#include <filesystem>
#include <map>

using namespace easel;
using namespace easel::test;
namespace fs = std::filesystem;

namespace {

const std::string kModels = "/usr/share/assimp/models/glTF2";

// Triangle counts reported by the Khronos glTF Validator 2.0.0-dev.3.10 (info.totalTriangleCount).
const std::map<std::string, size_t> kTriangles = {
    {"2CylinderEngine-glTF-Binary/2CylinderEngine.glb", 75730},
    {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb", 12},
    {"BoxTexcoords-glTF/boxTexcoords.gltf", 12},
    {"BoxTextured-glTF-Binary/BoxTextured.glb", 12},
    {"BoxTextured-glTF-Embedded/BoxTextured.gltf", 12},
    {"BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf", 12},
    {"BoxTextured-glTF/BoxTextured.gltf", 12},
    {"ClearCoat-glTF/ClearCoatTest.gltf", 37116},
    {"TestNoRootNode/SceneWithoutNodes.gltf", 0},
    {"draco/2CylinderEngine.gltf", 65311},
    {"IncorrectVertexArrays/Cube.gltf", 46},
    {"cameras/Cameras.gltf", 2},
    {"glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf", 12},
    {"issue_3269/texcoord_crash.gltf", 10},
    {"simple_skin/simple_skin.gltf", 8},
    {"textureTransform/TextureTransformTest.gltf", 18},
};

// Files that must be refused, with (a part of) the reason the message has to give.
const std::map<std::string, std::string> kBroken = {
    {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", "unsupported extension KHR_technique_webgl"},
    {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "not a finite number"},
    {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "out of range"},
    {"IndexOutOfRange/IndexOutOfRange.gltf", "out of range"},
    {"MissingBin/BoxTextured.gltf", "BoxTextured0.bin"},
    {"RecursiveNodes/RecursiveNodes.gltf", "recursive nodes"},
    {"SchemaFailures/sceneWrongType.gltf", "/scene: expected a non-negative integer"},
    {"TestNoRootNode/NoScene.gltf", "/scene: scene 0 does not exist"},
    {"wrongTypes/badArray.gltf", "/meshes/0/primitives: expected an array"},
    {"wrongTypes/badExtension.gltf", "KHR_texture_transform: expected an object"},
    {"wrongTypes/badNumber.gltf", "/materials/0/normalTexture/scale: expected a number"},
    {"wrongTypes/badObject.gltf", "/materials/0/pbrMetallicRoughness: expected an object"},
    {"wrongTypes/badString.gltf", "/scenes/0/name: expected a string"},
    {"wrongTypes/badUint.gltf", "baseColorTexture/index: expected a non-negative integer"},
};

std::vector<std::string> modelFiles() {
    std::vector<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(kModels)) {
        auto ext = e.path().extension().string();
        if (ext == ".gltf" || ext == ".glb") files.push_back(fs::relative(e.path(), kModels).string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

TEST(GltfImport, EveryAssimpModelLoadsOrFailsWithItsReason) {
    if (!fs::exists(kModels)) GTEST_SKIP() << kModels << " missing: install Debian's assimp-testmodels";
    size_t loaded = 0, refused = 0;
    for (const std::string& rel : modelFiles()) {
        SCOPED_TRACE(rel);
        const std::string path = kModels + "/" + rel;
        if (auto b = kBroken.find(rel); b != kBroken.end()) {
            std::string err = loadError(path);
            ASSERT_FALSE(err.empty()) << "a broken file loaded";
            EXPECT_EQ(err.rfind(path + ": ", 0), 0u) << "message must start with the file: " << err;
            EXPECT_NE(err.find(b->second), std::string::npos) << err;
            EXPECT_EQ(err.find('\n'), std::string::npos) << "one line: " << err;
            ++refused;
            continue;
        }
        Scene s;
        ASSERT_NO_THROW(s = loadScene(path));
        if (rel.find("Mesh_PrimitiveMode") != std::string::npos) {
            // 00-03 and 07-10 are points and lines (skipped with a warning); the rest are two triangles.
            int mode = std::stoi(rel.substr(rel.size() - 7, 2));
            bool lines = (mode <= 3) || (mode >= 7 && mode <= 10);
            EXPECT_EQ(s.triangleCount(), lines ? 0u : 2u);
            if (lines) {
                EXPECT_FALSE(s.warnings.empty());
            }
        } else {
            auto it = kTriangles.find(rel);
            ASSERT_NE(it, kTriangles.end()) << "new model: add the validator's triangle count";
            EXPECT_EQ(s.triangleCount(), it->second);
        }
        ++loaded;
    }
    EXPECT_EQ(refused, kBroken.size());
    EXPECT_GE(loaded, kTriangles.size());
}

TEST(GltfImport, TriangleCountsMatchTheValidatorLive) {
    if (!fs::exists(kModels)) GTEST_SKIP() << "assimp-testmodels not installed";
    if (!validatorAvailable())
        GTEST_SKIP() << "gltf-validator not installed (npm install --prefix tests/tools)";
    for (const std::string& rel : modelFiles()) {
        if (kBroken.count(rel)) continue;
        SCOPED_TRACE(rel);
        auto report = validate(kModels + "/" + rel);
        ASSERT_TRUE(report && report->errors >= 0);
        EXPECT_EQ(static_cast<long>(loadScene(kModels + "/" + rel).triangleCount()), report->triangles);
    }
}

TEST(GltfImport, AssimpModelsKeepMaterialsCamerasTransforms) {
    if (!fs::exists(kModels)) GTEST_SKIP() << "assimp-testmodels not installed";
    Scene box = loadScene(kModels + "/BoxTextured-glTF/BoxTextured.gltf");
    ASSERT_EQ(box.textures.size(), 1u);
    EXPECT_EQ(box.textures[0].width, 211); // CesiumLogoFlat.png
    EXPECT_FALSE(box.textures[0].encoded.empty());
    EXPECT_EQ(box.textures[0].mimeType, "image/png");
    ASSERT_EQ(box.materials.size(), 1u);
    EXPECT_EQ(box.materials[0].baseColorTexture.texture, 0);
    EXPECT_TRUE(box.meshes[0].primitives[0].hasTexcoords);
    EXPECT_TRUE(box.meshes[0].primitives[0].hasNormals);
    EXPECT_TRUE(box.nodes[0].transform.useMatrix); // the file gives a matrix

    Scene glb = loadScene(kModels + "/BoxTextured-glTF-Binary/BoxTextured.glb");
    EXPECT_EQ(glb.textures[0].encoded, box.textures[0].encoded);
    Scene embedded = loadScene(kModels + "/BoxTextured-glTF-Embedded/BoxTextured.gltf");
    EXPECT_EQ(embedded.textures[0].pixels, box.textures[0].pixels);

    Scene cams = loadScene(kModels + "/cameras/Cameras.gltf");
    ASSERT_EQ(cams.cameras.size(), 2u);
    EXPECT_FALSE(cams.cameras[0].orthographic);
    EXPECT_TRUE(cams.cameras[1].orthographic);

    Scene tt = loadScene(kModels + "/textureTransform/TextureTransformTest.gltf");
    int withTransform = 0;
    for (const auto& m : tt.materials) withTransform += m.baseColorTexture.hasTransform;
    EXPECT_GE(withTransform, 5);
    bool rotated = false;
    for (const auto& m : tt.materials) rotated |= m.baseColorTexture.rotation != 0.0f;
    EXPECT_TRUE(rotated);

    Scene morph = loadScene(kModels + "/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf");
    ASSERT_FALSE(morph.meshes.empty());
    EXPECT_EQ(morph.meshes[0].primitives[0].targets.size(), 2u); // morph targets are imported (deform.h)
    for (const auto& w : morph.warnings) EXPECT_EQ(w.find("morph target"), std::string::npos) << w;
}

class GltfHandMade : public ::testing::Test {
  protected:
    std::string dir = tempDir("import");
    void TearDown() override { fs::remove_all(dir); }
    std::vector<glm::vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
};

TEST_F(GltfHandMade, IndexWidthsStripsFansAndNonIndexed) {
    for (int width : {8, 16, 32}) {
        GltfBuilder b;
        int pos = b.positions(quad);
        int idx = width == 8    ? b.indices8({0, 1, 2, 0, 2, 3})
                  : width == 16 ? b.indices16({0, 1, 2, 0, 2, 3})
                                : b.indices32({0, 1, 2, 0, 2, 3});
        b.single({{"attributes", {{"POSITION", pos}}}, {"indices", idx}});
        Scene s = loadScene(b.write(dir + "/w" + std::to_string(width) + ".gltf"));
        ASSERT_EQ(s.triangleCount(), 2u) << width;
        EXPECT_EQ(s.meshes[0].primitives[0].sourceTriangles[1], (std::array<uint32_t, 3>{0, 2, 3}));
    }
    GltfBuilder strip;
    int pos = strip.positions(quad);
    strip.single(
        {{"attributes", {{"POSITION", pos}}}, {"mode", 5}, {"indices", strip.indices16({0, 1, 3, 2})}});
    Scene s = loadScene(strip.write(dir + "/strip.gltf"));
    ASSERT_EQ(s.triangleCount(), 2u);
    // glTF strips alternate winding: {0,1,3}, then {3,1,2}... as {v(i+1), v(i), v(i+2)} for odd i.
    EXPECT_EQ(s.meshes[0].primitives[0].sourceTriangles[1], (std::array<uint32_t, 3>{3, 1, 2}));

    GltfBuilder fan;
    pos = fan.positions(quad);
    fan.single({{"attributes", {{"POSITION", pos}}}, {"mode", 6}});
    s = loadScene(fan.write(dir + "/fan.gltf"));
    ASSERT_EQ(s.triangleCount(), 2u);
    EXPECT_EQ(s.meshes[0].primitives[0].sourceTriangles[0], (std::array<uint32_t, 3>{1, 2, 0}));
}

TEST_F(GltfHandMade, MissingNormalsAreAngleWeighted) {
    GltfBuilder b;
    int pos = b.positions(quad);
    b.single({{"attributes", {{"POSITION", pos}}}, {"indices", b.indices16({0, 1, 2, 0, 2, 3})}});
    Scene s = loadScene(b.write(dir + "/n.gltf"));
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_FALSE(p.hasNormals);
    for (auto v : p.mesh.vertices()) {
        auto n = p.mesh.normal(v);
        EXPECT_NEAR(n[2], 1.0f, 1e-6f);
    }
}

TEST_F(GltfHandMade, SparseAccessorReplacesValues) {
    GltfBuilder b;
    int pos = b.positions(quad);
    std::vector<uint16_t> which = {2};
    std::vector<glm::vec3> moved = {{5, 5, 5}};
    int iv = b.view(which.data(), 2), vv = b.view(moved.data(), 12);
    b.doc["accessors"][static_cast<size_t>(pos)]["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", iv}, {"componentType", 5123}}},
        {"values", {{"bufferView", vv}}}};
    b.doc["accessors"][static_cast<size_t>(pos)]["max"] = {5, 5, 5};
    b.single({{"attributes", {{"POSITION", pos}}}, {"indices", b.indices16({0, 1, 2, 0, 2, 3})}});
    Scene s = loadScene(b.write(dir + "/sparse.gltf"));
    auto q = s.meshes[0].primitives[0].mesh.point(OpenMesh::VertexHandle(2));
    EXPECT_EQ(q[0], 5.0f);
    EXPECT_EQ(q[2], 5.0f);
}

TEST_F(GltfHandMade, PaintedAttributesFromAnyToolBecomePaintedValues) {
    GltfBuilder b;
    int pos = b.positions(quad);
    std::vector<glm::vec3> edge = {{0.25f, -1, 0}, {0, 0, 0}, {1e-38f, 3, -0.5f}, {0, 0, 7}};
    b.single({{"attributes", {{"POSITION", pos}, {"_EASEL_EDGE", b.vec3s(edge)}}},
              {"indices", b.indices16({0, 1, 2, 0, 2, 3})}});
    Scene s = loadScene(b.write(dir + "/painted.gltf"));
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_TRUE(p.painted.painted(ControlMap::Edge));
    EXPECT_FALSE(p.painted.painted(ControlMap::Pigment)); // unpainted maps cost nothing
    EXPECT_EQ(p.painted.values(ControlMap::Edge), edge);
}

TEST_F(GltfHandMade, LightsAndNodeTree) {
    GltfBuilder b;
    int pos = b.positions(quad);
    b.single({{"attributes", {{"POSITION", pos}}}});
    b.doc["nodes"] =
        json::array({{{"name", "root"}, {"children", {1, 2}}, {"translation", {1, 2, 3}}},
                     {{"name", "geo"}, {"mesh", 0}, {"rotation", {0, 0.70710677f, 0, 0.70710677f}}},
                     {{"name", "lamp"}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}}});
    b.doc["extensions"]["KHR_lights_punctual"]["lights"] =
        json::array({{{"type", "directional"}},
                     {{"type", "spot"}, {"color", {1, 0.5, 0}}, {"spot", {{"outerConeAngle", 0.5}}}}});
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    Scene s = loadScene(b.write(dir + "/tree.gltf"));
    ASSERT_EQ(s.nodes.size(), 3u);
    EXPECT_EQ(s.roots, std::vector<int>{0});
    EXPECT_EQ(s.nodes[0].children, (std::vector<int>{1, 2}));
    EXPECT_EQ(s.nodes[0].transform.translation, glm::vec3(1, 2, 3));
    EXPECT_FLOAT_EQ(s.nodes[1].transform.rotation.y, 0.70710677f);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[1].type, LightType::Spot);
    EXPECT_FLOAT_EQ(s.lights[1].outerConeAngle, 0.5f);
    EXPECT_EQ(s.nodes[2].light, 1);
}

TEST_F(GltfHandMade, BadInputGetsOneClearError) {
    struct Case {
        std::string name, expected;
        std::function<void(GltfBuilder&)> edit;
    };
    auto triangle = [&](GltfBuilder& b) {
        b.single({{"attributes", {{"POSITION", b.positions(quad)}}}, {"indices", b.indices16({0, 1, 2})}});
    };
    std::vector<Case> cases = {
        {"nan", "not a finite number",
         [&](GltfBuilder& b) {
             std::vector<glm::vec3> p = quad;
             p[1].y = std::nanf("");
             b.single({{"attributes", {{"POSITION", b.vec3s(p)}}}});
         }},
        {"wrongtype", "wrong accessor type VEC2",
         [&](GltfBuilder& b) {
             std::vector<glm::vec2> p = {{0, 0}, {1, 0}, {0, 1}};
             b.single({{"attributes", {{"POSITION", b.accessor(p.data(), 3, 5126, "VEC2", 8)}}}});
         }},
        {"wrongcomponent", "wrong component type",
         [&](GltfBuilder& b) {
             std::vector<uint16_t> p(9, 1);
             b.single({{"attributes", {{"POSITION", b.accessor(p.data(), 3, 5123, "VEC3", 6)}}}});
         }},
        {"floatindices", "for indices",
         [&](GltfBuilder& b) {
             std::vector<float> i = {0, 1, 2};
             b.single({{"attributes", {{"POSITION", b.positions(quad)}}},
                       {"indices", b.accessor(i.data(), 3, 5126, "SCALAR", 4)}});
         }},
        {"oob", "index 9 at position 2 is out of range",
         [&](GltfBuilder& b) {
             b.single(
                 {{"attributes", {{"POSITION", b.positions(quad)}}}, {"indices", b.indices16({0, 1, 9})}});
         }},
        {"noaccessor", "accessor 7 does not exist",
         [&](GltfBuilder& b) {
             b.single({{"attributes", {{"POSITION", 7}}}});
         }},
        {"short", "do not fit in buffer view",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["count"] = 40;
         }},
        {"loop", "recursive nodes",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["nodes"] = json::array({{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}});
         }},
        {"twoparents", "node 1 already has parent 0 (nodes must form a tree)",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["nodes"] = json::array({{{"children", {1}}}, {{"mesh", 0}}, {{"children", {1}}}});
         }},
        {"meshopt", "unsupported extension EXT_meshopt_compression",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["extensionsRequired"] = {"EXT_meshopt_compression"};
         }},
        {"badmaterial", "/meshes/0/primitives/0/material: material 3 does not exist",
         [&](GltfBuilder& b) {
             b.single({{"attributes", {{"POSITION", b.positions(quad)}}}, {"material", 3}});
         }},
        {"badkey", "unknown interpolation 'bouncy'",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["meshes"][0]["primitives"][0]["extensions"][kEaselExtension]["keys"]["pigment"] =
                 json::array({{{"time", 0}, {"interpolation", "bouncy"}}});
         }},
    };
    for (auto& c : cases) {
        GltfBuilder b;
        c.edit(b);
        const std::string path = b.write(dir + "/" + c.name + ".gltf");
        std::string err = loadError(path);
        EXPECT_EQ(err.rfind(path + ": ", 0), 0u) << c.name << ": " << err;
        EXPECT_NE(err.find(c.expected), std::string::npos) << c.name << ": " << err;
    }
}

TEST_F(GltfHandMade, MissingTruncatedAndForeignFiles) {
    EXPECT_NE(loadError(dir + "/nothing.gltf").find("file not found"), std::string::npos);
    std::ofstream(dir + "/empty.gltf").close();
    EXPECT_NE(loadError(dir + "/empty.gltf").find("file is empty"), std::string::npos);
    std::ofstream(dir + "/text.gltf") << "this is not json";
    EXPECT_NE(loadError(dir + "/text.gltf").find("not a glTF file"), std::string::npos);
    std::ofstream(dir + "/notgltf.gltf") << R"({"hello": 1})";
    EXPECT_NE(loadError(dir + "/notgltf.gltf").find("/asset: missing"), std::string::npos);
    std::ofstream(dir + "/cut.gltf") << R"({"asset": {"version": "2.0"}, "nodes": [)";
    EXPECT_NE(loadError(dir + "/cut.gltf").find("invalid JSON"), std::string::npos);
    std::ofstream(dir + "/x.xyz") << "whatever";
    EXPECT_NE(loadError(dir + "/x.xyz").find("unsupported file format"), std::string::npos);

    if (fs::exists(kModels)) {
        auto bytes = fileBytes(kModels + "/BoxTextured-glTF-Binary/BoxTextured.glb");
        for (size_t keep : {size_t(10), bytes.size() / 2, bytes.size() - 1}) {
            std::ofstream out(dir + "/cut.glb", std::ios::binary);
            out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(keep));
            out.close();
            EXPECT_NE(loadError(dir + "/cut.glb").find("truncated"), std::string::npos)
                << keep << ": " << loadError(dir + "/cut.glb");
        }
    }
}

TEST_F(GltfHandMade, AFailedLoadLeavesTheOpenSceneAlone) {
    GltfBuilder good;
    good.single(
        {{"attributes", {{"POSITION", good.positions(quad)}}}, {"indices", good.indices16({0, 1, 2})}});
    Scene open = loadScene(good.write(dir + "/good.gltf"));
    GltfBuilder bad;
    bad.single({{"attributes", {{"POSITION", bad.positions(quad)}}}, {"indices", bad.indices16({0, 1, 99})}});
    const std::string badPath = bad.write(dir + "/bad.gltf");
    Scene before = open;
    EXPECT_THROW(open = loadScene(badPath), std::runtime_error);
    expectSameScene(before, open);
}
