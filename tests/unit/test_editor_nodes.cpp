// Node edits through the Editor: delete (with the subtree, renumbering), duplicate (own mesh copy at the
// same world placement), timeline range and rate, the handles on a multiple selection, view bookmarks and
// auto-key; each one undo step, undone exactly.
#include "edit/editor.h"
#include "edit/gizmo.h"
#include "grid_mesh.h"
#include "paint/hit.h"

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace easel;
using namespace easel::testing;

namespace {
Scene threeNodes() {
    Scene s;
    addNode(s, makeGridPrimitive(3, 1.0f), "a", {1, 0, 0});
    int b = addNode(s, makeGridPrimitive(3, 1.0f), "b", {0, 2, 0});
    int c = addNode(s, makeGridPrimitive(3, 1.0f), "c", {0, 0, 3});
    // c is a child of b (not a root)
    std::erase(s.roots, c);
    s.nodes[static_cast<size_t>(b)].children.push_back(c);
    return s;
}
} // namespace

TEST(EditorNodes, DeleteRemovesTheSubtreeRenumbersAndUndoesExactly) {
    Scene s = threeNodes();
    Editor ed(s);
    const std::vector<Node> before = s.nodes;
    const std::vector<int> roots = s.roots;
    ed.setSelection({1});
    ASSERT_FALSE(ed.deleteNodes(ed.selection()));
    ASSERT_EQ(s.nodes.size(), 1u); // b and its child c
    EXPECT_EQ(s.nodes[0].name, "a");
    EXPECT_EQ(s.roots, std::vector<int>{0});
    EXPECT_TRUE(ed.selection().empty());
    EXPECT_EQ(s.meshes.size(), 3u); // geometry stays for an exact undo
    EXPECT_EQ(ed.history().undoLabel(), "Delete 2 nodes");
    ASSERT_TRUE(ed.undo());
    ASSERT_EQ(s.nodes.size(), before.size());
    for (size_t i = 0; i < before.size(); ++i) {
        EXPECT_EQ(s.nodes[i].name, before[i].name);
        EXPECT_EQ(s.nodes[i].children, before[i].children);
    }
    EXPECT_EQ(s.roots, roots);

    // Deleting the first node renumbers the rest, children included.
    ASSERT_FALSE(ed.deleteNodes({0}));
    ASSERT_EQ(s.nodes.size(), 2u);
    EXPECT_EQ(s.nodes[0].name, "b");
    EXPECT_EQ(s.nodes[0].children, std::vector<int>{1});
    EXPECT_EQ(s.roots, std::vector<int>{0});
    EXPECT_TRUE(ed.deleteNodes({7}).has_value());
}

