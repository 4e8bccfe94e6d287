#include "grid_mesh.h"
#include "paint/dab.h"
#include "paint/hit.h"
#include "scene/camera_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace easel;
using namespace easel::testing;

namespace {
constexpr ControlChannel kDensity{ControlMap::Pigment, 2};

DabView viewFromFront(float z = 10.0f) {
    return DabView{{0.0f, 0.0f, z}, {0.0f, 0.0f, -1.0f}, false};
}

std::vector<PaintTarget> targetsOf(const Scene& s, int node) {
    std::vector<PaintTarget> t;
    int mesh = s.nodes[static_cast<size_t>(node)].mesh;
    for (size_t p = 0; p < s.meshes[static_cast<size_t>(mesh)].primitives.size(); ++p)
        t.push_back({node, mesh, static_cast<int>(p)});
    return t;
}

const Primitive& prim0(const Scene& s, int mesh = 0) {
    return s.meshes[static_cast<size_t>(mesh)].primitives[0];
}

bool allFinite(const Primitive& p) {
    for (int m = 0; m < kControlMapCount; ++m)
        for (const auto& v : p.painted.values(static_cast<ControlMap>(m)))
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
    return true;
}
} // namespace

TEST(Falloff, DocumentedFormulas) {
    EXPECT_EQ(falloffWeight(Falloff::Constant, 0.0f), 1.0f);
    EXPECT_EQ(falloffWeight(Falloff::Constant, 1.0f), 1.0f);
    EXPECT_EQ(falloffWeight(Falloff::Linear, 0.25f), 0.75f);
    EXPECT_FLOAT_EQ(falloffWeight(Falloff::Smooth, 0.5f), 0.5f);
    EXPECT_FLOAT_EQ(falloffWeight(Falloff::Smooth, 0.25f), 1.0f - (3.0f * 0.0625f - 2.0f * 0.015625f));
    EXPECT_EQ(falloffWeight(Falloff::Smooth, 0.0f), 1.0f);
    EXPECT_EQ(falloffWeight(Falloff::Smooth, 1.0f), 0.0f);
    EXPECT_EQ(falloffWeight(Falloff::Linear, 1.5f), 0.0f);
    EXPECT_EQ(falloffWeight(Falloff::Constant, std::nanf("")), 0.0f);
}

class GridDab : public ::testing::TestWithParam<Falloff> {};

