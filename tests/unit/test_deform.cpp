// Skins and morph targets (scene/deform.h): joint matrices and linear blend skinning, morph deltas,
// their evaluation per frame (scene/animation.h), glTF import with every allowed JOINTS_0 / WEIGHTS_0
// component type, refusals that name the element, and the round trip through export.
#include "gltf_test_support.h"
#include "io/scene_io.h"
#include "scene/animation.h"
#include "scene/deform.h"
#include "scene/primitives.h"
#include "scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace easel;
using easel::test::GltfBuilder;
using easel::test::json;
namespace fs = std::filesystem;

namespace {

const std::string kModels = "/usr/share/assimp/models/glTF2";

void expectNear(glm::vec3 got, glm::vec3 want, float eps = 1e-5f) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], eps) << "component " << c;
}

glm::vec3 worldOf(const Scene& s, int node, size_t vertex) {
    const Primitive& p = s.meshes[static_cast<size_t>(s.nodes[static_cast<size_t>(node)].mesh)].primitives[0];
    return glm::vec3(s.worldMatrices()[static_cast<size_t>(node)] * glm::vec4(p.drawnPosition(vertex), 1.0f));
}

// A triangle skinned to two joints (nodes 1 and 2, both roots at the origin): vertex 0 follows joint 0,
// vertex 1 joint 1, vertex 2 both by half. The mesh node sits at (5, 0, 0), which the skin cancels out.
Scene twoJointScene() {
    Scene s;
    Primitive p =
        makePrimitive({{0, 0, 0}, {1, 0, 0}, {0, 2, 0}}, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}, {}, {{0, 1, 2}});
    p.joints = {{0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}};
    p.jointWeights = {{1, 0, 0, 0}, {1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}};
    const int mesh = addObject(s, "skinned", std::move(p), glm::vec3(0.8f), glm::vec3(5, 0, 0));
    EXPECT_EQ(addSkin(s, mesh, 2), 1);
    return s;
}

// A LINEAR weights channel on `node` (one morph target) from 0 at t = 0 to 1 at t = 1.
Animation weightsAnimation(int node) {
    Animation a;
    AnimationSampler smp;
    smp.input = {0.0f, 1.0f};
    smp.output = {0.0f, 1.0f};
    a.samplers.push_back(smp);
    a.channels.push_back({0, node, AnimationPath::Weights});
    return a;
}

// A triangle with one morph target that lifts vertex 2 by 2 along z (and tilts its normal).
Scene morphScene() {
    Scene s;
    Primitive p =
        makePrimitive({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}, {}, {{0, 1, 2}});
    MorphTarget t;
    t.positions = {{0, 0, 0}, {0, 0, 0}, {0, 0, 2}};
    t.normals = {{0, 0, 0}, {0, 0, 0}, {1, 0, -1}};
    p.targets.push_back(t);
    addObject(s, "morphed", std::move(p), glm::vec3(0.8f), glm::vec3(0.0f));
    s.meshes[0].weights = {0.5f};
    return s;
}

} // namespace

TEST(Deform, TwoJointSkinMovesAHalfWeightedVertexHalfway) {
    Scene s = twoJointScene();
    EXPECT_TRUE(updatePoses(s));
    // Bind pose (joints at the origin, identity inverse binds): the world positions are the rest ones, the
    // mesh node's own translation cancelled by the skin.
    expectNear(worldOf(s, 0, 2), {0, 2, 0});
    s.nodes[2].transform.translation = {2, 0, 0};
    EXPECT_TRUE(updatePoses(s));
    expectNear(worldOf(s, 0, 0), {0, 0, 0}); // joint 0 only: stays
    expectNear(worldOf(s, 0, 1), {3, 0, 0}); // joint 1 only: moves by 2
    expectNear(worldOf(s, 0, 2), {1, 2, 0}); // 0.5 / 0.5: halfway
    // A rotation of joint 1 by 90 degrees about z turns vertex 1 and its normal stays unit length.
    s.nodes[2].transform.translation = {0, 0, 0};
    s.nodes[2].transform.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
    updatePoses(s);
    expectNear(worldOf(s, 0, 1), {0, 1, 0});
    EXPECT_NEAR(glm::length(s.meshes[0].primitives[0].posedNormals[2]), 1.0f, 1e-5f);
}

