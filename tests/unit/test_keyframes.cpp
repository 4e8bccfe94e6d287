#include "edit/editor.h"
#include "grid_mesh.h"
#include "scene/keyframes.h"
#include "style/style.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace easel;
using namespace easel::testing;

namespace {
PaintKey key(double t, Interpolation i, std::vector<uint32_t> v, std::vector<glm::vec3> x) {
    return PaintKey{t, i, std::move(v), std::move(x)};
}
bool bitsEqual(glm::vec3 a, glm::vec3 b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}
} // namespace

TEST(Keyframes, InterpolationFactors) {
    EXPECT_EQ(interpolationFactor(Interpolation::Step, 0.7), 0.0);
    EXPECT_EQ(interpolationFactor(Interpolation::Linear, 0.25), 0.25);
    EXPECT_DOUBLE_EQ(interpolationFactor(Interpolation::Smooth, 0.25), 0.0625 * 2.5);
    EXPECT_EQ(interpolationFactor(Interpolation::Smooth, 0.5), 0.5);
    EXPECT_EQ(interpolationFactor(Interpolation::Linear, -1.0), 0.0);
    EXPECT_EQ(interpolationFactor(Interpolation::Linear, 2.0), 1.0);
}

TEST(Keyframes, PaintKeysAtBetweenAndBeyond) {
    for (Interpolation interp : {Interpolation::Step, Interpolation::Linear, Interpolation::Smooth}) {
        Primitive p = makeGridPrimitive(4, 1.0f); // 16 vertices
        auto& keys = p.keys.maps[static_cast<size_t>(ControlMap::Edge)];
        insertPaintKey(keys, key(2.0, interp, {1, 5}, {{0.3f, 0, 0}, {0, 1.7f, -2}}));
        insertPaintKey(keys, key(1.0, interp, {1, 3}, {{0.1f, 0, 0}, {0, 0, 4}}));
        ASSERT_EQ(keys.size(), 2u);
        EXPECT_EQ(keys[0].time, 1.0);
        // Holds before the first key and after the last.
        for (double t : {-5.0, 0.0, 1.0}) {
            auto r = evaluatePaintKeys(p, t);
            EXPECT_TRUE(bitsEqual(p.painted.value(ControlMap::Edge, 1), {0.1f, 0, 0})) << t;
            EXPECT_TRUE(bitsEqual(p.painted.value(ControlMap::Edge, 3), {0, 0, 4})) << t;
            EXPECT_EQ(p.painted.value(ControlMap::Edge, 5), glm::vec3(0.0f));
            (void)r;
        }
        for (double t : {2.0, 3.0, 100.0}) {
            evaluatePaintKeys(p, t);
            EXPECT_TRUE(bitsEqual(p.painted.value(ControlMap::Edge, 1), {0.3f, 0, 0})) << t;
            EXPECT_EQ(p.painted.value(ControlMap::Edge, 3), glm::vec3(0.0f)) << t;
            EXPECT_TRUE(bitsEqual(p.painted.value(ControlMap::Edge, 5), {0, 1.7f, -2})) << t;
        }
        // Between: t = 1.25 -> s = 0.25.
        auto r = evaluatePaintKeys(p, 1.25);
        float f = static_cast<float>(interpolationFactor(interp, 0.25));
        EXPECT_NEAR(p.painted.value(ControlMap::Edge, 1).x, 0.1f + (0.3f - 0.1f) * f, 1e-6f);
        EXPECT_NEAR(p.painted.value(ControlMap::Edge, 3).z, 4.0f * (1.0f - f), 1e-6f);
        EXPECT_NEAR(p.painted.value(ControlMap::Edge, 5).y, 1.7f * f, 1e-6f);
        EXPECT_TRUE(r[static_cast<size_t>(ControlMap::Edge)].changed); // from the values at t = 100
        if (interp == Interpolation::Step) {
            EXPECT_TRUE(bitsEqual(p.painted.value(ControlMap::Edge, 1), {0.1f, 0, 0})); // holds the first key
        }
        // Maps without keys are not touched (not even allocated).
        EXPECT_FALSE(p.painted.painted(ControlMap::Pigment));
        EXPECT_NEAR(paintKeyValue(keys, 5, 1.25).y, 1.7f * f, 1e-6f);
    }
}

