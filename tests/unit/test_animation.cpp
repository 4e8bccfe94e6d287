// Node animations (scene/animation.h) and their glTF import/export (io/gltf_animation.h), against values
// computed by hand.
#include "edit/editor.h"
#include "gltf_test_support.h"
#include "io/scene_io.h"
#include "scene/animation.h"
#include "scene/primitives.h"
#include "scene/scene.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

using namespace easel;
using easel::test::json;

namespace {

AnimationSampler sampler(std::vector<float> in, std::vector<float> out, AnimationInterpolation i) {
    AnimationSampler s;
    s.input = std::move(in);
    s.output = std::move(out);
    s.interpolation = i;
    return s;
}

void expectVec(glm::vec4 got, glm::vec4 want, float eps = 1e-6f) {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], eps) << "component " << c;
}

} // namespace

TEST(Animation, LinearTranslationInterpolatesAndClamps) {
    auto s = sampler({0.0f, 2.0f}, {0, 0, 0, 4, 2, -2}, AnimationInterpolation::Linear);
    ASSERT_FALSE(checkAnimationSampler(s, AnimationPath::Translation));
    // s = 0.25 at t = 0.5: a quarter of the way.
    expectVec(sampleAnimation(s, AnimationPath::Translation, 0.5), {1.0f, 0.5f, -0.5f, 0.0f});
    expectVec(sampleAnimation(s, AnimationPath::Translation, 1.5), {3.0f, 1.5f, -1.5f, 0.0f});
    // Before the first key and after the last the end keys hold; a key's time gives the key exactly.
    expectVec(sampleAnimation(s, AnimationPath::Translation, -1.0), {0, 0, 0, 0}, 0.0f);
    expectVec(sampleAnimation(s, AnimationPath::Translation, 2.0), {4, 2, -2, 0}, 0.0f);
    expectVec(sampleAnimation(s, AnimationPath::Translation, 9.0), {4, 2, -2, 0}, 0.0f);
}

TEST(Animation, StepHoldsUntilTheNextKey) {
    auto s = sampler({0.0f, 1.0f, 3.0f}, {1, 1, 1, 2, 2, 2, 5, 5, 5}, AnimationInterpolation::Step);
    expectVec(sampleAnimation(s, AnimationPath::Scale, 0.999), {1, 1, 1, 0}, 0.0f);
    expectVec(sampleAnimation(s, AnimationPath::Scale, 1.0), {2, 2, 2, 0}, 0.0f);
    expectVec(sampleAnimation(s, AnimationPath::Scale, 2.9), {2, 2, 2, 0}, 0.0f);
    expectVec(sampleAnimation(s, AnimationPath::Scale, 3.0), {5, 5, 5, 0}, 0.0f);
}

TEST(Animation, LinearRotationIsSlerpOnTheShortArc) {
    const float h = std::sqrt(0.5f);
    // Identity to 90 degrees about Z: halfway is 45 degrees, (0, 0, sin 22.5, cos 22.5).
    auto s = sampler({0.0f, 1.0f}, {0, 0, 0, 1, 0, 0, h, h}, AnimationInterpolation::Linear);
    expectVec(sampleAnimation(s, AnimationPath::Rotation, 0.5), {0, 0, 0.3826834f, 0.9238795f});
    // A quarter: 22.5 degrees, (0, 0, sin 11.25, cos 11.25).
    expectVec(sampleAnimation(s, AnimationPath::Rotation, 0.25), {0, 0, 0.1950903f, 0.9807853f});
    // The same rotation written with the opposite sign goes the short way too.
    auto n = sampler({0.0f, 1.0f}, {0, 0, 0, 1, 0, 0, -h, -h}, AnimationInterpolation::Linear);
    expectVec(sampleAnimation(n, AnimationPath::Rotation, 0.5), {0, 0, 0.3826834f, 0.9238795f});
}