TEST(Deform, InverseBindMatricesAreAppliedBeforeTheJoint) {
    Scene s = twoJointScene();
    // Joint 1 bound at (0, 2, 0): its inverse bind takes the vertex to joint space first.
    s.skins[0].inverseBindMatrices[1] = glm::translate(glm::mat4(1.0f), glm::vec3(0, -2, 0));
    s.nodes[2].transform.translation = {0, 2, 0}; // at its bind position: nothing moves
    updatePoses(s);
    expectNear(worldOf(s, 0, 1), {1, 0, 0});
    s.nodes[2].transform.translation = {0, 3, 0};
    updatePoses(s);
    expectNear(worldOf(s, 0, 1), {1, 1, 0});
}

TEST(Deform, MorphWeightMovesAVertexByThatShareOfItsDelta) {
    Scene s = morphScene();
    EXPECT_TRUE(updatePoses(s));
    const Primitive& p = s.meshes[0].primitives[0];
    expectNear(p.posedPositions[2], {0, 1, 1}); // mesh.weights 0.5: half of (0, 0, 2)
    expectNear(p.posedPositions[0], {0, 0, 0});
    expectNear(p.posedNormals[2], glm::normalize(glm::vec3(0.5f, 0, 0.5f)));
    // node.weights overrides the mesh's.
    s.nodes[0].weights = {1.0f};
    updatePoses(s);
    expectNear(p.posedPositions[2], {0, 1, 2});
    // The weights are padded with zeros to the number of targets.
    EXPECT_EQ(morphWeights(s, 0, 3), (std::vector<float>{1.0f, 0.0f, 0.0f}));
}

TEST(Deform, MorphDeltasComeBeforeTheSkin) {
    // Vertex 1 (rest (1, 0, 0), joint 1 only) with a morph delta of (0, 0, 2) at weight 0.5: morphed to
    // (1, 0, 1), which the joint then moves. Skinning first and adding the delta after would give the same
    // translation but not the same rotation.
    Scene s = twoJointScene();
    MorphTarget t;
    t.positions = {{0, 0, 0}, {0, 0, 2}, {0, 0, 0}};
    t.normals = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    s.meshes[0].primitives[0].targets.push_back(t);
    s.meshes[0].weights = {0.5f};
    EXPECT_TRUE(updatePoses(s));
    expectNear(worldOf(s, 0, 1), {1, 0, 1}); // bind pose: rest + 0.5 x delta
    s.nodes[2].transform.translation = {2, 0, 0};
    EXPECT_TRUE(updatePoses(s));
    expectNear(worldOf(s, 0, 1), {3, 0, 1}); // moved by the joint's translation
    expectNear(worldOf(s, 0, 0), {0, 0, 0}); // joint 0, no delta: stays
    // 90 degrees about x turns the morphed (1, 0, 1) to (1, -1, 0); skin-then-morph would give (1, 0, 1).
    s.nodes[2].transform.translation = {0, 0, 0};
    s.nodes[2].transform.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0));
    EXPECT_TRUE(updatePoses(s));
    expectNear(worldOf(s, 0, 1), {1, -1, 0});
}

TEST(Deform, AStaticFrameChangesNothing) {
    Scene s = twoJointScene();
    EXPECT_TRUE(updatePoses(s));
    const uint64_t version = s.meshes[0].primitives[0].poseVersion;
    EXPECT_FALSE(updatePoses(s));
    EXPECT_EQ(s.meshes[0].primitives[0].poseVersion, version);
    s.nodes[2].transform.translation = {0, 1, 0};
    EXPECT_TRUE(updatePoses(s));
    EXPECT_GT(s.meshes[0].primitives[0].poseVersion, version);
    // Meshes that do not deform get no pose.
    Scene plain;
    addObject(plain, "box", makeBox(glm::vec3(1.0f)), glm::vec3(1.0f), glm::vec3(0.0f));
    EXPECT_FALSE(updatePoses(plain));
    EXPECT_TRUE(plain.meshes[0].primitives[0].posedPositions.empty());
}

TEST(Deform, WeightsChannelsAnimateTheMorph) {
    Scene s = morphScene();
    s.animations.push_back(weightsAnimation(0));
    EXPECT_TRUE(applyAnimations(s, 0.25));
    EXPECT_EQ(s.nodes[0].weights, std::vector<float>{0.25f});
    expectNear(s.meshes[0].primitives[0].posedPositions[2], {0, 1, 0.5f});
    EXPECT_FALSE(applyAnimations(s, 0.25));
    EXPECT_TRUE(applyAnimations(s, 1.0));
    expectNear(s.meshes[0].primitives[0].posedPositions[2], {0, 1, 2});
    // A weights sampler whose output does not hold one value per target and key is refused.
    AnimationSampler bad = s.animations[0].samplers[0];
    bad.output = {0.0f, 1.0f, 2.0f};
    auto e = checkAnimationSampler(bad, AnimationPath::Weights, 1);
    ASSERT_TRUE(e);
    EXPECT_NE(e->find("1 morph targets"), std::string::npos) << *e;
}

