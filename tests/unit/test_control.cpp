#include "scene/control.h"
#include "scene/painted.h"

#include <gtest/gtest.h>

using namespace easel;

TEST(Control, ChannelNamesRoundTrip) {
    for (int i = 0; i < kControlChannelCount; ++i) {
        ControlChannel c = ControlChannel::fromIndex(i);
        auto parsed = parseControlChannel(controlChannelName(c));
        ASSERT_TRUE(parsed.has_value());
        EXPECT_EQ(parsed->index(), i);
    }
    EXPECT_EQ(controlChannelName({ControlMap::Pigment, 2}), "pigment.density");
    EXPECT_EQ(controlChannelName({ControlMap::Abstraction, 2}), "abstraction.blending");
    EXPECT_FALSE(parseControlChannel("pigment.nope").has_value());
}

TEST(PaintedChannels, UnpaintedCostsNothing) {
    PaintedChannels p;
    EXPECT_FALSE(p.anyPainted());
    EXPECT_EQ(p.bytes(), 0u);
    EXPECT_EQ(p.value(ControlMap::Edge, 5), glm::vec3(0.0f));
    p.ensure(ControlMap::Edge, 10)[3] = glm::vec3(1, 2, 3);
    EXPECT_TRUE(p.painted(ControlMap::Edge));
    EXPECT_FALSE(p.painted(ControlMap::Pigment));
    EXPECT_EQ(p.value(ControlMap::Edge, 3), glm::vec3(1, 2, 3));
    EXPECT_EQ(p.bytes(), 10 * sizeof(glm::vec3));
    p.clear(ControlMap::Edge);
    EXPECT_EQ(p.bytes(), 0u);
}

#include "scene/primitives.h"

// Every generated primitive is closed or flat with outward winding: a face's geometric normal agrees with
// its vertex normals (back-face culling must not hide the outside).
TEST(Primitives, WindingFacesOutward) {
    std::vector<std::pair<const char*, Primitive>> prims;
    prims.emplace_back("sphere", makeSphere(1.0f, 16, 8));
    prims.emplace_back("box", makeBox(glm::vec3(1.0f, 2.0f, 3.0f)));
    prims.emplace_back("plane", makePlane(2.0f, 2.0f, 3));
    prims.emplace_back("torus", makeTorus(1.0f, 0.3f, 16, 8));
    prims.emplace_back("cylinder", makeCylinder(0.5f, 2.0f, 16));
    for (const auto& entry : prims) {
        const char* name = entry.first;
        const Primitive& p = entry.second; // a named reference: clang 14 lambdas cannot capture a binding
        int wrong = 0;
        for (const auto& t : p.triangles) {
            auto pt = [&](uint32_t i) {
                auto q = p.mesh.point(TriMesh::VertexHandle(static_cast<int>(i)));
                return glm::vec3(q[0], q[1], q[2]);
            };
            glm::vec3 n = glm::cross(pt(t[1]) - pt(t[0]), pt(t[2]) - pt(t[0]));
            auto vn = p.mesh.normal(TriMesh::VertexHandle(static_cast<int>(t[0])));
            if (glm::dot(n, glm::vec3(vn[0], vn[1], vn[2])) <= 0.0f) ++wrong;
        }
        EXPECT_EQ(wrong, 0) << name;
        EXPECT_EQ(p.triangles.size(), p.sourceTriangles.size()) << name;
    }
}

// A triangle that names a vertex twice (or three times) is kept with its own vertices, beside a normal
// one and a non-manifold fourth face on the same edge; nothing asserts inside OpenMesh.
TEST(Primitives, RepeatedIndicesAndNonManifoldFacesAreKept) {
    const std::vector<glm::vec3> pos = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    const std::vector<std::array<uint32_t, 3>> tris = {{0, 1, 2}, {3, 3, 3}, {0, 0, 1},
                                                       {0, 1, 3}, {0, 1, 4}, {1, 0, 2}};
    Primitive p = makePrimitive(pos, {}, {}, tris);
    ASSERT_EQ(p.triangles.size(), tris.size());
    EXPECT_EQ(p.sourceTriangles, tris);
    EXPECT_EQ(p.mesh.n_faces(), tris.size());
    EXPECT_GT(p.mesh.n_vertices(), pos.size()); // the refused faces got copies
    for (size_t i = 0; i < p.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(p.sourceVertex[p.triangles[i][static_cast<size_t>(k)]],
                      tris[i][static_cast<size_t>(k)]);
}
