#include "edit/commands.h"
#include "edit/editor.h"
#include "edit/rename_command.h"
#include "grid_mesh.h"
#include "io/preset/preset_file.h"
#include "style/style.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace easel;
using namespace easel::testing;

namespace {
constexpr ControlChannel kDensity{ControlMap::Pigment, 2};

// Bit-exact snapshot of every painted map (including whether it is allocated).
struct PaintSnapshot {
    std::vector<std::vector<glm::vec3>> maps;
    std::vector<bool> allocated;
};
PaintSnapshot snapshot(const Scene& s) {
    PaintSnapshot p;
    for (const auto& m : s.meshes)
        for (const auto& pr : m.primitives)
            for (int c = 0; c < kControlMapCount; ++c) {
                p.maps.push_back(pr.painted.values(static_cast<ControlMap>(c)));
                p.allocated.push_back(pr.painted.painted(static_cast<ControlMap>(c)));
            }
    return p;
}
bool sameBits(const PaintSnapshot& a, const PaintSnapshot& b) {
    if (a.maps.size() != b.maps.size() || a.allocated != b.allocated) return false;
    for (size_t i = 0; i < a.maps.size(); ++i) {
        if (a.maps[i].size() != b.maps[i].size()) return false;
        if (!a.maps[i].empty() &&
            std::memcmp(a.maps[i].data(), b.maps[i].data(), a.maps[i].size() * sizeof(glm::vec3)) != 0)
            return false;
    }
    return true;
}

struct Fixture {
    Scene scene;
    Editor editor{scene};
    ViewCamera camera;
    Fixture() {
        addNode(scene, makeGridPrimitive(51, 0.04f), "grid");
        OrbitCamera orbit;
        orbit.yaw = 0.0f;
        orbit.pitch = 0.0f;
        orbit.distance = 4.0f;
        camera = orbit.view(400, 400, 1.5f);
        editor.brush.channel = kDensity;
        editor.brush.radius = 20.0f;
    }
    void stroke(std::vector<glm::vec2> pts) {
        editor.beginStroke();
        for (auto p : pts) editor.strokeTo(camera, p);
        editor.endStroke();
    }
};
} // namespace

TEST(History, StrokeIsOneStepAndUndoIsBitExact) {
    Fixture f;
    f.stroke({{0.45f, 0.5f}, {0.5f, 0.5f}});
    auto afterFirst = snapshot(f.scene);
    EXPECT_EQ(f.editor.history().undoCount(), 1u);
    // Second stroke overlaps the first; a third with a different mode.
    f.stroke({{0.4f, 0.45f}, {0.55f, 0.52f}, {0.6f, 0.6f}});
    f.editor.brush.mode = BrushMode::Smooth;
    f.editor.brush.strength = 1.0f;
    f.stroke({{0.5f, 0.5f}, {0.52f, 0.5f}});
    EXPECT_EQ(f.editor.history().undoCount(), 3u);
    auto afterAll = snapshot(f.scene);
    ASSERT_TRUE(f.editor.undo());
    ASSERT_TRUE(f.editor.undo());
    EXPECT_TRUE(sameBits(snapshot(f.scene), afterFirst));
    ASSERT_TRUE(f.editor.undo());
    EXPECT_FALSE(f.scene.meshes[0].primitives[0].painted.anyPainted()); // the map is freed again
    EXPECT_FALSE(f.editor.undo());
    ASSERT_TRUE(f.editor.redo());
    EXPECT_TRUE(sameBits(snapshot(f.scene), afterFirst));
    ASSERT_TRUE(f.editor.redo());
    ASSERT_TRUE(f.editor.redo());
    EXPECT_TRUE(sameBits(snapshot(f.scene), afterAll));
    EXPECT_FALSE(f.editor.redo());
}

TEST(History, StrokeMarksOnlyTheChangedRange) {
    Fixture f;
    f.editor.changes().clear();
    f.stroke({{0.5f, 0.5f}});
    ASSERT_EQ(f.editor.changes().painted.size(), 1u);
    const auto& r = f.editor.changes().painted[0];
    const auto& vals = f.scene.meshes[0].primitives[0].painted.values(ControlMap::Pigment);
    uint32_t lo = UINT32_MAX, hi = 0;
    for (uint32_t v = 0; v < vals.size(); ++v)
        if (vals[v].z != 0.0f) lo = std::min(lo, v), hi = std::max(hi, v);
    EXPECT_EQ(r.first, lo);
    EXPECT_EQ(r.last, hi);
    EXPECT_GT(lo, 0u);
    EXPECT_LT(hi, vals.size() - 1);
    uint64_t c = f.editor.changes().counter;
    f.editor.changes().clear();
    EXPECT_FALSE(f.editor.changes().any());
    f.editor.undo();
    EXPECT_TRUE(f.editor.changes().any());
    EXPECT_GT(f.editor.changes().counter, c);
}