TEST(Deform, SavedSkinsAndMorphsRoundTrip) {
    const std::string dir = test::tempDir("deform_roundtrip");
    Scene s = twoJointScene();
    s.skins[0].inverseBindMatrices[1] = glm::translate(glm::mat4(1.0f), glm::vec3(0, -2, 0));
    s.skins[0].hasInverseBindMatrices = true;
    Scene m = morphScene();
    s.meshes.push_back(m.meshes[0]);
    s.materials.push_back(m.materials[0]);
    s.meshes.back().primitives[0].material = static_cast<int>(s.materials.size()) - 1;
    Node morphNode;
    morphNode.mesh = static_cast<int>(s.meshes.size()) - 1;
    morphNode.weights = {0.75f};
    s.nodes.push_back(morphNode);
    s.roots.push_back(static_cast<int>(s.nodes.size()) - 1);
    s.animations.push_back(weightsAnimation(3));
    s.nodes[2].transform.translation = {1, 2, 0};
    updatePoses(s);
    for (const char* name : {"/skin.gltf", "/skin.glb"}) {
        SCOPED_TRACE(name);
        const std::string path = dir + name;
        saveScene(s, path);
        Scene b = loadScene(path);
        test::expectSameScene(s, b);
        EXPECT_EQ(b.skins, s.skins);
        EXPECT_EQ(b.animations, s.animations);
        EXPECT_EQ(b.nodes[0].skin, 0);
        EXPECT_EQ(b.nodes[3].weights, std::vector<float>{0.75f});
        EXPECT_EQ(b.meshes[1].weights, std::vector<float>{0.5f});
        for (size_t mi = 0; mi < 2; ++mi) {
            const Primitive &x = s.meshes[mi].primitives[0], &y = b.meshes[mi].primitives[0];
            EXPECT_EQ(x.joints, y.joints);
            EXPECT_EQ(x.jointWeights, y.jointWeights);
            EXPECT_EQ(x.targets, y.targets);
            // The file holds the rest pose; the loaded scene is posed as the saved one was.
            EXPECT_EQ(x.posedPositions, y.posedPositions);
        }
        for (const auto& w : b.warnings) EXPECT_EQ(w.find("skin"), std::string::npos) << w;
        if (auto r = test::validate(path)) {
            EXPECT_EQ(r->errors, 0) << r->codes;
        }
    }
    fs::remove_all(dir);
}

namespace {

// A skinned triangle in a file: JOINTS_0 and WEIGHTS_0 of the given component types.
struct SkinFile {
    GltfBuilder b;
    int joints = -1, weights = -1, ibm = -1;
    SkinFile(int jointType, int weightType) {
        int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 2, 0}});
        if (jointType == 5121) {
            std::vector<uint8_t> j = {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
            joints = b.accessor(j.data(), 3, 5121, "VEC4", 4);
        } else {
            std::vector<uint16_t> j = {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
            joints = b.accessor(j.data(), 3, 5123, "VEC4", 8);
        }
        if (weightType == 5126) {
            std::vector<float> w = {1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0};
            weights = b.accessor(w.data(), 3, 5126, "VEC4", 16);
        } else if (weightType == 5121) {
            std::vector<uint8_t> w = {255, 0, 0, 0, 255, 0, 0, 0, 128, 127, 0, 0};
            weights = b.accessor(w.data(), 3, 5121, "VEC4", 4);
        } else {
            std::vector<uint16_t> w = {65535, 0, 0, 0, 65535, 0, 0, 0, 32768, 32767, 0, 0};
            weights = b.accessor(w.data(), 3, 5123, "VEC4", 8);
        }
        if (weightType != 5126) b.doc["accessors"][static_cast<size_t>(weights)]["normalized"] = true;
        const glm::mat4 m[2] = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, -2, 0))};
        ibm = b.accessor(m, 2, 5126, "MAT4", 64);
        b.single({{"attributes", {{"POSITION", pos}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}}});
        b.doc["nodes"][0]["skin"] = 0;
        b.doc["nodes"].push_back({{"name", "jointA"}});
        b.doc["nodes"].push_back({{"name", "jointB"}, {"translation", {0, 3, 0}}});
        b.doc["scenes"][0]["nodes"] = {0, 1, 2};
        b.doc["skins"] = json::array({{{"joints", {1, 2}}, {"inverseBindMatrices", ibm}}});
    }
    // Points the primitive's attribute `name` at a new accessor of `count` elements.
    template <typename T>
    void attribute(const char* name, const std::vector<T>& data, size_t count, int type) {
        const size_t elem = 4 * sizeof(T);
        b.doc["meshes"][0]["primitives"][0]["attributes"][name] =
            b.accessor(data.data(), count, type, "VEC4", elem);
    }
};