TEST_P(GridDab, ChangesExactlyTheVerticesInReachWithTheFalloffWeights) {
    Scene s;
    int node = addNode(s, makeGridPrimitive(41, 0.05f), "grid");
    SceneIndex index;
    BrushSettings b;
    b.channel = kDensity;
    b.falloff = GetParam();
    b.strength = 0.2f;
    b.value = 1.0f;
    const glm::vec3 centre(0.112f, -0.07f, 0.0f);
    const float radius = 0.3f;
    DabResult r = applyDab(s, index, b, targetsOf(s, node), centre, radius, viewFromFront(), nullptr);
    const Primitive& p = prim0(s);
    ASSERT_TRUE(p.painted.painted(ControlMap::Pigment));
    EXPECT_FALSE(p.painted.painted(ControlMap::Edge));
    size_t expectedChanged = 0;
    uint32_t lo = UINT32_MAX, hi = 0;
    for (uint32_t v = 0; v < p.vertexCount(); ++v) {
        glm::vec3 pos = vertexPos(p, v);
        float d = glm::length(pos - centre);
        glm::vec3 got = p.painted.value(ControlMap::Pigment, v);
        EXPECT_EQ(got.x, 0.0f);
        EXPECT_EQ(got.y, 0.0f);
        float w = d <= radius ? falloffWeight(GetParam(), d / radius) : 0.0f;
        EXPECT_NEAR(got.z, 0.2f * w, 1e-6f) << "vertex " << v << " at distance " << d;
        if (d > radius) {
            EXPECT_EQ(got.z, 0.0f) << "vertex out of reach was painted";
        }
        if (got.z != 0.0f) {
            ++expectedChanged;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    EXPECT_GT(expectedChanged, 50u);
    EXPECT_EQ(r.written, expectedChanged);
    ASSERT_EQ(r.changed.size(), 1u);
    EXPECT_EQ(r.changed[0].first, lo);
    EXPECT_EQ(r.changed[0].last, hi);
}
INSTANTIATE_TEST_SUITE_P(AllFalloffs, GridDab,
                         ::testing::Values(Falloff::Smooth, Falloff::Linear, Falloff::Constant));

TEST(Brush, ModesAddSubtractSetEraseAccumulateUnclamped) {
    Scene s;
    int node = addNode(s, makeGridPrimitive(11, 0.1f), "grid");
    SceneIndex index;
    BrushSettings b;
    b.channel = kDensity;
    b.falloff = Falloff::Constant;
    b.strength = 0.2f;
    auto t = targetsOf(s, node);
    const uint32_t centreV = 5 * 11 + 5;
    for (int i = 0; i < 10; ++i) applyDab(s, index, b, t, {0, 0, 0}, 0.05f, viewFromFront(), nullptr);
    float v = prim0(s).painted.value(ControlMap::Pigment, centreV).z;
    EXPECT_NEAR(v, 2.0f, 1e-5f); // 10 dabs of 0.2, beyond 1: unclamped
    b.mode = BrushMode::Subtract;
    applyDab(s, index, b, t, {0, 0, 0}, 0.05f, viewFromFront(), nullptr);
    EXPECT_NEAR(prim0(s).painted.value(ControlMap::Pigment, centreV).z, 1.8f, 1e-5f);
    b.mode = BrushMode::Set;
    b.value = -0.5f;
    b.strength = 1.0f;
    applyDab(s, index, b, t, {0, 0, 0}, 0.05f, viewFromFront(), nullptr);
    EXPECT_EQ(prim0(s).painted.value(ControlMap::Pigment, centreV).z, -0.5f);
    b.mode = BrushMode::Erase;
    applyDab(s, index, b, t, {0, 0, 0}, 0.05f, viewFromFront(), nullptr);
    EXPECT_EQ(prim0(s).painted.value(ControlMap::Pigment, centreV).z, 0.0f);
    // Only the centre vertex was in reach (radius 0.05 < spacing 0.1).
    for (uint32_t v2 = 0; v2 < prim0(s).vertexCount(); ++v2)
        if (v2 != centreV) {
            EXPECT_EQ(prim0(s).painted.value(ControlMap::Pigment, v2).z, 0.0f);
        }
}

TEST(Brush, SmoothAveragesWithOneRingNeighbours) {
    Scene s;
    int node = addNode(s, makeGridPrimitive(11, 0.1f), "grid");
    SceneIndex index;
    const uint32_t c = 5 * 11 + 5;
    s.meshes[0].primitives[0].painted.ensure(ControlMap::Pigment, 121)[c].z = 6.0f;
    BrushSettings b;
    b.channel = kDensity;
    b.mode = BrushMode::Smooth;
    b.falloff = Falloff::Constant;
    b.strength = 1.0f;
    applyDab(s, index, b, targetsOf(s, node), {0, 0, 0}, 0.15f, viewFromFront(), nullptr);
    const Primitive& p = prim0(s);
    // The spike becomes the mean of its neighbours (all 0), each neighbour the mean of its own ring (which
    // contains the spike once).
    EXPECT_EQ(p.painted.value(ControlMap::Pigment, c).z, 0.0f);
    for (auto nb : p.mesh.vv_range(TriMesh::VertexHandle(static_cast<int>(c)))) {
        int valence = 0;
        for (auto nn : p.mesh.vv_range(nb)) (void)nn, ++valence;
        EXPECT_NEAR(p.painted.value(ControlMap::Pigment, static_cast<size_t>(nb.idx())).z, 6.0f / valence,
                    1e-6f);
    }
}

TEST(Brush, MirrorXPaintsTheMirroredVertices) {
    Scene s;
    int node = addNode(s, makeGridPrimitive(21, 0.1f), "grid", {3.0f, 0.0f, 0.0f});
    SceneIndex index;
    BrushSettings b;
    b.channel = kDensity;
    b.mirror[0] = true;
    // Node-local (0.52, 0.13) is world (3.52, 0.13): the mirror copy is at local (-0.52, 0.13).
    applyDab(s, index, b, targetsOf(s, node), {3.52f, 0.13f, 0.0f}, 0.25f, {{3.0f, 0, 10}, {0, 0, -1}, false},
             nullptr);
    const Primitive& p = prim0(s);
    int paintedLeft = 0, paintedRight = 0;
    for (int j = 0; j < 21; ++j)
        for (int i = 0; i < 21; ++i) {
            uint32_t v = static_cast<uint32_t>(j * 21 + i), m = static_cast<uint32_t>(j * 21 + (20 - i));
            float a = p.painted.value(ControlMap::Pigment, v).z,
                  bm = p.painted.value(ControlMap::Pigment, m).z;
            EXPECT_NEAR(a, bm, 1e-6f) << i << "," << j;
            if (a != 0.0f) (i < 10 ? paintedLeft : paintedRight)++;
        }
    EXPECT_GT(paintedLeft, 5);
    EXPECT_EQ(paintedLeft, paintedRight);
    // Without mirror only the right side changes.
    Scene s2;
    addNode(s2, makeGridPrimitive(21, 0.1f), "grid", {3.0f, 0.0f, 0.0f});
    SceneIndex index2;
    b.mirror[0] = false;
    applyDab(s2, index2, b, targetsOf(s2, 0), {3.52f, 0.13f, 0.0f}, 0.25f, {{3.0f, 0, 10}, {0, 0, -1}, false},
             nullptr);
    for (int j = 0; j < 21; ++j)
        for (int i = 0; i < 10; ++i)
            EXPECT_EQ(prim0(s2).painted.value(ControlMap::Pigment, static_cast<size_t>(j * 21 + i)).z, 0.0f);
}

TEST(Brush, MirrorOnThePlanePaintsOncePerVertex) {
    Scene s;
    int node = addNode(s, makeGridPrimitive(21, 0.1f), "grid");
    SceneIndex index;
    BrushSettings b;
    b.channel = kDensity;
    b.falloff = Falloff::Constant;
    b.mirror[0] = b.mirror[1] = true;
    applyDab(s, index, b, targetsOf(s, node), {0, 0, 0}, 0.15f, viewFromFront(), nullptr);
    EXPECT_FLOAT_EQ(prim0(s).painted.value(ControlMap::Pigment, 10 * 21 + 10).z, 0.2f);
}

TEST(Brush, FrontFacesOnlyLeavesTheBackUntouched) {
    // A thin slab: front sheet at z = +0.05 facing +Z, back sheet at z = -0.05 facing -Z.
    for (bool frontOnly : {true, false}) {
        Scene s;
        int front = addNode(s, makeGridPrimitive(21, 0.1f, 0.05f, false), "front");
        int back = addNode(s, makeGridPrimitive(21, 0.1f, -0.05f, true), "back");
        // A third sheet behind, facing the viewer but hidden by the slab.
        int hidden = addNode(s, makeGridPrimitive(21, 0.1f, -0.2f, false), "hidden");
        SceneIndex index;
        BrushSettings b;
        b.channel = kDensity;
        b.frontFacesOnly = frontOnly;
        std::vector<PaintTarget> t;
        for (int n : {front, back, hidden})
            for (auto x : targetsOf(s, n)) t.push_back(x);
        applyDab(s, index, b, t, {0.0f, 0.0f, 0.05f}, 0.5f, viewFromFront(), nullptr);
        EXPECT_TRUE(prim0(s, 0).painted.painted(ControlMap::Pigment));
        EXPECT_EQ(prim0(s, 1).painted.painted(ControlMap::Pigment), !frontOnly);
        EXPECT_EQ(prim0(s, 2).painted.painted(ControlMap::Pigment), !frontOnly);
    }
}

TEST(Brush, ExtremesNeverCrashOrWriteNaN) {
    Scene s;
    int node = addNode(s, makeGridPrimitive(11, 0.1f), "grid");
    SceneIndex index;
    BrushSettings b;
    b.channel = kDensity;
    auto t = targetsOf(s, node);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    // Radius 0, negative, NaN, inf: nothing, and the map stays unallocated.
    for (float r : {0.0f, -1.0f, nan, inf})
        EXPECT_EQ(applyDab(s, index, b, t, {0, 0, 0}, r, viewFromFront(), nullptr).written, 0u);
    EXPECT_EQ(applyDab(s, index, b, t, {nan, 0, 0}, 0.3f, viewFromFront(), nullptr).written, 0u);
    EXPECT_EQ(applyDab(s, index, b, t, {0, 0, 0}, 0.3f, {{nan, 0, 1}, {0, 0, -1}, false}, nullptr).written,
              0u);
    b.strength = 0.0f;
    EXPECT_EQ(applyDab(s, index, b, t, {0, 0, 0}, 0.3f, viewFromFront(), nullptr).written, 0u);
    b.strength = 0.2f;
    b.value = nan;
    EXPECT_EQ(applyDab(s, index, b, t, {0, 0, 0}, 0.3f, viewFromFront(), nullptr).written, 0u);
    EXPECT_FALSE(prim0(s).painted.anyPainted());
    // Radius far larger than the scene paints everything.
    b.value = 1.0f;
    b.falloff = Falloff::Constant;
    EXPECT_EQ(applyDab(s, index, b, t, {0, 0, 0}, 1e9f, viewFromFront(), nullptr).written, 121u);
    // Strength 100 with huge values, many times: clamped to the documented limit, never inf.
    b.strength = 100.0f;
    b.value = 1e30f;
    for (int i = 0; i < 100; ++i) applyDab(s, index, b, t, {0, 0, 0}, 1.0f, viewFromFront(), nullptr);
    EXPECT_EQ(prim0(s).painted.value(ControlMap::Pigment, 60).z, kPaintValueLimit);
    b.strength = 1e9f; // clamped to kMaxStrength
    b.mode = BrushMode::Subtract;
    b.value = 2.0f;
    for (auto m : {BrushMode::Subtract, BrushMode::Set, BrushMode::Smooth, BrushMode::Erase}) {
        b.mode = m;
        applyDab(s, index, b, t, {0, 0, 0}, 1.0f, viewFromFront(), nullptr);
        EXPECT_TRUE(allFinite(prim0(s)));
    }
    EXPECT_TRUE(allFinite(prim0(s)));
}

TEST(Brush, DegenerateAndNonFiniteGeometry) {
    Scene s;
    Primitive p;
    const float nan = std::nanf("");
    // Separate corners per triangle, so that OpenMesh keeps every face.
    const glm::vec3 tris[4][3] = {{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}},   // collinear: zero area
                                  {{0, 1, 0}, {0, 1, 0}, {1, 2, 0}},   // two coincident corners
                                  {{1, 0, 0}, {1, 1, 0}, {nan, 0, 0}}, // a NaN corner
                                  {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}};  // one good triangle
    for (const auto& tri : tris) {
        TriMesh::VertexHandle vh[3];
        for (int k = 0; k < 3; ++k) vh[k] = p.mesh.add_vertex({tri[k].x, tri[k].y, tri[k].z});
        p.mesh.add_face(vh[0], vh[1], vh[2]);
    }
    p.mesh.update_normals();
    p.rebuildTriangleList();
    ASSERT_EQ(p.triangleCount(), 4u);
    int node = addNode(s, std::move(p), "degenerate");
    SceneIndex index;
    auto hit = hitTest(s, index, Ray{{0.7f, 0.3f, 5.0f}, {0, 0, -1}});
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->triangle, 3u);
    EXPECT_FALSE(hitTest(s, index, Ray{{1.5f, 0.0f, 5.0f}, {0, 0, -1}}).has_value());
    BrushSettings br;
    br.channel = kDensity;
    for (auto m : {BrushMode::Add, BrushMode::Smooth, BrushMode::Set}) {
        br.mode = m;
        applyDab(s, index, br, targetsOf(s, node), {0.5f, 0.5f, 0.0f}, 10.0f, viewFromFront(), nullptr);
    }
    EXPECT_TRUE(allFinite(prim0(s)));
    EXPECT_EQ(prim0(s).painted.value(ControlMap::Pigment, 8).z, 0.0f);  // the NaN vertex is never in reach
    EXPECT_NE(prim0(s).painted.value(ControlMap::Pigment, 11).z, 0.0f); // a good vertex is painted
}

