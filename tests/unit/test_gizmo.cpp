// Move / rotate / scale handles (issue 14): picking on screen, what a drag does in world space (also under
// a rotated, scaled parent), one undo step per drag, Esc, and the extremes (NaN cursor, an axis pointing at
// the camera, a node 1e7 from the origin).
#include "edit/gizmo.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace easel;

namespace {

Scene sceneWithNode(glm::vec3 at) {
    Scene s;
    Node n;
    n.name = "Node";
    n.transform.translation = at;
    s.nodes.push_back(n);
    s.roots.push_back(0);
    return s;
}

ViewCamera cameraAt(glm::vec3 target, float distance = 10.0f) {
    OrbitCamera orbit;
    orbit.target = target;
    orbit.distance = distance;
    return orbit.view(800, 600, 5.0f);
}

glm::vec2 uvOf(const ViewCamera& cam, glm::vec3 p) {
    auto q = cam.project(p);
    EXPECT_TRUE(q.has_value());
    return q ? glm::vec2(q->x, q->y) : glm::vec2(-1.0f);
}

glm::vec3 worldPosition(const Scene& s, int node) {
    return glm::vec3(s.worldMatrices()[static_cast<size_t>(node)][3]);
}

bool finite(const Transform& t) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(t.translation[i]) || !std::isfinite(t.scale[i])) return false;
    return std::isfinite(t.rotation.w) && std::isfinite(t.rotation.x) && std::isfinite(t.rotation.y) &&
           std::isfinite(t.rotation.z);
}

} // namespace

TEST(Gizmo, NothingToHandleInSelectModeOrWithoutASelection) {
    Scene s = sceneWithNode({0, 0, 0});
    Editor ed(s);
    TransformGizmo g;
    g.mode = GizmoMode::Move;
    EXPECT_EQ(g.targetNode(ed), -1); // nothing selected
    ed.setSelection({0});
    EXPECT_EQ(g.targetNode(ed), 0);
    g.mode = GizmoMode::Select;
    EXPECT_EQ(g.targetNode(ed), -1);
    ViewCamera cam = cameraAt({0, 0, 0});
    EXPECT_EQ(g.hit(s, 0, cam, uvOf(cam, glm::vec3(0.0f))), GizmoHandle::None);
    EXPECT_FALSE(g.feed(ed, cam, {{PointerEvent::Kind::Press, uvOf(cam, glm::vec3(0.0f))}}, true));
}

TEST(Gizmo, HandlesArePickedOnScreenAndHaveAFixedPixelLength) {
    Scene s = sceneWithNode({1, 2, 3});
    TransformGizmo g;
    g.mode = GizmoMode::Move;
    for (float distance : {2.0f, 10.0f, 200.0f}) {
        ViewCamera cam = cameraAt({1, 2, 3}, distance);
        auto geo = g.geometry(s, 0, cam);
        ASSERT_TRUE(geo);
        glm::vec2 o = uvOf(cam, geo->origin);
        float longest = 0.0f;
        for (int i = 0; i < 3; ++i) {
            glm::vec2 tip = uvOf(cam, geo->origin + geo->length * geo->axes[i]);
            glm::vec2 px = (tip - o) * glm::vec2(800, 600);
            EXPECT_LE(glm::length(px), TransformGizmo::kHandlePixels + 1.0f) << distance;
            longest = std::max(longest, glm::length(px));
            // The default orbit view (yaw 0.6, pitch -0.35) sees no axis end-on: every handle is long enough
            // on screen that 0.8 along it lies outside the centre square, so each one must be picked there.
            EXPECT_GT(glm::length(px), 30.0f) << "axis " << i << " at distance " << distance;
            glm::vec2 along = o + 0.8f * (tip - o);
            EXPECT_EQ(g.hit(s, 0, cam, along), static_cast<GizmoHandle>(static_cast<int>(GizmoHandle::X) + i))
                << "axis " << i << " at distance " << distance;
        }
        // kHandlePixels is the length of a handle seen side-on; the one nearest side-on (Y, 20 degrees
        // from the view plane) keeps nearly all of it (88.4 px of 90 at every distance; X 81.8, Z 63.0).
        EXPECT_GE(longest, 0.9f * TransformGizmo::kHandlePixels) << distance;
        EXPECT_EQ(g.hit(s, 0, cam, o), GizmoHandle::Centre);
        EXPECT_EQ(g.hit(s, 0, cam, o + glm::vec2(0.3f, 0.3f)), GizmoHandle::None);
    }
}