TEST(Animation, CubicSplineIsHermiteWithTangentsScaledByTheInterval) {
    // x from 0 to 1 over [0, 1], zero tangents: smoothstep, 3 s^2 - 2 s^3; at s = 0.25: 0.15625.
    // Elements per key: in-tangent, value, out-tangent.
    auto flat = sampler({0.0f, 1.0f}, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0},
                        AnimationInterpolation::CubicSpline);
    ASSERT_FALSE(checkAnimationSampler(flat, AnimationPath::Translation));
    EXPECT_NEAR(sampleAnimation(flat, AnimationPath::Translation, 0.25).x, 0.15625f, 1e-6f);
    EXPECT_NEAR(sampleAnimation(flat, AnimationPath::Translation, 0.5).x, 0.5f, 1e-6f);
    // Over [0, 2] with slope 1 at both ends: d = 2, s = 0.25 at t = 0.5:
    //   2 (s^3 - 2 s^2 + s) + (3 s^2 - 2 s^3) + 2 (s^3 - s^2) = 0.28125 + 0.15625 - 0.09375 = 0.34375.
    auto sloped = sampler({0.0f, 2.0f}, {1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0},
                          AnimationInterpolation::CubicSpline);
    EXPECT_NEAR(sampleAnimation(sloped, AnimationPath::Translation, 0.5).x, 0.34375f, 1e-6f);
    // Keys hold their values exactly; outside the keys the end values hold.
    EXPECT_EQ(sampleAnimation(sloped, AnimationPath::Translation, 2.0).x, 1.0f);
    EXPECT_EQ(sampleAnimation(sloped, AnimationPath::Translation, -3.0).x, 0.0f);
}