TEST(Keyframes, EvaluationZeroesValuesPaintedOutsideTheKeysAndReportsTheRange) {
    Primitive p = makeGridPrimitive(10, 1.0f);
    auto& keys = p.keys.maps[0];
    insertPaintKey(keys, key(0.0, Interpolation::Linear, {20, 30}, {{1, 1, 1}, {2, 2, 2}}));
    evaluatePaintKeys(p, 0.0);
    p.painted.ensure(ControlMap::Pigment, 100)[70] = glm::vec3(5.0f); // painted but not keyed
    auto r = evaluatePaintKeys(p, 0.0)[0];
    ASSERT_TRUE(r.changed);
    EXPECT_EQ(r.first, 70u);
    EXPECT_EQ(r.last, 70u);
    EXPECT_EQ(p.painted.value(ControlMap::Pigment, 70), glm::vec3(0.0f));
    EXPECT_FALSE(evaluatePaintKeys(p, 0.0)[0].changed); // nothing differs now
}

TEST(Keyframes, MakeKeyStoresOnlyNonZeroVertices) {
    Primitive p = makeGridPrimitive(100, 1.0f); // 10k vertices
    auto& v = p.painted.ensure(ControlMap::Abstraction, p.vertexCount());
    v[17] = {0, 0, 0.5f};
    v[9000] = {-1, 0, 0};
    PaintKey k = makePaintKey(p, ControlMap::Abstraction, 1.5, Interpolation::Smooth);
    EXPECT_EQ(k.vertices, (std::vector<uint32_t>{17, 9000}));
    EXPECT_EQ(k.values.size(), 2u);
    EXPECT_TRUE(makePaintKey(p, ControlMap::Edge, 0.0, Interpolation::Step).vertices.empty());
    // Memory grows with keys x changed vertices, not with the vertex count.
    for (int i = 0; i < 50; ++i)
        insertPaintKey(p.keys.maps[3], makePaintKey(p, ControlMap::Abstraction, i, Interpolation::Linear));
    EXPECT_LT(p.keys.bytes(), 50u * 2u * 64u);
    // Replacing a key at the same time.
    insertPaintKey(p.keys.maps[3], makePaintKey(p, ControlMap::Edge, 3.0, Interpolation::Linear));
    EXPECT_EQ(p.keys.maps[3].size(), 50u);
    EXPECT_TRUE(p.keys.maps[3][3].vertices.empty());
}

TEST(Keyframes, ParamTracks) {
    std::vector<ParamTrack> tracks;
    setParamKey(tracks, "style", "x", ParamKey{0.0, 1.0, Interpolation::Linear});
    setParamKey(tracks, "style", "x", ParamKey{2.0, 3.0, Interpolation::Linear});
    setParamKey(tracks, "style", "c", ParamKey{0.0, glm::vec3(0.0f), Interpolation::Smooth});
    setParamKey(tracks, "style", "c", ParamKey{1.0, glm::vec3(1.0f), Interpolation::Smooth});
    setParamKey(tracks, "style", "b", ParamKey{0.0, false, Interpolation::Linear});
    setParamKey(tracks, "style", "b", ParamKey{1.0, true, Interpolation::Linear});
    ASSERT_EQ(tracks.size(), 3u);
    EXPECT_EQ(std::get<double>(*evaluateParamTrack(tracks[0], -1.0)), 1.0);
    EXPECT_EQ(std::get<double>(*evaluateParamTrack(tracks[0], 0.5)), 1.5);
    EXPECT_EQ(std::get<double>(*evaluateParamTrack(tracks[0], 2.0)), 3.0);
    EXPECT_EQ(std::get<double>(*evaluateParamTrack(tracks[0], 9.0)), 3.0);
    EXPECT_NEAR(std::get<glm::vec3>(*evaluateParamTrack(tracks[1], 0.25)).x, 0.15625f, 1e-6f);
    EXPECT_EQ(std::get<bool>(*evaluateParamTrack(tracks[2], 0.99)), false); // booleans step
    EXPECT_EQ(std::get<bool>(*evaluateParamTrack(tracks[2], 1.0)), true);
    EXPECT_TRUE(deleteParamKey(tracks, "style", "x", 2.0));
    EXPECT_TRUE(deleteParamKey(tracks, "style", "x", 0.0));
    EXPECT_EQ(findParamTrack(tracks, "style", "x"), nullptr); // empty track removed
    EXPECT_FALSE(deleteParamKey(tracks, "style", "x", 0.0));
}