TEST(Gizmo, MoveAlongAnAxisFollowsTheCursorOnThatAxisOnly) {
    Scene s = sceneWithNode({1, 2, 3});
    TransformGizmo g;
    g.mode = GizmoMode::Move;
    ViewCamera cam = cameraAt({1, 2, 3});
    auto geo = g.geometry(s, 0, cam);
    ASSERT_TRUE(geo);
    glm::vec2 o = uvOf(cam, geo->origin), tip = uvOf(cam, geo->origin + geo->length * geo->axes[0]);
    // Drag the X handle by one handle length along its own screen direction.
    glm::vec2 from = o + 0.8f * (tip - o), to = from + (tip - o);
    Transform t = g.dragged(s, 0, cam, GizmoHandle::X, from, to);
    // The point grabbed on the handle stays under the cursor (perspective makes the world distance differ
    // from one handle length).
    glm::vec2 grabbed = uvOf(cam, t.translation + 0.8f * geo->length * geo->axes[0]);
    EXPECT_NEAR(grabbed.x, to.x, 2.5e-3f); // 2 px: 0.8 along on screen is not 0.8 in depth
    EXPECT_NEAR(grabbed.y, to.y, 2.5e-3f);
    EXPECT_GT(t.translation.x - 1.0f, 0.5f * geo->length);
    EXPECT_NEAR(t.translation.y, 2.0f, 1e-4f);
    EXPECT_NEAR(t.translation.z, 3.0f, 1e-4f);
    // The centre moves in the view plane: the node stays under the cursor.
    glm::vec2 to2 = o + glm::vec2(0.1f, -0.05f);
    Transform c = g.dragged(s, 0, cam, GizmoHandle::Centre, o, to2);
    s.nodes[0].transform = c;
    glm::vec2 now = uvOf(cam, worldPosition(s, 0));
    EXPECT_NEAR(now.x, to2.x, 1e-3f);
    EXPECT_NEAR(now.y, to2.y, 1e-3f);
}

TEST(Gizmo, MoveUnderARotatedScaledParentMovesAlongWorldX) {
    Scene s = sceneWithNode({0, 0, 0});
    Node child;
    child.name = "Child";
    child.transform.translation = {1, 0, 0};
    s.nodes.push_back(child);
    s.nodes[0].children.push_back(1);
    s.nodes[0].transform.rotation = glm::angleAxis(0.7f, glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f)));
    s.nodes[0].transform.scale = {2.0f, 0.5f, 3.0f};
    glm::vec3 before = worldPosition(s, 1);
    TransformGizmo g;
    g.mode = GizmoMode::Move;
    ViewCamera cam = cameraAt(before);
    auto geo = g.geometry(s, 1, cam);
    ASSERT_TRUE(geo);
    glm::vec2 o = uvOf(cam, geo->origin), tip = uvOf(cam, geo->origin + geo->length * geo->axes[0]);
    s.nodes[1].transform = g.dragged(s, 1, cam, GizmoHandle::X, o + 0.8f * (tip - o), o + 1.8f * (tip - o));
    glm::vec3 delta = worldPosition(s, 1) - before;
    glm::vec2 grabbed = uvOf(cam, worldPosition(s, 1) + 0.8f * geo->length * geo->axes[0]);
    glm::vec2 to = o + 1.8f * (tip - o);
    EXPECT_NEAR(grabbed.x, to.x, 2.5e-3f); // 2 px: 0.8 along on screen is not 0.8 in depth
    EXPECT_NEAR(grabbed.y, to.y, 2.5e-3f);
    EXPECT_GT(delta.x, 0.5f * geo->length);
    EXPECT_NEAR(delta.y, 0.0f, 1e-3f);
    EXPECT_NEAR(delta.z, 0.0f, 1e-3f);
}