TEST(History, CancelStrokeRestoresAndRecordsNothing) {
    Fixture f;
    auto before = snapshot(f.scene);
    f.editor.beginStroke();
    f.editor.strokeTo(f.camera, {0.5f, 0.5f});
    f.editor.strokeTo(f.camera, {0.6f, 0.5f});
    f.editor.cancelStroke();
    EXPECT_TRUE(sameBits(snapshot(f.scene), before));
    EXPECT_EQ(f.editor.history().size(), 0u);
}

TEST(History, FloodAndResetOnTheSelection) {
    Fixture f;
    EXPECT_TRUE(f.editor.flood(kDensity, 1.0f).has_value()); // no selection
    ASSERT_FALSE(f.editor.selectByName("grid"));
    f.stroke({{0.5f, 0.5f}});
    auto painted = snapshot(f.scene);
    ASSERT_FALSE(f.editor.flood(kDensity, 0.8f));
    const auto& vals = f.scene.meshes[0].primitives[0].painted.values(ControlMap::Pigment);
    EXPECT_FLOAT_EQ(vals[0].z, 0.8f * kFloodScale);
    ASSERT_FALSE(f.editor.reset(kDensity));
    for (const auto& v : vals) EXPECT_EQ(v.z, 0.0f);
    f.editor.undo();
    EXPECT_FLOAT_EQ(vals[0].z, 0.4f);
    f.editor.undo();
    EXPECT_TRUE(sameBits(snapshot(f.scene), painted));
}

TEST(History, CapDropsTheOldestStepsFirst) {
    Fixture f;
    f.editor.selectByName("grid");
    f.editor.flood(kDensity, 0.1f); // ~2601 vertices * (4 + 24) bytes
    size_t one = f.editor.history().bytes();
    ASSERT_GT(one, 2601u * 28u);
    f.editor.history().setCap(one * 3 + one / 2);
    for (int i = 0; i < 10; ++i) {
        f.editor.flood(kDensity, 0.1f);
        EXPECT_LE(f.editor.history().bytes(), f.editor.history().cap());
    }
    EXPECT_EQ(f.editor.history().undoCount(), 3u);
    // The three newest floods are undoable; the older ones stay applied.
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(f.editor.undo());
    EXPECT_FALSE(f.editor.undo());
    EXPECT_NEAR(f.scene.meshes[0].primitives[0].painted.values(ControlMap::Pigment)[7].z, 8 * 0.05f, 1e-5f);
    // A step larger than the cap is dropped too: the cap always holds.
    f.editor.history().setCap(100);
    EXPECT_EQ(f.editor.history().size(), 0u);
    f.editor.flood(kDensity, 0.1f);
    EXPECT_LE(f.editor.history().bytes(), 100u);
    EXPECT_FALSE(f.editor.history().canUndo());
}