TEST(HitTest, NearestVisibleHitHonouringTransforms) {
    Scene s;
    addNode(s, makeGridPrimitive(11, 0.1f), "far", {0, 0, -2});
    int near = addNode(s, makeGridPrimitive(11, 0.1f), "near", {0.2f, 0, 1});
    SceneIndex index;
    auto h = hitTest(s, index, Ray{{0.25f, 0.1f, 5.0f}, {0, 0, -1}});
    ASSERT_TRUE(h.has_value());
    EXPECT_EQ(h->node, near);
    EXPECT_NEAR(h->distance, 4.0f, 1e-5f);
    EXPECT_NEAR(h->point.x, 0.25f, 1e-5f);
    EXPECT_NEAR(h->point.y, 0.1f, 1e-5f);
    EXPECT_NEAR(h->point.z, 1.0f, 1e-5f);
    EXPECT_NEAR(h->normal.z, 1.0f, 1e-5f);
    // Outside the near grid (x > 0.7) only the far one is hit.
    auto h2 = hitTest(s, index, Ray{{-0.45f, 0.0f, 5.0f}, {0, 0, -2}});
    ASSERT_TRUE(h2.has_value());
    EXPECT_EQ(h2->node, 0);
    EXPECT_NEAR(h2->distance, 7.0f, 1e-5f);
    s.nodes[static_cast<size_t>(near)].visible = false;
    auto h3 = hitTest(s, index, Ray{{0.25f, 0.1f, 5.0f}, {0, 0, -1}});
    ASSERT_TRUE(h3.has_value());
    EXPECT_EQ(h3->node, 0);
    // Scaled and rotated node.
    s.nodes[0].transform.scale = glm::vec3(3.0f);
    auto h4 = hitTest(s, index, Ray{{1.4f, 1.4f, 5.0f}, {0, 0, -1}});
    ASSERT_TRUE(h4.has_value());
    EXPECT_NEAR(h4->distance, 7.0f, 1e-4f);
    EXPECT_FALSE(hitTest(s, index, Ray{{1.6f, 0.0f, 5.0f}, {0, 0, -1}}).has_value());
    EXPECT_FALSE(hitTest(s, index, Ray{{0, 0, 5}, {0, 0, 1}}).has_value()); // pointing away
    EXPECT_FALSE(hitTest(s, index, Ray{{0, 0, 5}, {std::nanf(""), 0, 1}}).has_value());
}

