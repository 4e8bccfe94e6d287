// Pointer events to brush strokes: a frame that holds the last motions and the release together still
// paints to the release point, exactly as the same path given stroke point by stroke point.
#include "edit/pointer_stroke.h"
#include "grid_mesh.h"

#include <gtest/gtest.h>

using namespace easel;
using namespace easel::testing;

namespace {

struct Fixture {
    Scene scene;
    Editor editor{scene};
    ViewCamera camera;
    Fixture() {
        addNode(scene, makeGridPrimitive(41, 0.05f), "grid");
        OrbitCamera orbit;
        orbit.yaw = 0.0f;
        orbit.pitch = 0.0f;
        orbit.distance = 5.0f;
        camera = orbit.view(400, 300, 1.0f);
        BrushSettings b = editor.brush;
        b.channel = ControlChannel{ControlMap::Pigment, 2};
        b.radius = 6.0f;
        b.unit = RadiusUnit::Pixels;
        b.falloff = Falloff::Constant;
        b.strength = 1.0f;
        b.value = 1.0f;
        EXPECT_FALSE(editor.setBrush(b));
    }
    const Primitive& grid() const { return scene.meshes[0].primitives[0]; }
    // Largest x of a painted vertex (the stroke runs along +x).
    float paintedMaxX() const {
        float best = -1e9f;
        if (!grid().painted.painted(ControlMap::Pigment)) return best;
        const auto& vals = grid().painted.values(ControlMap::Pigment);
        for (uint32_t v = 0; v < vals.size(); ++v)
            if (vals[v].z != 0.0f) best = std::max(best, vertexPos(grid(), v).x);
        return best;
    }
    std::vector<glm::vec3> values() const { return grid().painted.values(ControlMap::Pigment); }
};

using K = PointerEvent::Kind;

} // namespace

TEST(PointerStroke, LastMotionAndReleaseInOneFramePaintToTheReleasePoint) {
    Fixture f;
    PointerStroke ps;
    // Frame 1: the press. Frame 2 (slow): two motions and the release, at u = 0.6.
    EXPECT_TRUE(ps.feed(f.editor, f.camera, {{K::Press, {0.4f, 0.5f}}}, true));
    EXPECT_TRUE(ps.painting());
    EXPECT_TRUE(ps.feed(f.editor, f.camera,
                        {{K::Move, {0.45f, 0.5f}}, {K::Move, {0.55f, 0.5f}}, {K::Release, {0.6f, 0.5f}}},
                        true));
    EXPECT_FALSE(ps.painting());
    EXPECT_FALSE(f.editor.inStroke());
    ASSERT_TRUE(f.editor.history().canUndo());
    EXPECT_EQ(f.editor.history().undoLabel(), "Paint pigment.density");

    // The release point's world x: the stroke reaches it (within one brush radius).
    auto hit = f.editor.pick(f.camera.rayThrough({0.6f, 0.5f}));
    ASSERT_TRUE(hit);
    const float radiusWorld = f.editor.worldRadius(f.camera, hit->point);
    EXPECT_GT(f.paintedMaxX(), hit->point.x - 0.05f);
    EXPECT_LT(f.paintedMaxX(), hit->point.x + radiusWorld + 0.05f);

    // The same path through the stroke API gives the same values, bit for bit; and it is one undo step.
    Fixture g;
    g.editor.beginStroke();
    for (glm::vec2 p :
         {glm::vec2(0.4f, 0.5f), glm::vec2(0.45f, 0.5f), glm::vec2(0.55f, 0.5f), glm::vec2(0.6f, 0.5f)})
        g.editor.strokeTo(g.camera, p);
    g.editor.endStroke();
    EXPECT_EQ(f.values(), g.values());
    f.editor.undo();
    EXPECT_EQ(f.paintedMaxX(), -1e9f) << "undo restores the unpainted grid";
}

TEST(PointerStroke, PressOverAPanelStartsNothingAndStrayEventsAreIgnored) {
    Fixture f;
    PointerStroke ps;
    EXPECT_FALSE(ps.feed(f.editor, f.camera, {{K::Press, {0.5f, 0.5f}}, {K::Move, {0.6f, 0.5f}}}, false));
    EXPECT_FALSE(ps.feed(f.editor, f.camera, {{K::Move, {0.6f, 0.5f}}, {K::Release, {0.6f, 0.5f}}}, true));
    EXPECT_FALSE(f.editor.history().canUndo());
    EXPECT_FALSE(f.grid().painted.anyPainted());
}

TEST(PointerStroke, WholeClickInOneFrameIsOneStrokeAndCancelledStrokesAreForgotten) {
    Fixture f;
    PointerStroke ps;
    EXPECT_TRUE(ps.feed(f.editor, f.camera, {{K::Press, {0.5f, 0.5f}}, {K::Release, {0.5f, 0.5f}}}, true));
    EXPECT_TRUE(f.grid().painted.anyPainted());
    EXPECT_FALSE(ps.painting());
    // A stroke cancelled by the editor (Esc) is not continued by later motion.
    ps.feed(f.editor, f.camera, {{K::Press, {0.3f, 0.4f}}}, true);
    f.editor.cancelStroke();
    EXPECT_FALSE(ps.feed(f.editor, f.camera, {{K::Move, {0.35f, 0.4f}}}, true));
    EXPECT_FALSE(ps.painting());
}