TEST(Gizmo, RotateFollowsTheCursorAngleAboutTheAxis) {
    Scene s = sceneWithNode({0, 0, 0});
    TransformGizmo g;
    g.mode = GizmoMode::Rotate;
    ViewCamera cam = cameraAt({0, 0, 0});
    auto geo = g.geometry(s, 0, cam);
    ASSERT_TRUE(geo);
    // A point on the Y ring (and on no other) picks Y.
    glm::vec2 o = uvOf(cam, glm::vec3(0.0f));
    glm::vec2 onRing = uvOf(cam, geo->length * glm::normalize(glm::vec3(1, 0, 1)));
    EXPECT_EQ(g.hit(s, 0, cam, onRing), GizmoHandle::Y);
    // A quarter turn of the cursor around the centre on screen is a quarter turn about Y.
    glm::vec2 a = (onRing - o) * glm::vec2(800, 600);
    glm::vec2 b(-a.y, a.x); // 90 degrees on screen
    Transform t = g.dragged(s, 0, cam, GizmoHandle::Y, onRing, o + b / glm::vec2(800, 600));
    float angle = glm::angle(t.rotation);
    glm::vec3 axis = glm::axis(t.rotation);
    EXPECT_NEAR(angle, 1.5707963f, 1e-3f);
    EXPECT_NEAR(std::abs(axis.y), 1.0f, 1e-3f);
}

TEST(Gizmo, ScaleAlongTheNodesOwnAxisAndUniformlyFromTheCentre) {
    Scene s = sceneWithNode({0, 0, 0});
    s.nodes[0].transform.rotation = glm::angleAxis(0.5f, glm::vec3(0, 1, 0));
    TransformGizmo g;
    g.mode = GizmoMode::Scale;
    ViewCamera cam = cameraAt({0, 0, 0});
    auto geo = g.geometry(s, 0, cam);
    ASSERT_TRUE(geo);
    // The scale handles follow the node: X is the node's rotated X.
    glm::vec3 localX = glm::angleAxis(0.5f, glm::vec3(0, 1, 0)) * glm::vec3(1, 0, 0);
    EXPECT_NEAR(glm::dot(geo->axes[0], localX), 1.0f, 1e-5f);
    glm::vec2 o = uvOf(cam, glm::vec3(0.0f)), tip = uvOf(cam, geo->length * geo->axes[0]);
    Transform t = g.dragged(s, 0, cam, GizmoHandle::X, tip, o + 2.0f * (tip - o));
    EXPECT_NEAR(t.scale.x, 2.0f, 0.15f);
    EXPECT_FLOAT_EQ(t.scale.y, 1.0f);
    EXPECT_FLOAT_EQ(t.scale.z, 1.0f);
    // Dragging through the centre and beyond never gives zero or negative scale.
    Transform z = g.dragged(s, 0, cam, GizmoHandle::X, tip, o - 3.0f * (tip - o));
    EXPECT_GT(z.scale.x, 0.0f);
    // The centre: right grows, left shrinks, uniformly.
    Transform u = g.dragged(s, 0, cam, GizmoHandle::Centre, o, o + glm::vec2(45.0f / 800.0f, 0.0f));
    EXPECT_NEAR(u.scale.x, 1.5f, 1e-3f);
    EXPECT_NEAR(u.scale.y, 1.5f, 1e-3f);
    Transform d = g.dragged(s, 0, cam, GizmoHandle::Centre, o, o - glm::vec2(2.0f, 0.0f));
    EXPECT_GT(d.scale.x, 0.0f);
}