TEST(HitTest, BvhMatchesBruteForceOnAWavySurface) {
    Scene s;
    Primitive p = makeGridPrimitive(60, 0.05f);
    for (auto v : p.mesh.vertices()) {
        auto q = p.mesh.point(v);
        q[2] = 0.3f * std::sin(q[0] * 4.0f) * std::cos(q[1] * 3.0f);
        p.mesh.set_point(v, q);
    }
    addNode(s, std::move(p), "wave");
    SceneIndex index;
    const Primitive& pr = prim0(s);
    for (int k = 0; k < 200; ++k) {
        glm::vec3 o(std::sin(k * 1.3f) * 1.4f, std::cos(k * 0.7f) * 1.4f, 3.0f);
        glm::vec3 d =
            glm::normalize(glm::vec3(std::sin(k * 0.31f) * 0.3f, std::cos(k * 0.17f) * 0.3f, -1.0f));
        float best = std::numeric_limits<float>::max();
        for (const auto& t : pr.triangles) {
            glm::vec3 a = vertexPos(pr, t[0]), e1 = vertexPos(pr, t[1]) - a, e2 = vertexPos(pr, t[2]) - a;
            glm::vec3 q = glm::cross(d, e2);
            float det = glm::dot(e1, q);
            if (std::abs(det) < 1e-12f) continue;
            glm::vec3 sv = o - a;
            float u = glm::dot(sv, q) / det;
            glm::vec3 r = glm::cross(sv, e1);
            float v = glm::dot(d, r) / det;
            float tt = glm::dot(e2, r) / det;
            if (u >= 0 && v >= 0 && u + v <= 1 && tt > 0) best = std::min(best, tt);
        }
        auto h = hitTest(s, index, Ray{o, d});
        if (best == std::numeric_limits<float>::max()) {
            EXPECT_FALSE(h.has_value()) << k;
        } else {
            ASSERT_TRUE(h.has_value()) << k;
            EXPECT_NEAR(h->distance, best, 1e-4f) << k;
        }
    }
}

TEST(HitTest, RayThroughTheViewCameraHitsUnderTheCursor) {
    Scene s;
    addNode(s, makeGridPrimitive(11, 0.2f), "grid");
    SceneIndex index;
    OrbitCamera orbit;
    orbit.yaw = 0.0f;
    orbit.pitch = 0.0f;
    orbit.distance = 5.0f;
    ViewCamera cam = orbit.view(400, 300, 1.0f);
    auto h = hitTest(s, index, cam.rayThrough({0.5f, 0.5f}));
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(glm::length(h->point), 0.0f, 1e-4f);
    auto p = cam.project(glm::vec3(0.5f, 0.3f, 0.0f));
    ASSERT_TRUE(p.has_value());
    auto h2 = hitTest(s, index, cam.rayThrough(glm::vec2(*p)));
    ASSERT_TRUE(h2.has_value());
    EXPECT_NEAR(h2->point.x, 0.5f, 1e-4f);
    EXPECT_NEAR(h2->point.y, 0.3f, 1e-4f);
}
