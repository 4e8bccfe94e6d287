// GL-free: the CPU simplex noise (the shader's twin) and the lens proxy's placement.
#include "scene/primitives.h"
#include "scene/simplex.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace easel;

TEST(Simplex, BoundedVaryingAndZeroAtLatticePoints) {
    float lo = 1e9f, hi = -1e9f;
    for (int i = 0; i < 4000; ++i) {
        glm::vec3 p(std::sin(i * 12.9898f) * 50.0f, std::cos(i * 78.233f) * 50.0f, i * 0.0137f);
        float a = simplex2(glm::vec2(p)), b = simplex3(p);
        lo = std::min({lo, a, b});
        hi = std::max({hi, a, b});
    }
    EXPECT_GT(hi, 0.5f);
    EXPECT_LT(lo, -0.5f);
    EXPECT_LT(hi, 1.2f);
    EXPECT_GT(lo, -1.2f);
    EXPECT_NEAR(simplex2(glm::vec2(3.0f, -7.0f)), 0.0f, 1e-6f); // the gradient term vanishes at corners
    EXPECT_NEAR(simplex3(glm::vec3(2.0f, 5.0f, -1.0f)), 0.0f, 1e-6f);
    // Continuous: a tiny step changes the value a little.
    EXPECT_NEAR(simplex3(glm::vec3(0.31f, 0.77f, 0.12f)), simplex3(glm::vec3(0.3101f, 0.77f, 0.12f)), 1e-3f);
}

TEST(Simplex, NoiseFxValue) {
    NoiseFx n;
    EXPECT_EQ(noiseFxValue(n, glm::vec2(0.3f), glm::vec3(1), glm::vec3(2)), 0.0f); // disabled
    EXPECT_EQ(n.space, NoiseSpace::Object);                                        // the seamless default
    n.enabled = true;
    n.space = NoiseSpace::UV;
    n.scale = 3.0f;
    n.intensity = 0.5f;
    n.shift = 0.25f;
    EXPECT_FLOAT_EQ(noiseFxValue(n, glm::vec2(0.3f, 0.6f), glm::vec3(0), glm::vec3(0)),
                    simplex2(glm::vec2(0.9f, 1.8f)) * 0.5f + 0.25f);
    n.space = NoiseSpace::World;
    EXPECT_FLOAT_EQ(noiseFxValue(n, glm::vec2(0), glm::vec3(0), glm::vec3(4, 8, 1)),
                    simplex3(glm::vec3(3, 6, 0.75f)) * 0.5f + 0.25f);
}

TEST(LensProxy, FacesTheCameraAndCoversTheView) {
    Scene s = makeDemoScene();
    OrbitCamera orbit;
    ViewCamera cam = orbit.view(160, 90, 5.0f);
    int node = addLensProxy(s, cam);
    const Primitive& p = s.meshes[static_cast<size_t>(s.nodes[static_cast<size_t>(node)].mesh)].primitives[0];
    EXPECT_EQ(s.materials[static_cast<size_t>(p.material)].kind, MaterialKind::Proxy);
    glm::mat4 world = s.worldMatrices()[static_cast<size_t>(node)];
    // Every corner of the plane projects outside the viewport, on each side: the plane covers the view.
    float minX = 1e9f, maxX = -1e9f, minY = 1e9f, maxY = -1e9f;
    for (auto vh : p.mesh.vertices()) {
        auto q = p.mesh.point(vh);
        auto proj = cam.project(glm::vec3(world * glm::vec4(q[0], q[1], q[2], 1.0f)));
        ASSERT_TRUE(proj.has_value());
        EXPECT_GT(proj->z, cam.znear); // beyond the near plane
        minX = std::min(minX, proj->x), maxX = std::max(maxX, proj->x);
        minY = std::min(minY, proj->y), maxY = std::max(maxY, proj->y);
    }
    EXPECT_LT(minX, 0.0f);
    EXPECT_GT(maxX, 1.0f);
    EXPECT_LT(minY, 0.0f);
    EXPECT_GT(maxY, 1.0f);
    // Its normal points back at the camera.
    glm::vec3 n = glm::normalize(glm::vec3(world * glm::vec4(0, 1, 0, 0)));
    EXPECT_GT(glm::dot(n, -cam.forward()), 0.999f);
    EXPECT_TRUE(makeProxyPrimitive("sphere").has_value());
    EXPECT_FALSE(makeProxyPrimitive("teapot").has_value());
}