TEST(Gizmo, ADragPreviewsLiveAndIsOneUndoStep) {
    Scene s = sceneWithNode({1, 2, 3});
    Editor ed(s);
    ed.setSelection({0});
    TransformGizmo g;
    g.mode = GizmoMode::Move;
    ViewCamera cam = cameraAt({1, 2, 3});
    auto geo = g.geometry(s, 0, cam);
    ASSERT_TRUE(geo);
    glm::vec2 o = uvOf(cam, geo->origin), tip = uvOf(cam, geo->origin + geo->length * geo->axes[0]);
    glm::vec2 from = o + 0.8f * (tip - o), dir = tip - o;
    const float expectedX = g.dragged(s, 0, cam, GizmoHandle::X, from, from + dir).translation.x;
    const size_t steps = ed.history().size();
    // A press on the handle is the gizmo's (the app then does not select), motion previews with no step.
    EXPECT_TRUE(g.feed(
        ed, cam, {{PointerEvent::Kind::Press, from}, {PointerEvent::Kind::Move, from + 0.5f * dir}}, true));
    EXPECT_TRUE(g.dragging());
    EXPECT_GT(s.nodes[0].transform.translation.x, 1.0f + 0.3f * geo->length);
    EXPECT_EQ(ed.history().size(), steps);
    // The last motion and the release arrive in one frame (a slow frame): the drag ends at the release.
    g.feed(ed, cam,
           {{PointerEvent::Kind::Move, from + 0.7f * dir}, {PointerEvent::Kind::Release, from + dir}}, true);
    EXPECT_FALSE(g.dragging());
    EXPECT_EQ(ed.history().size(), steps + 1);
    const float moved = s.nodes[0].transform.translation.x;
    EXPECT_FLOAT_EQ(moved, expectedX); // measured from the press, as one motion there would be
    EXPECT_GT(moved - 1.0f, 0.5f * geo->length);
    ed.undo();
    EXPECT_FLOAT_EQ(s.nodes[0].transform.translation.x, 1.0f);
    ed.redo();
    EXPECT_FLOAT_EQ(s.nodes[0].transform.translation.x, moved);
    // A click on a handle without motion records nothing.
    ed.undo();
    g.feed(ed, cam, {{PointerEvent::Kind::Press, from}, {PointerEvent::Kind::Release, from}}, true);
    EXPECT_EQ(ed.history().size(), steps + 1); // only the redo step from before
    EXPECT_FLOAT_EQ(s.nodes[0].transform.translation.x, 1.0f);
    // Esc during a drag restores the transform; a press the viewport does not own starts nothing.
    g.feed(ed, cam, {{PointerEvent::Kind::Press, from}, {PointerEvent::Kind::Move, from + dir}}, true);
    g.cancel(ed);
    EXPECT_FALSE(g.dragging());
    EXPECT_FLOAT_EQ(s.nodes[0].transform.translation.x, 1.0f);
    EXPECT_FALSE(g.feed(ed, cam, {{PointerEvent::Kind::Press, from}}, false));
}

TEST(Gizmo, ExtremesStayFinite) {
    const float nan = std::nanf("");
    for (glm::vec3 at : {glm::vec3(0.0f), glm::vec3(1e7f, -1e7f, 1e7f), glm::vec3(1e-7f)}) {
        Scene s = sceneWithNode(at);
        ViewCamera cam = cameraAt(at, at.x > 1.0f ? 1e3f : 10.0f);
        TransformGizmo g;
        for (GizmoMode m : {GizmoMode::Move, GizmoMode::Rotate, GizmoMode::Scale}) {
            g.mode = m;
            auto geo = g.geometry(s, 0, cam);
            ASSERT_TRUE(geo);
            glm::vec2 o = uvOf(cam, geo->origin);
            for (GizmoHandle h : {GizmoHandle::X, GizmoHandle::Y, GizmoHandle::Z, GizmoHandle::Centre}) {
                for (glm::vec2 to :
                     {glm::vec2(nan, 0.5f), glm::vec2(1e30f, -1e30f), o, glm::vec2(-5.0f, 7.0f)}) {
                    Transform t = g.dragged(s, 0, cam, h, o + glm::vec2(0.05f, 0.02f), to);
                    EXPECT_TRUE(finite(t)) << gizmoModeName(m) << " handle " << static_cast<int>(h);
                    EXPECT_GT(std::min({t.scale.x, t.scale.y, t.scale.z}), 0.0f);
                }
            }
        }
    }
    // An axis pointing straight at the camera: the drag is clamped, never flung to infinity.
    Scene s = sceneWithNode({0, 0, 0});
    ViewCamera cam;
    cam.width = 800, cam.height = 600;
    cam.view = glm::lookAt(glm::vec3(0, 0, 10), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    cam.projection = glm::perspective(0.8f, 800.0f / 600.0f, 0.1f, 100.0f);
    TransformGizmo g;
    g.mode = GizmoMode::Move;
    Transform t = g.dragged(s, 0, cam, GizmoHandle::Z, {0.5f, 0.5f}, {0.9f, 0.1f});
    EXPECT_TRUE(finite(t));
    EXPECT_LT(glm::length(t.translation), 1e5f);
}