TEST(Animation, SamplerChecksNameTheProblem) {
    auto bad = sampler({0.0f, 0.0f}, {0, 0, 0, 1, 1, 1}, AnimationInterpolation::Linear);
    auto e = checkAnimationSampler(bad, AnimationPath::Translation);
    ASSERT_TRUE(e);
    EXPECT_NE(e->find("increase"), std::string::npos) << *e;
    auto shortOut = sampler({0.0f, 1.0f}, {0, 0, 0, 1}, AnimationInterpolation::Linear);
    e = checkAnimationSampler(shortOut, AnimationPath::Rotation);
    ASSERT_TRUE(e);
    EXPECT_NE(e->find("need 8"), std::string::npos) << *e;
    auto cubic = sampler({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, AnimationInterpolation::CubicSpline);
    e = checkAnimationSampler(cubic, AnimationPath::Scale);
    ASSERT_TRUE(e);
    EXPECT_NE(e->find("CUBICSPLINE"), std::string::npos) << *e;
}

TEST(Animation, ApplyWritesNodeTransformsAndSkipsMatrixNodes) {
    Scene s;
    s.nodes.resize(2);
    s.nodes[1].transform.useMatrix = true;
    Animation a;
    a.samplers.push_back(sampler({0.0f, 1.0f}, {0, 0, 0, 2, 0, 0}, AnimationInterpolation::Linear));
    a.channels.push_back({0, 0, AnimationPath::Translation});
    a.channels.push_back({0, 1, AnimationPath::Translation});
    a.channels.push_back({0, 7, AnimationPath::Translation}); // no such node: skipped
    s.animations.push_back(a);
    EXPECT_TRUE(applyAnimations(s, 0.5));
    EXPECT_EQ(s.nodes[0].transform.translation, glm::vec3(1, 0, 0));
    EXPECT_EQ(s.nodes[1].transform.translation, glm::vec3(0));
    EXPECT_FALSE(applyAnimations(s, 0.5)); // nothing changes the second time
    auto range = animationTimeRange(s.animations);
    ASSERT_TRUE(range);
    EXPECT_EQ(range->first, 0.0);
    EXPECT_EQ(range->second, 1.0);
}

namespace {

Scene animatedDemo() {
    Scene s = makeDemoScene();
    const float h = std::sqrt(0.5f);
    Animation a;
    a.name = "spin";
    a.samplers.push_back(
        sampler({0.0f, 1.0f, 2.0f}, {0, 0, 0, 0, 1, 0, 0, 0, 0}, AnimationInterpolation::Linear));
    a.samplers.push_back(sampler({0.0f, 1.0f}, {0, 0, 0, 1, 0, h, 0, h}, AnimationInterpolation::Step));
    a.samplers.push_back(sampler({0.0f, 1.5f}, {0, 0, 0, 1, 1, 1, 0.5f, 0, 0, 0, 0, 0, 2, 2, 2, 0, 0, 0},
                                 AnimationInterpolation::CubicSpline));
    a.channels.push_back({0, 1, AnimationPath::Translation});
    a.channels.push_back({1, 2, AnimationPath::Rotation});
    a.channels.push_back({2, 3, AnimationPath::Scale});
    s.animations.push_back(a);
    return s;
}

} // namespace

TEST(GltfAnimation, RoundTripsThroughGltfAndGlb) {
    const Scene s = animatedDemo();
    const std::string dir = test::tempDir("animation");
    for (const char* name : {"/anim.gltf", "/anim.glb"}) {
        SCOPED_TRACE(name);
        const std::string path = dir + name;
        saveScene(s, path);
        Scene back = loadScene(path);
        ASSERT_EQ(back.animations.size(), 1u);
        EXPECT_EQ(back.animations, s.animations); // bit for bit: float accessors
        for (const auto& w : back.warnings) EXPECT_EQ(w.find("animation"), std::string::npos) << w;
        if (auto r = test::validate(path)) {
            EXPECT_EQ(r->errors, 0) << r->codes;
        }
    }
}

TEST(GltfAnimation, ImportErrorsNameTheField) {
    const std::string dir = test::tempDir("animation_bad");
    const std::string good = dir + "/good.gltf";
    saveScene(animatedDemo(), good);
    json doc = json::parse(std::ifstream(good));
    auto variant = [&](const std::string& name, auto edit) {
        json d = doc;
        edit(d);
        const std::string p = dir + "/" + name + ".gltf";
        std::ofstream(p) << d.dump();
        // The .bin beside the original is shared by every variant.
        return p;
    };
    auto expectError = [&](const std::string& path, const std::string& fragment) {
        try {
            loadScene(path);
            ADD_FAILURE() << path << " loaded";
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    };
    expectError(variant("node", [](json& d) { d["animations"][0]["channels"][0]["target"]["node"] = 99; }),
                "/animations/0/channels/0/target/node: node 99 does not exist");
    expectError(variant("sampler", [](json& d) { d["animations"][0]["channels"][1]["sampler"] = 5; }),
                "/animations/0/channels/1/sampler: sampler 5 does not exist");
    expectError(
        variant("interp", [](json& d) { d["animations"][0]["samplers"][0]["interpolation"] = "BOUNCE"; }),
        "/animations/0/samplers/0/interpolation: unknown interpolation 'BOUNCE'");
    // Rotation output read as translation: the accessor is VEC4, a translation needs VEC3.
    expectError(
        variant("type", [](json& d) { d["animations"][0]["channels"][1]["target"]["path"] = "translation"; }),
        "/animations/0/samplers/1/output");
    // A weights channel on a node whose mesh has no morph targets is refused (scene/deform.h).
    expectError(
        variant("weights", [](json& d) { d["animations"][0]["channels"][2]["target"]["path"] = "weights"; }),
        "/animations/0/channels/2/target/node: node 3 has no mesh with morph targets");
    // An unknown path is skipped with a warning, not an error.
    Scene w = loadScene(
        variant("pointer", [](json& d) { d["animations"][0]["channels"][2]["target"]["path"] = "pointer"; }));
    ASSERT_EQ(w.animations.size(), 1u);
    EXPECT_EQ(w.animations[0].channels.size(), 2u);
    bool warned = false;
    for (const auto& m : w.warnings) warned |= m.find("path 'pointer' is not animated") != std::string::npos;
    EXPECT_TRUE(warned);
}

// The editor's timeline plays the scene's own animations as `easel render --frames` does (both go through
// Editor::setFrame), so the viewport at a frame is that frame of the final render.
TEST(Animation, TheEditorTimelinePlaysTheScenesAnimations) {
    Scene s = animatedDemo();
    s.timeline.fps = 24.0;
    Editor editor(s);
    editor.changes().clear();
    editor.setFrame(24.0); // t = 1 s
    EXPECT_TRUE(editor.changes().transforms);
    EXPECT_NEAR(s.nodes[1].transform.translation.y, 1.0f, 1e-6f);
    editor.changes().clear();
    editor.setFrame(24.0); // the same time again changes nothing
    EXPECT_FALSE(editor.changes().transforms);
    editor.setFrame(0.0);
    EXPECT_NEAR(s.nodes[1].transform.translation.y, 0.0f, 1e-6f);
    EXPECT_FALSE(editor.history().canUndo()) << "playing the timeline is not an edit";
}

// Sampler accessors go through the importer's one checked reader (io/gltf/gltf_accessor.h), as mesh, skin
// and morph-target accessors do: each hostile file of the regression corpus (made by
// tests/data/regression/make_animation_cases.py) is refused at once, before anything is allocated or read,
// naming the sampler's field and the problem, in .gltf and .glb form alike.
TEST(GltfAnimation, HostileSamplerAccessorsAreRefusedBeforeAnyRead) {
    const std::string corpus = std::string(EASEL_TEST_DATA) + "/regression/";
    const std::pair<const char*, const char*> cases[] = {
        // count x 12 bytes wraps to 2 floats: the old reader allocated 2 and wrote 6e18 (SIGSEGV).
        {"animation-output-count-times-size-wraps",
         "/animations/0/samplers/0/output: accessor 2: 6148914691236517206 elements are too many"},
        {"animation-output-count-times-stride-wraps",
         "/animations/0/samplers/0/output: accessor 2: 4611686018427387905 elements are too many"},
        {"animation-input-view-offset-near-2-63", "/animations/0/samplers/0/input: accessor 1 reads past the "
                                                  "end of buffer 0: buffer view 1 covers bytes "
                                                  "9223372036854775804 + 8, the buffer has 68"},
        // byteOffset + byteLength wraps to 8: the old reader read 12 bytes in front of the buffer.
        {"animation-input-view-offset-wraps-before-buffer",
         "/animations/0/samplers/0/input: accessor 1 reads past the end of buffer 0: buffer view 1 covers "
         "bytes "
         "18446744073709551604 + 20, the buffer has 68"},
        {"animation-input-accessor-offset-wraps", "/animations/0/samplers/0/input: accessor 1 reads past the "
                                                  "end of buffer view 1: 2 elements do not fit"},
        // 2^30 keys were allocated (4 GiB) before the check against the view.
        {"animation-input-count-2-30",
         "/animations/0/samplers/0/input: accessor 1 reads past the end of buffer "
         "view 1: 1073741824 elements do not fit in buffer view 1"},
        {"animation-output-past-accessor-end", "/animations/0/samplers/0/output: accessor 2 reads past the "
                                               "end of buffer view 2: 2 elements do not fit"},
        {"animation-output-without-view-huge", "/animations/0/samplers/0/output: accessor 2: 134217728 "
                                               "elements of 12 bytes without a buffer view are "
                                               "more than the file's buffers hold (68 bytes)"},
    };
    for (const auto& [name, reason] : cases)
        for (const char* form : {"gltf_json/", "glb/"}) {
            const std::string path = corpus + form + name + (std::string(form) == "glb/" ? ".glb" : ".gltf");
            SCOPED_TRACE(path);
            const auto start = std::chrono::steady_clock::now();
            try {
                loadScene(path);
                ADD_FAILURE() << "loaded";
            } catch (const std::runtime_error& e) {
                const std::string what = e.what();
                EXPECT_EQ(what.rfind(path + ": " + reason, 0), 0u) << what;
                EXPECT_EQ(what.find('\n'), std::string::npos) << what;
            }
            EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
        }
    // The unmutated scene they come from loads, with its animation.
    Scene ok = loadScene(corpus + "gltf_json/animation-valid.gltf");
    ASSERT_EQ(ok.animations.size(), 1u);
    EXPECT_EQ(ok.animations[0].samplers.at(0).input.size(), 2u);
}
