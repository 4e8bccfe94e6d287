// Proxies on the GPU: they never change colour, diffuse, specular, velocity or depth (nor cast shadows);
// the lens proxy changes the control maps over the whole view; feathering and the cookie mask.
#include "gpu_fixture.h"
#include "material_helpers.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "style/material_decl.h"

#include <cmath>

using namespace easel;
using namespace easel::testing;

namespace {

const char* kCtrlTargets[4] = {"pigmentCtrl", "substrateCtrl", "edgeCtrl", "abstractionCtrl"};

class Proxies : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        shaders = std::make_unique<gpu::ShaderLibrary>(shaderRoot());
        renderer = std::make_unique<render::Renderer>(*shaders);
        renderer->setTargetSharing(false); // the tests read the scene pass's targets after the frame
    }
    std::map<std::string, Image> render(const Scene& scene, const ViewCamera& cam) {
        renderer->render(scene, cam, {cam.width, cam.height}, 1.0f);
        EXPECT_TRUE(shaders->diagnostics().empty()) << shaders->diagnostics().front().log;
        std::map<std::string, Image> out;
        for (const char* t : {"colour", "diffuse", "specular", "velocity", "depth", "pigmentCtrl",
                              "substrateCtrl", "edgeCtrl", "abstractionCtrl"})
            out[t] = renderer->readTarget(t);
        return out;
    }
    std::unique_ptr<gpu::ShaderLibrary> shaders;
    std::unique_ptr<render::Renderer> renderer;
};

int differingPixels(const Image& a, const Image& b, float eps = 0.0f) {
    int n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 4; ++c)
                if (std::abs(a.at(x, y, c) - b.at(x, y, c)) > eps) {
                    ++n;
                    break;
                }
    return n;
}

} // namespace

TEST_F(Proxies, NeverChangeColourDiffuseSpecularVelocityOrDepth) {
    Scene scene = makeDemoScene(); // has a shadow-casting sun: proxies must not cast shadows either
    scene.stylization.style = "framework";
    ViewCamera cam = framedView(scene, 96, 64);
    // A proxy sphere through the objects and a proxy box over the ground, with painted values and noise.
    int sphere = addProxy(scene, "ProxySphere", makeSphere(1.2f, 32, 16), glm::vec3(-0.8f, 1.0f, 0.2f));
    int box = addProxy(scene, "ProxyBox", makeBox(glm::vec3(2.0f, 1.0f, 2.0f)), glm::vec3(1.2f, 2.2f, 0.5f));
    for (int node : {sphere, box}) {
        paintAll(primitiveOf(scene, node),
                 [](int m, glm::vec3 p) { return glm::vec3(0.5f, -0.4f, 0.2f * m) + p * 0.1f; });
        NoiseFx n;
        n.enabled = true;
        n.space = NoiseSpace::World;
        n.scale = 3.0f;
        materialOf(scene, node).noise[1] = n;
    }
    auto with = render(scene, cam);
    for (int node : {sphere, box}) scene.nodes[static_cast<size_t>(node)].visible = false;
    auto without = render(scene, cam);
    for (const char* t : {"colour", "diffuse", "specular", "velocity", "depth"})
        EXPECT_EQ(differingPixels(with[t], without[t]), 0) << t;
    int changed = 0;
    for (const char* t : kCtrlTargets) changed += differingPixels(with[t], without[t], 1e-3f);
    EXPECT_GT(changed, 96 * 64 / 10); // the proxies do write the control maps
}

TEST_F(Proxies, LensProxyChangesTheControlMapsOverTheWholeView) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "framework";
    const int w = 80, h = 48;
    ViewCamera cam = framedView(scene, w, h);
    auto without = render(scene, cam);
    int lens = addLensProxy(scene, cam);
    ASSERT_EQ(materialOf(scene, lens).kind, MaterialKind::Proxy);
    const glm::vec3 value[4] = {
        {0.3f, -0.2f, 0.1f}, {0.05f, 0.4f, -0.3f}, {-0.5f, 0.25f, 0.6f}, {0.2f, 0.2f, -0.2f}};
    paintAll(primitiveOf(scene, lens), [&](int m, glm::vec3) { return value[m]; });
    auto with = render(scene, cam);
    for (const char* t : {"colour", "diffuse", "specular", "depth"})
        EXPECT_EQ(differingPixels(with[t], without[t]), 0) << t;
    for (int m = 0; m < 4; ++m) {
        const Image &a = with[kCtrlTargets[m]], &b = without[kCtrlTargets[m]];
        int bad = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c) {
                    float d = a.at(x, y, c) - b.at(x, y, c);
                    if (std::abs(d - value[m][c]) > 2e-3f + 2e-3f * std::abs(b.at(x, y, c))) ++bad;
                }
        EXPECT_EQ(bad, 0) << kCtrlTargets[m];
    }
    // Attached to a camera node, the lens follows it: same result.
    Scene attached = makeDemoScene();
    attached.stylization.style = "framework";
    attached.cameras.push_back(Camera{});
    Node camNode;
    camNode.camera = 0;
    camNode.transform.useMatrix = true;
    camNode.transform.matrix = glm::inverse(cam.view);
    attached.nodes.push_back(camNode);
    attached.roots.push_back(static_cast<int>(attached.nodes.size()) - 1);
    int lens2 = addLensProxy(attached, cam, static_cast<int>(attached.nodes.size()) - 1);
    paintAll(primitiveOf(attached, lens2), [&](int m, glm::vec3) { return value[m]; });
    auto with2 = render(attached, cam);
    for (const char* t : kCtrlTargets) EXPECT_EQ(differingPixels(with2[t], with[t], 2e-3f), 0) << t;
}