TEST(EditorNodes, DeleteRenumbersAnimationChannelsAndDropsThoseOfDeletedNodes) {
    Scene s = threeNodes();
    Animation anim;
    anim.samplers.push_back({{0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, AnimationInterpolation::Linear});
    anim.channels.push_back({0, 0, AnimationPath::Translation}); // a
    anim.channels.push_back({0, 2, AnimationPath::Scale});       // c
    s.animations.push_back(anim);
    Editor ed(s);
    ASSERT_FALSE(ed.deleteNodes({0})); // a goes: c becomes node 1
    ASSERT_EQ(s.animations[0].channels.size(), 1u);
    EXPECT_EQ(s.animations[0].channels[0].node, 1);
    EXPECT_EQ(s.nodes[1].name, "c");
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(s.animations[0], anim);
    EXPECT_TRUE(ed.deleteNodes({}).has_value());
}

TEST(EditorNodes, DeleteRenumbersSkinJointsAndMarksDeletedOnes) {
    Scene s = threeNodes();
    Skin skin;
    skin.joints = {0, 2}; // a and c
    skin.inverseBindMatrices.assign(2, glm::mat4(1.0f));
    skin.skeleton = 2;
    s.skins.push_back(skin);
    Editor ed(s);
    ASSERT_FALSE(ed.deleteNodes({0})); // a goes: c becomes node 1
    EXPECT_EQ(s.skins[0].joints, (std::vector<int>{-1, 1}));
    EXPECT_EQ(s.skins[0].skeleton, 1);
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(s.skins[0], skin);
}

TEST(EditorNodes, DuplicateCopiesTheMeshAtTheWorldPlacementAndUndoClearsTheSelection) {
    Scene s = threeNodes();
    Editor ed(s);
    // Paint the child's mesh so that the copy is seen to carry its own painted values.
    s.meshes[2].primitives[0].painted.ensure(ControlMap::Pigment, 9)[0] = glm::vec3(0, 0, 0.5f);
    const glm::mat4 world = s.worldMatrices()[2];
    ASSERT_FALSE(ed.duplicateNodes({2}));
    ASSERT_EQ(s.nodes.size(), 4u);
    const Node& copy = s.nodes[3];
    EXPECT_EQ(copy.name, "c copy");
    EXPECT_EQ(ed.selection(), std::vector<int>{3});
    EXPECT_NE(copy.mesh, s.nodes[2].mesh); // its own mesh
    EXPECT_EQ(s.meshes[static_cast<size_t>(copy.mesh)].primitives[0].painted.value(ControlMap::Pigment, 0).z,
              0.5f);
    const glm::mat4 copyWorld = s.worldMatrices()[3];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(copyWorld[i][j], world[i][j], 1e-5f);
    // As translation, rotation and scale (the fields and handles edit those), not a matrix.
    EXPECT_FALSE(copy.transform.useMatrix);
    // Painting the copy leaves the original alone.
    s.meshes[static_cast<size_t>(copy.mesh)].primitives[0].painted.ensure(ControlMap::Pigment, 9)[0] =
        glm::vec3(0, 0, -1);
    EXPECT_EQ(s.meshes[2].primitives[0].painted.value(ControlMap::Pigment, 0).z, 0.5f);
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(s.nodes.size(), 3u);
    EXPECT_TRUE(ed.selection().empty()) << "the selection must not name a node that is gone";
}

TEST(EditorNodes, TimelineRangeAndFpsAreOneValidatedUndoStep) {
    Scene s;
    Editor ed(s);
    s.timeline.time = 2.0;
    ASSERT_FALSE(ed.setTimeline(10, 50, 30.0));
    EXPECT_EQ(s.timeline.firstFrame, 10);
    EXPECT_EQ(s.timeline.lastFrame, 50);
    EXPECT_EQ(s.timeline.fps, 30.0);
    EXPECT_EQ(s.timeline.time, 2.0);
    EXPECT_EQ(ed.history().undoLabel(), "Timeline range");
    EXPECT_TRUE(ed.setTimeline(5, 4, 24.0).has_value());
    EXPECT_TRUE(ed.setTimeline(1, 4, 0.0).has_value());
    EXPECT_TRUE(ed.setTimeline(1, 4, std::nan("")).has_value());
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(s.timeline.firstFrame, 1);
    EXPECT_EQ(s.timeline.lastFrame, 120);
    EXPECT_EQ(s.timeline.fps, 24.0);
    EXPECT_FALSE(ed.history().canUndo());
}

// A duplicate is a root at the original's world placement: translation, rotation and scale when they give
// that placement back, the matrix itself when the hierarchy above shears it.
TEST(EditorNodes, ADuplicateIsTrsUnlessTheHierarchyShearsIt) {
    Scene s = threeNodes();
    Node& b = s.nodes[1];
    b.transform.rotation = glm::angleAxis(0.7f, glm::normalize(glm::vec3(1, 2, 0.5f)));
    b.transform.scale = glm::vec3(2.0f);
    Editor ed(s);
    ASSERT_FALSE(ed.duplicateNodes({2}));
    EXPECT_FALSE(s.nodes.back().transform.useMatrix);
    EXPECT_NEAR(s.nodes.back().transform.scale.x, 2.0f, 1e-5f);
    // A non-uniform scale above a rotated child shears it: only a matrix holds that.
    s.nodes[1].transform.rotation = glm::quat(1, 0, 0, 0);
    s.nodes[1].transform.scale = glm::vec3(1.0f, 3.0f, 1.0f);
    s.nodes[2].transform.rotation = glm::angleAxis(0.6f, glm::vec3(0, 0, 1));
    ASSERT_FALSE(ed.duplicateNodes({2}));
    EXPECT_TRUE(s.nodes.back().transform.useMatrix);
    const auto world = s.worldMatrices();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_FLOAT_EQ(world.back()[i][j], world[2][i][j]);
}

// Undoing a delete selects the deleted nodes again (as Maya and Blender do); redoing it leaves nothing
// selected, never a node that took the deleted one's index.
TEST(EditorNodes, UndoingADeleteReselectsItsNodes) {
    Scene s = threeNodes();
    s.nodes.push_back(s.nodes[0]);
    s.nodes.back().name = "d";
    s.roots.push_back(3);
    Editor ed(s);
    ed.setSelection({0});
    ASSERT_FALSE(ed.deleteNodes(ed.selection()));
    EXPECT_TRUE(ed.selection().empty());
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(ed.selection(), std::vector<int>{0});
    EXPECT_EQ(s.nodes[0].name, "a");
    ASSERT_TRUE(ed.redo());
    EXPECT_TRUE(ed.selection().empty()) << "index 0 is now another node";
    EXPECT_EQ(s.nodes[0].name, "b");
}

// Handles on a multiple selection: the pivot is the mean of the selected roots' origins (a child of a
// selected node moves with it, not twice); a move displaces each by the same world vector, a rotation turns
// each about the pivot, a uniform scale scales each and its distance from the pivot; one undo step.
TEST(EditorNodes, HandlesTransformTheSelectionAboutItsPivotAsOneStep) {
    Scene s = threeNodes(); // a (1,0,0); b (0,2,0) with child c
    Editor ed(s);
    TransformGizmo g;
    g.mode = GizmoMode::Move;
    ed.setSelection({0, 1, 2});
    EXPECT_EQ(g.targetNodes(ed), (std::vector<int>{0, 1})) << "c is under the selected b";
    OrbitCamera orbit;
    orbit.distance = 12.0f;
    const ViewCamera cam = orbit.view(800, 600, 5.0f);
    auto geo = g.geometry(s, g.targetNodes(ed), cam);
    ASSERT_TRUE(geo);
    EXPECT_NEAR(geo->origin.x, 0.5f, 1e-6f);
    EXPECT_NEAR(geo->origin.y, 1.0f, 1e-6f);
    const glm::vec2 o(*cam.project(geo->origin));
    const glm::vec2 tip(*cam.project(geo->origin + geo->length * geo->axes[0]));
    const glm::vec2 from = o + 0.8f * (tip - o), to = from + (tip - o);
    ASSERT_EQ(g.hit(s, g.targetNodes(ed), cam, from), GizmoHandle::X);
    ASSERT_TRUE(
        g.feed(ed, cam, {{PointerEvent::Kind::Press, from}, {PointerEvent::Kind::Release, to}}, true));
    const float dx = s.nodes[0].transform.translation.x - 1.0f;
    EXPECT_GT(dx, 0.1f);
    EXPECT_NEAR(s.nodes[1].transform.translation.x, dx, 1e-5f) << "the same world vector";
    EXPECT_EQ(s.nodes[2].transform.translation, glm::vec3(0, 0, 3)) << "the child moves with its parent only";
    EXPECT_EQ(ed.history().undoLabel(), "Move 2 objects");
    ed.undo();
    EXPECT_EQ(s.nodes[0].transform.translation, glm::vec3(1, 0, 0));
    EXPECT_EQ(s.nodes[1].transform.translation, glm::vec3(0, 2, 0));

    // Rotate about Y by the drag's angle: each origin turns about the pivot, each orientation turns too.
    g.mode = GizmoMode::Rotate;
    ed.setSelection({0, 1});
    const std::vector<int> nodes = g.targetNodes(ed);
    auto ring = g.geometry(s, nodes, cam);
    ASSERT_TRUE(ring);
    const glm::vec2 c(*cam.project(ring->origin));
    const auto turned =
        g.dragged(s, nodes, cam, GizmoHandle::Y, c + glm::vec2(0.1f, 0.0f), c + glm::vec2(0.0f, -0.1f));
    ASSERT_EQ(turned.size(), 2u);
    const glm::quat q = turned[0].rotation;
    EXPECT_GT(std::abs(glm::angle(q)), 0.1f);
    EXPECT_NEAR(glm::dot(q, turned[1].rotation), 1.0f, 1e-5f) << "both turn by the same rotation";
    const glm::vec3 pivot = ring->origin;
    for (int i = 0; i < 2; ++i) {
        const glm::vec3 was = s.nodes[static_cast<size_t>(i)].transform.translation;
        const glm::vec3 expect = pivot + q * (was - pivot);
        EXPECT_NEAR(glm::distance(turned[static_cast<size_t>(i)].translation, expect), 0.0f, 1e-4f) << i;
    }

    // Uniform scale x2 about the pivot.
    g.mode = GizmoMode::Scale;
    auto box = g.geometry(s, nodes, cam);
    ASSERT_TRUE(box);
    const glm::vec2 m(*cam.project(box->origin));
    const float px = TransformGizmo::kHandlePixels / 800.0f; // +1 handle length: factor 2
    const auto scaled = g.dragged(s, nodes, cam, GizmoHandle::Centre, m, m + glm::vec2(px, 0.0f));
    for (int i = 0; i < 2; ++i) {
        const glm::vec3 was = s.nodes[static_cast<size_t>(i)].transform.translation;
        EXPECT_NEAR(glm::distance(scaled[static_cast<size_t>(i)].translation,
                                  box->origin + 2.0f * (was - box->origin)),
                    0.0f, 1e-4f);
        EXPECT_NEAR(scaled[static_cast<size_t>(i)].scale.x, 2.0f, 1e-4f) << "and its own scale";
    }
}

// View bookmarks are scene data: replaced as one undo step, a nameless one refused.
TEST(EditorNodes, ViewBookmarksAreOneUndoStep) {
    Scene s = threeNodes();
    Editor ed(s);
    OrbitCamera view;
    view.yaw = 1.25f;
    ASSERT_FALSE(ed.setViewBookmarks({{"Front", view}}, "Add bookmark Front"));
    ASSERT_EQ(s.viewBookmarks.size(), 1u);
    EXPECT_EQ(s.viewBookmarks[0].camera.yaw, 1.25f);
    EXPECT_TRUE(ed.setViewBookmarks({{"", view}}, "Add bookmark"));
    EXPECT_EQ(s.viewBookmarks.size(), 1u);
    ed.undo();
    EXPECT_TRUE(s.viewBookmarks.empty());
}

// Auto-key: paint on a map that has keys is keyed at the current time in the same step; a map without keys
// is not animated and gets none. Off, the keyed map's change is listed as unkeyed until the time changes.
TEST(EditorNodes, AutoKeyKeysPaintOnKeyedMapsInTheSameStep) {
    Scene s = threeNodes();
    Editor ed(s);
    ed.setSelection({0});
    const ControlChannel density = *parseControlChannel("pigment.density");
    const ControlChannel edge = *parseControlChannel("edge.intensity");
    ASSERT_FALSE(ed.flood(density, 0.5f));
    ed.setTime(0.0);
    ASSERT_FALSE(ed.setPaintKeys(density.map));
    ed.setTime(1.0);
    const size_t steps = ed.history().undoCount();
    ASSERT_FALSE(ed.setVertexValues(0, density, {4}, {0.9f}));
    EXPECT_EQ(ed.history().undoCount(), steps + 1) << "the paint and its key are one step";
    EXPECT_EQ(ed.history().undoLabel(), "Paint pigment.density (auto-key)");
    const auto& keys = s.meshes[0].primitives[0].keys.maps[static_cast<size_t>(ControlMap::Pigment)];
    ASSERT_EQ(keys.size(), 2u);
    ed.setTime(0.0);
    ed.setTime(1.0);
    EXPECT_FLOAT_EQ(s.meshes[0].primitives[0].painted.value(ControlMap::Pigment, 4)[density.component], 0.9f)
        << "the keyed stroke survives a time change";
    ASSERT_FALSE(ed.setVertexValues(0, edge, {4}, {0.7f}));
    EXPECT_EQ(ed.history().undoLabel(), "Paint edge.intensity") << "edge has no keys: no key made";
    ed.undo();
    ed.undo();
    EXPECT_EQ(keys.size(), 1u) << "undo removes the auto-key with the paint";

    ed.autoKey = false;
    ASSERT_FALSE(ed.setVertexValues(0, density, {4}, {0.3f}));
    EXPECT_EQ(ed.unkeyedPaint().size(), 1u);
    EXPECT_EQ(keys.size(), 1u);
    ed.setTime(2.0);
    EXPECT_TRUE(ed.unkeyedPaint().empty());
    EXPECT_EQ(ed.takeLostUnkeyed(), 1u) << "the editor says what the frame change replaced";
    EXPECT_EQ(ed.takeLostUnkeyed(), 0u);
    ed.redo(); // nothing to redo: the unkeyed stroke stays the last step
    ed.undo(); // the unkeyed stroke taken back: the map again differs from its keys
    EXPECT_EQ(ed.unkeyedPaint().size(), 1u) << "undo and redo of unkeyed paint are reported too";
    ed.setTime(3.0);
    ed.redo();
    EXPECT_EQ(ed.unkeyedPaint().size(), 1u);
}

// The marquee selects the nodes any of whose vertices falls inside the box, hidden ones excepted; NaN
// corners select nothing.
TEST(EditorNodes, TheMarqueeSelectsWhatTheBoxTouches) {
    Scene s = threeNodes(); // a: x 0..2, y -1..1; b: y 1..3; c under b, nearer the camera
    OrbitCamera orbit;
    orbit.yaw = 0.0f, orbit.pitch = 0.0f, orbit.distance = 12.0f;
    const ViewCamera cam = orbit.view(800, 600, 5.0f);
    EXPECT_EQ(nodesInRect(s, cam, {0.0f, 0.0f}, {1.0f, 1.0f}), (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(nodesInRect(s, cam, {1.0f, 1.0f}, {0.0f, 0.55f}), (std::vector<int>{0}))
        << "corners in any order";
    s.nodes[0].visible = false;
    EXPECT_TRUE(nodesInRect(s, cam, {0.0f, 0.55f}, {1.0f, 1.0f}).empty());
    EXPECT_TRUE(nodesInRect(s, cam, {NAN, 0.0f}, {1.0f, 1.0f}).empty());
}