TEST(Keyframes, EditorKeysPaintAndParamsUndoably) {
    Scene s;
    addNode(s, makeGridPrimitive(20, 0.1f), "grid");
    Editor e(s);
    e.selectByName("grid");
    const ControlChannel density{ControlMap::Pigment, 2};
    s.timeline.fps = 24.0;
    e.setFrame(0);
    ASSERT_FALSE(e.flood(density, 1.0f)); // 0.5 everywhere
    ASSERT_FALSE(e.setPaintKeys(std::nullopt, Interpolation::Linear));
    e.setFrame(24);
    ASSERT_FALSE(e.reset(density));
    ASSERT_FALSE(e.setPaintKeys(std::nullopt, Interpolation::Linear));
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_EQ(p.keys.maps[0].size(), 2u);
    EXPECT_TRUE(p.keys.maps[0][1].vertices.empty()); // the key at 1 s is all zero: nothing stored
    e.setFrame(12);
    EXPECT_FLOAT_EQ(p.painted.value(ControlMap::Pigment, 33).z, 0.25f);
    e.setFrame(0);
    EXPECT_FLOAT_EQ(p.painted.value(ControlMap::Pigment, 33).z, 0.5f);
    // A style parameter key.
    const StyleDecl* style = findStyle(s.stylization.style);
    const ParamDecl* d = nullptr;
    for (const auto& x : style->params.decls())
        if (x.type == ParamType::Float && x.hardMax > x.hardMin) d = &x;
    ASSERT_NE(d, nullptr);
    ASSERT_FALSE(e.setParamKey("style", d->name, d->hardMin, Interpolation::Linear));
    e.setFrame(24);
    ASSERT_FALSE(e.setParamKey("style", d->name, d->hardMax, Interpolation::Linear));
    e.changes().clear();
    e.setFrame(12);
    EXPECT_TRUE(e.changes().stylization);
    EXPECT_NEAR(std::get<double>(s.stylization.params.at(d->name)), (d->hardMin + d->hardMax) / 2, 1e-9);
    EXPECT_TRUE(e.setParamKey("nowhere", d->name, 1.0).has_value());
    // Undo the last param key, then deleting keys.
    e.undo();
    EXPECT_EQ(findParamTrack(s.paramTracks, "style", d->name)->keys.size(), 1u);
    e.setFrame(0);
    ASSERT_FALSE(e.deletePaintKeys(std::nullopt));
    EXPECT_EQ(p.keys.maps[0].size(), 1u);
    e.undo();
    EXPECT_EQ(p.keys.maps[0].size(), 2u);
}

// What the timeline and the parameter panel mark: the frames of one parameter's keys, of every parameter
// key, and the keyed parameters of a target, in frames at the scene's rate (keys set through the editor).
TEST(Keyframes, KeyFramesOfParametersForTheTimelineAndThePanel) {
    Scene s;
    s.timeline.fps = 24.0;
    s.materials.push_back({});
    Editor editor(s);
    editor.setFrame(6);
    ASSERT_FALSE(editor.setParamKey("style", "saturation", 0.5));
    editor.setFrame(1);
    ASSERT_FALSE(editor.setParamKey("style", "saturation", 1.0));
    ASSERT_FALSE(editor.setParamKey("material:0", "diffuseFactor", 0.3));
    editor.setFrame(12);
    ASSERT_FALSE(editor.setParamKey("style", "saturation", 0.2));
    editor.setFrame(20);
    ASSERT_FALSE(editor.setParamKey("material:0", "diffuseFactor", 0.8));

    EXPECT_EQ(paramKeyFrames(s, "style", "saturation"), (std::vector<int>{1, 6, 12}));
    EXPECT_EQ(paramKeyFrames(s, "material:0", "diffuseFactor"), (std::vector<int>{1, 20}));
    EXPECT_EQ(paramKeyFrames(s), (std::vector<int>{1, 6, 12, 20})); // frame 1 once: two keys on it
    EXPECT_EQ(paramKeyFrames(s, "style"), (std::vector<int>{1, 6, 12}));
    EXPECT_TRUE(paramKeyFrames(s, "style", "diffuseFactor").empty());

    const auto style = keyedParams(s, "style");
    ASSERT_EQ(style.size(), 1u);
    EXPECT_EQ(style.at("saturation"), (std::vector<int>{1, 6, 12}));
    const auto material = keyedParams(s, "material:0");
    ASSERT_EQ(material.size(), 1u);
    EXPECT_EQ(material.at("diffuseFactor"), (std::vector<int>{1, 20}));
    EXPECT_TRUE(keyedParams(s, "material:1").empty());

    // A deleted key leaves the marks; the last key of a parameter unmarks it.
    editor.setFrame(6);
    ASSERT_FALSE(editor.deleteParamKey("style", "saturation"));
    EXPECT_EQ(paramKeyFrames(s, "style", "saturation"), (std::vector<int>{1, 12}));
    editor.setFrame(1);
    ASSERT_FALSE(editor.deleteParamKey("material:0", "diffuseFactor"));
    editor.setFrame(20);
    ASSERT_FALSE(editor.deleteParamKey("material:0", "diffuseFactor"));
    EXPECT_TRUE(keyedParams(s, "material:0").empty());
    // Frames follow the rate: at 12 fps the key at 0.5 s (frame 12 at 24 fps) is on frame 6.
    s.timeline.fps = 12.0;
    EXPECT_EQ(paramKeyFrames(s), (std::vector<int>{1, 6}));
}