TEST_F(Proxies, FeatheringControlScaleAndCookie) {
    // A proxy sphere in front of an empty background: feathering fades toward the silhouette, the cookie
    // masks by the texture's alpha (inverted on request), controlScale multiplies everything.
    const int w = 64, h = 64;
    auto build = [](double feathering, double scale, int cookie) {
        Scene s;
        s.stylization.style = "framework";
        if (cookie) {
            Texture t; // left half alpha 0, right half alpha 1 (u < 0.5 / u >= 0.5)
            t.width = 2;
            t.height = 1;
            t.channels = 4;
            t.pixels = {255, 255, 255, 0, 255, 255, 255, 255};
            t.minFilter = t.magFilter = 9728;
            s.textures.push_back(t);
        }
        int node = addProxy(s, "P", makePlane(2.0f, 2.0f, 1), glm::vec3(0));
        paintAll(primitiveOf(s, node), [](int, glm::vec3) { return glm::vec3(1.0f, 0.5f, -0.5f); });
        Material& m = materialOf(s, node);
        m.painterly["feathering"] = feathering;
        m.painterly["controlScale"] = scale;
        if (cookie) {
            m.cookieTexture.texture = 0;
            m.painterly[proxy::kCookieInvert] = cookie == 2;
        }
        return s;
    };
    ViewCamera cam = lookAtCamera(w, h, glm::vec3(0, 2.5f, 0.0001f), glm::vec3(0), glm::vec3(0, 0, -1));
    auto plain = render(build(0.0, 1.0, 0), cam)["pigmentCtrl"];
    // Centre pixel: N.V ~ 1: value 1. Corner of the plane: N.V < 1.
    EXPECT_NEAR(pixel(plain, w / 2, h / 2).r, 1.0f, 2e-3f);
    auto feathered = render(build(4.0, 1.0, 0), cam)["pigmentCtrl"];
    glm::vec3 eye = cam.position();
    for (auto [x, y] : {std::pair{w / 2, h / 2}, std::pair{12, 12}, std::pair{50, 20}}) {
        glm::vec3 o, d;
        pixelRay(cam, x, y, o, d);
        glm::vec3 p = o + d * (-o.y / d.y);
        ASSERT_LT(std::max(std::abs(p.x), std::abs(p.z)), 0.95f);
        float f = std::pow(glm::normalize(eye - p).y, 4.0f);
        EXPECT_NEAR(pixel(feathered, x, y).r, f, 3e-3f) << x << "," << y;
        EXPECT_NEAR(pixel(feathered, x, y).b, -0.5f * f, 3e-3f);
    }
    EXPECT_LT(pixel(feathered, 12, 12).r, pixel(feathered, w / 2, h / 2).r - 0.05f);
    auto scaled = render(build(0.0, -2.5, 0), cam)["pigmentCtrl"];
    EXPECT_NEAR(pixel(scaled, w / 2, h / 2).g, -1.25f, 3e-3f);
    // Cookie: plane u runs along +x (left to right in this view); masked left, kept right; inverted:
    // opposite.
    auto cookie = render(build(0.0, 1.0, 1), cam)["pigmentCtrl"];
    auto inverted = render(build(0.0, 1.0, 2), cam)["pigmentCtrl"];
    EXPECT_NEAR(pixel(cookie, 14, h / 2).r, 0.0f, 2e-3f);
    EXPECT_NEAR(pixel(cookie, 50, h / 2).r, 1.0f, 2e-3f);
    EXPECT_NEAR(pixel(inverted, 14, h / 2).r, 1.0f, 2e-3f);
    EXPECT_NEAR(pixel(inverted, 50, h / 2).r, 0.0f, 2e-3f);
}