std::string loadError(const std::string& path) {
    try {
        loadScene(path);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(loaded)";
}

// `file` changed by `edit`, written as dir/name.gltf: its load fails naming `fragment` and the file.
template <typename File, typename Edit>
void expectRefused(File file, const std::string& dir, const std::string& name, Edit edit,
                   const std::string& fragment) {
    edit(file);
    const std::string path = file.b.write(dir + "/" + name + ".gltf");
    const std::string e = loadError(path);
    EXPECT_NE(e.find(fragment), std::string::npos) << e;
    EXPECT_NE(e.find(path), std::string::npos) << e;
}

} // namespace

TEST(GltfSkin, EveryJointAndWeightTypeImportsAndPoses) {
    const std::string dir = test::tempDir("skin_types");
    for (int jt : {5121, 5123})
        for (int wt : {5126, 5121, 5123}) {
            SCOPED_TRACE(std::to_string(jt) + " " + std::to_string(wt));
            SkinFile f(jt, wt);
            Scene s = loadScene(f.b.write(dir + "/skin.gltf"));
            ASSERT_EQ(s.skins.size(), 1u);
            EXPECT_EQ(s.skins[0].joints, (std::vector<int>{1, 2}));
            const Primitive& p = s.meshes[0].primitives[0];
            ASSERT_EQ(p.joints.size(), 3u);
            EXPECT_EQ(p.joints[2], glm::u16vec4(0, 1, 0, 0));
            EXPECT_NEAR(p.jointWeights[2].x, 0.5f, 0.005f);
            // Joint B is bound at y = 2 and stands at y = 3: vertex 1 rises by 1, vertex 2 by a half.
            expectNear(worldOf(s, 0, 1), {1, 1, 0}, 1e-4f);
            expectNear(worldOf(s, 0, 2), {0, 2.5f, 0}, 0.01f);
            expectNear(worldOf(s, 0, 0), {0, 0, 0});
            for (const auto& w : s.warnings) EXPECT_EQ(w.find("skin"), std::string::npos) << w;
        }
    fs::remove_all(dir);
}

TEST(GltfSkin, BadSkinsAreRefusedWithTheElementPath) {
    const std::string dir = test::tempDir("skin_bad");
    auto refused = [&](const std::string& name, auto edit, const std::string& fragment) {
        expectRefused(SkinFile(5123, 5126), dir, name, edit, fragment);
    };
    refused(
        "joint_node", [](SkinFile& f) { f.b.doc["skins"][0]["joints"][1] = 99; },
        "/skins/0/joints/1: node 99 does not exist");
    refused(
        "joint_index",
        [](SkinFile& f) {
            std::vector<uint16_t> j = {0, 0, 0, 0, 5, 0, 0, 0, 0, 1, 0, 0};
            f.attribute("JOINTS_0", j, 3, 5123);
        },
        "/meshes/0/primitives/0/attributes/JOINTS_0: vertex 1 names joint 5; skin 0 (of /nodes/0) has 2 "
        "joints");
    refused(
        "weights_count",
        [](SkinFile& f) {
            std::vector<float> w = {1, 0, 0, 0, 1, 0, 0, 0};
            f.attribute("WEIGHTS_0", w, 2, 5126);
        },
        "/meshes/0/primitives/0/attributes/WEIGHTS_0: accessor 4 has 2 elements, POSITION has 3");
    refused(
        "ibm_count", [](SkinFile& f) { f.b.doc["accessors"][static_cast<size_t>(f.ibm)]["count"] = 1; },
        "/skins/0/inverseBindMatrices: accessor 3 has 1 matrices, fewer than the 2 joints");
    refused(
        "ibm_nan",
        [](SkinFile& f) {
            std::vector<float> m(32, 0.0f);
            m[5] = std::nanf("");
            f.b.doc["skins"][0]["inverseBindMatrices"] = f.b.accessor(m.data(), 2, 5126, "MAT4", 64);
        },
        "/skins/0/inverseBindMatrices: accessor 4: element 0 is not a finite number");
    refused(
        "weights_unnormalized",
        [](SkinFile& f) {
            std::vector<uint8_t> w = {255, 0, 0, 0, 255, 0, 0, 0, 128, 127, 0, 0};
            f.attribute("WEIGHTS_0", w, 3, 5121);
        },
        "/meshes/0/primitives/0/attributes/WEIGHTS_0: accessor 4: integer components must be normalized");
    refused(
        "joints_float",
        [](SkinFile& f) {
            f.b.doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] =
                f.b.doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"];
        },
        "/meshes/0/primitives/0/attributes/JOINTS_0: accessor 2: wrong component type FLOAT for joints");
    refused(
        "no_weights",
        [](SkinFile& f) { f.b.doc["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0"); },
        "/meshes/0/primitives/0/attributes: JOINTS_0 without WEIGHTS_0");
    refused(
        "skin_index", [](SkinFile& f) { f.b.doc["nodes"][0]["skin"] = 3; },
        "/nodes/0/skin: skin 3 does not exist");
    fs::remove_all(dir);
}