TEST(History, ParamsStylePresetMaterialTransformProxy) {
    Fixture f;
    Scene& s = f.scene;
    s.materials.push_back(Material{});
    s.meshes[0].primitives[0].material = 0;
    const StyleDecl* wc = findStyle(s.stylization.style);
    ASSERT_NE(wc, nullptr);
    ASSERT_FALSE(wc->params.decls().empty());
    const ParamDecl* d = nullptr;
    for (const auto& x : wc->params.decls())
        if (x.type == ParamType::Float) d = &x;
    ASSERT_NE(d, nullptr);
    // Unknown parameter and wrong type are refused, nothing recorded.
    EXPECT_TRUE(f.editor.setParam("noSuchParam", 1.0).has_value());
    EXPECT_TRUE(f.editor.setParam(d->name, std::string("x")).has_value());
    EXPECT_EQ(f.editor.history().size(), 0u);
    std::string warning;
    ASSERT_FALSE(f.editor.setParam(d->name, d->hardMax + 1000.0, &warning));
    EXPECT_FALSE(warning.empty());
    EXPECT_EQ(std::get<double>(s.stylization.params.at(d->name)), d->hardMax);
    // Style switch and preset.
    EXPECT_TRUE(f.editor.setStyle("nope").has_value());
    Stylization beforePreset = s.stylization;
    StylePreset preset = stylePresetFromStylization(s.stylization, "p");
    preset.params[d->name] = d->hardMin;
    ASSERT_FALSE(f.editor.applyStylePreset(preset));
    EXPECT_EQ(std::get<double>(s.stylization.params.at(d->name)), d->hardMin);
    f.editor.undo();
    EXPECT_EQ(s.stylization.params, beforePreset.params);
    f.editor.undo();
    EXPECT_TRUE(s.stylization.params.empty());
    // Material attribute.
    EXPECT_TRUE(f.editor.setMaterialParam(0, "noSuchAttr", 1.0).has_value());
    Material before = s.materials[0];
    Material changed = before;
    changed.baseColorFactor = glm::vec4(0.2f, 0.3f, 0.4f, 1.0f);
    ASSERT_FALSE(f.editor.setMaterial(0, changed));
    EXPECT_EQ(s.materials[0].baseColorFactor, changed.baseColorFactor);
    f.editor.undo();
    EXPECT_TRUE(s.materials[0] == before);
    // Transform.
    Transform t;
    t.translation = {1, 2, 3};
    ASSERT_FALSE(f.editor.setTransform(0, t));
    EXPECT_EQ(s.nodes[0].transform.translation, glm::vec3(1, 2, 3));
    t.translation.x = std::nanf("");
    EXPECT_TRUE(f.editor.setTransform(0, t).has_value());
    f.editor.undo();
    EXPECT_EQ(s.nodes[0].transform.translation, glm::vec3(0.0f));
    // Proxy creation and removal.
    size_t nodes = s.nodes.size(), meshes = s.meshes.size(), mats = s.materials.size();
    int proxy = f.editor.addProxy("lens", makeGridPrimitive(3, 1.0f), Transform{});
    EXPECT_EQ(s.nodes.size(), nodes + 1);
    EXPECT_EQ(s.materials.back().kind, MaterialKind::Proxy);
    EXPECT_EQ(s.meshes[static_cast<size_t>(s.nodes[static_cast<size_t>(proxy)].mesh)].primitives[0].material,
              static_cast<int>(mats));
    f.editor.undo();
    EXPECT_EQ(s.nodes.size(), nodes);
    EXPECT_EQ(s.meshes.size(), meshes);
    EXPECT_EQ(s.materials.size(), mats);
    EXPECT_EQ(std::count(s.roots.begin(), s.roots.end(), proxy), 0);
    f.editor.redo();
    EXPECT_EQ(s.nodes.size(), nodes + 1);
    EXPECT_EQ(s.roots.back(), proxy);
}

TEST(History, NewEditDropsRedo) {
    Fixture f;
    f.stroke({{0.5f, 0.5f}});
    f.stroke({{0.4f, 0.5f}});
    f.editor.undo();
    EXPECT_TRUE(f.editor.history().canRedo());
    f.stroke({{0.6f, 0.5f}});
    EXPECT_FALSE(f.editor.history().canRedo());
    EXPECT_EQ(f.editor.history().size(), 2u);
}

// The state id names where the history is: undoing back to a step gives its id again (an editor that saved
// there is unmodified again), a new step after an undo gets a new id, and dropping old steps under the cap
// keeps the id of the state before the oldest step kept.
TEST(History, StateIdsComeBackWithUndoAndRedo) {
    Scene s;
    SceneChanges ch;
    History h;
    const uint64_t empty = h.stateId();
    h.record(std::make_unique<RenameNodeCommand>(0, "a", "b"));
    const uint64_t one = h.stateId();
    EXPECT_NE(one, empty);
    h.record(std::make_unique<RenameNodeCommand>(0, "b", "c"));
    const uint64_t two = h.stateId();
    h.undo(s, ch);
    EXPECT_EQ(h.stateId(), one);
    h.redo(s, ch);
    EXPECT_EQ(h.stateId(), two);
    h.undo(s, ch);
    h.undo(s, ch);
    EXPECT_EQ(h.stateId(), empty);
    h.record(std::make_unique<RenameNodeCommand>(0, "a", "d"));
    EXPECT_NE(h.stateId(), one) << "another edit is another state";
    EXPECT_NE(h.stateId(), two);
}