namespace {

// A triangle with one POSITION + NORMAL morph target.
struct MorphFile {
    GltfBuilder b;
    MorphFile() {
        int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
        int dp = b.positions({{0, 0, 0}, {0, 0, 0}, {0, 0, 2}});
        int dn = b.vec3s({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}});
        b.single({{"attributes", {{"POSITION", pos}}},
                  {"targets", json::array({{{"POSITION", dp}, {"NORMAL", dn}}})}});
        b.doc["meshes"][0]["weights"] = {0.5};
    }
};

} // namespace

TEST(GltfMorph, TargetsAndWeightsImportAndPose) {
    const std::string dir = test::tempDir("morph");
    MorphFile f;
    Scene s = loadScene(f.b.write(dir + "/morph.gltf"));
    const Primitive& p = s.meshes[0].primitives[0];
    ASSERT_EQ(p.targets.size(), 1u);
    EXPECT_EQ(s.meshes[0].weights, std::vector<float>{0.5f});
    expectNear(p.posedPositions[2], {0, 1, 1});
    for (const auto& w : s.warnings) EXPECT_EQ(w.find("morph"), std::string::npos) << w;
    // node.weights overrides; a weights animation drives it.
    f.b.doc["nodes"][0]["weights"] = {1.0};
    std::vector<float> times = {0, 1}, values = {0, 1};
    int in = f.b.accessor(times.data(), 2, 5126, "SCALAR", 4);
    f.b.doc["accessors"][static_cast<size_t>(in)]["min"] = {0};
    f.b.doc["accessors"][static_cast<size_t>(in)]["max"] = {1};
    int out = f.b.accessor(values.data(), 2, 5126, "SCALAR", 4);
    f.b.doc["animations"] =
        json::array({{{"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}},
                      {"samplers", {{{"input", in}, {"output", out}}}}}});
    Scene a = loadScene(f.b.write(dir + "/morph_anim.gltf"));
    expectNear(a.meshes[0].primitives[0].posedPositions[2], {0, 1, 2});
    ASSERT_EQ(a.animations.size(), 1u);
    EXPECT_EQ(a.animations[0].channels[0].path, AnimationPath::Weights);
    applyAnimations(a, 0.5);
    expectNear(a.meshes[0].primitives[0].posedPositions[2], {0, 1, 1});
    fs::remove_all(dir);
}

TEST(GltfMorph, BadMorphsAreRefusedWithTheElementPath) {
    const std::string dir = test::tempDir("morph_bad");
    auto refused = [&](const std::string& name, auto edit, const std::string& fragment) {
        expectRefused(MorphFile(), dir, name, edit, fragment);
    };
    refused(
        "mesh_weights",
        [](MorphFile& f) {
            f.b.doc["meshes"][0]["weights"] = {0.5, 0.5};
        },
        "/meshes/0/weights: 2 weight(s), the mesh has 1 morph target(s)");
    refused(
        "node_weights",
        [](MorphFile& f) {
            f.b.doc["nodes"][0]["weights"] = {0.5, 0.5, 1};
        },
        "/nodes/0/weights: 3 weight(s), its mesh has 1 morph target(s)");
    refused(
        "delta_count",
        [](MorphFile& f) {
            int d = f.b.vec3s({{0, 0, 0}, {0, 0, 1}});
            f.b.doc["meshes"][0]["primitives"][0]["targets"][0]["POSITION"] = d;
        },
        "/meshes/0/primitives/0/targets/0/POSITION: accessor 3 has 2 elements, POSITION has 3");
    refused(
        "delta_nan",
        [](MorphFile& f) {
            int d = f.b.vec3s({{0, 0, 0}, {0, std::nanf(""), 1}, {0, 0, 0}});
            f.b.doc["meshes"][0]["primitives"][0]["targets"][0]["NORMAL"] = d;
        },
        "/meshes/0/primitives/0/targets/0/NORMAL: accessor 3: element 1 is not a finite number");
    refused(
        "anim_count",
        [](MorphFile& f) {
            std::vector<float> times = {0, 1}, values = {0, 1, 1};
            int in = f.b.accessor(times.data(), 2, 5126, "SCALAR", 4);
            int out = f.b.accessor(values.data(), 3, 5126, "SCALAR", 4);
            f.b.doc["animations"] = json::array(
                {{{"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}},
                  {"samplers", {{{"input", in}, {"output", out}}}}}});
        },
        "/animations/0/samplers/0: output has 3 values; 2 keys of weights (1 morph targets) need 2");
    fs::remove_all(dir);
}

TEST(GltfSkin, SampleFilesSkinAndMorphOverTime) {
    const std::string skinPath = kModels + "/simple_skin/simple_skin.gltf";
    const std::string cubePath =
        kModels + "/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf";
    if (!fs::exists(skinPath) || !fs::exists(cubePath))
        GTEST_SKIP() << kModels << " missing: install Debian's assimp-testmodels";
    Scene skin = loadScene(skinPath);
    ASSERT_EQ(skin.skins.size(), 1u);
    EXPECT_EQ(skin.skins[0].joints, (std::vector<int>{1, 2}));
    EXPECT_EQ(skin.nodes[0].skin, 0);
    for (const auto& w : skin.warnings) EXPECT_EQ(w.find("skin"), std::string::npos) << w;
    const Primitive& sp = skin.meshes[0].primitives[0];
    ASSERT_EQ(sp.joints.size(), sp.vertexCount());
    auto range = animationTimeRange(skin.animations);
    ASSERT_TRUE(range);
    applyAnimations(skin, range->first);
    const std::vector<glm::vec3> first = sp.posedPositions;
    ASSERT_EQ(range->first, 0.0);
    applyAnimations(skin, 1.0); // the file's joint 1 (node 2) is turned 90 degrees about z at 1 s
    // Vertices bound to joint 0 alone (node 1, not animated) stay; those with weight on joint 1 move.
    size_t still = 0, moved = 0;
    for (size_t v = 0; v < sp.vertexCount(); ++v) {
        float onJoint1 = 0.0f;
        for (int k = 0; k < 4; ++k) onJoint1 += sp.joints[v][k] == 1 ? sp.jointWeights[v][k] : 0.0f;
        const bool onlyJoint0 = onJoint1 == 0.0f;
        const float d = glm::length(sp.posedPositions[v] - first[v]);
        if (onlyJoint0) {
            EXPECT_LT(d, 1e-5f) << "vertex " << v;
            ++still;
        } else if (d > 1e-3f) {
            ++moved;
        }
    }
    EXPECT_GT(still, 0u);
    EXPECT_GT(moved, 0u);

    Scene cube = loadScene(cubePath);
    const Primitive& cp = cube.meshes[0].primitives[0];
    EXPECT_EQ(cp.targets.size(), 2u);
    for (const auto& w : cube.warnings) EXPECT_EQ(w.find("morph"), std::string::npos) << w;
    ASSERT_EQ(cube.animations.size(), 1u);
    EXPECT_EQ(cube.animations[0].channels[0].path, AnimationPath::Weights);
    auto cr = animationTimeRange(cube.animations);
    ASSERT_TRUE(cr);
    applyAnimations(cube, cr->first);
    const std::vector<glm::vec3> rest = cp.posedPositions;
    applyAnimations(cube, 0.5 * (cr->first + cr->second));
    size_t changed = 0;
    for (size_t v = 0; v < cp.vertexCount(); ++v)
        changed += glm::length(cp.posedPositions[v] - rest[v]) > 1e-3f;
    EXPECT_GT(changed, 0u);
    EXPECT_LT(changed, cp.vertexCount()); // the morphs move part of the cube
}
