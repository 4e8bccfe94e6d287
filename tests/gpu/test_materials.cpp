// Painterly material, NoiseFX and proxies on the GPU: control maps = N + M + P against a CPU evaluation,
// only the needed variants compiled, shadow maps, extremes stay finite.
#include "gpu_fixture.h"
#include "material_helpers.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "scene/simplex.h"
#include "style/material_decl.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

using namespace easel;
using namespace easel::testing;

namespace {

const char* kCtrlTargets[4] = {"pigmentCtrl", "substrateCtrl", "edgeCtrl", "abstractionCtrl"};

class Materials : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        shaders = std::make_unique<gpu::ShaderLibrary>(shaderRoot());
        renderer = std::make_unique<render::Renderer>(*shaders);
        renderer->setTargetSharing(false); // the tests read the scene pass's targets after the frame
    }
    void render(const Scene& scene, const ViewCamera& cam) {
        renderer->render(scene, cam, {cam.width, cam.height}, 1.0f);
        ASSERT_TRUE(shaders->diagnostics().empty()) << shaders->diagnostics().front().log;
    }
    std::unique_ptr<gpu::ShaderLibrary> shaders;
    std::unique_ptr<render::Renderer> renderer;
};

NoiseFx noise(NoiseSpace space, float scale, float intensity, float shift) {
    NoiseFx n;
    n.enabled = true;
    n.space = space;
    n.scale = scale;
    n.intensity = intensity;
    n.shift = shift;
    return n;
}

// A ground plane (grey `ground`, diffuse factor 1; `setup` edits its material) under a blocker box, lit
// straight down by a directional light of `intensity`: the blocker's shadow falls around (0, 0, 0.4).
Scene blockedGround(float ground, float intensity, const std::function<void(Scene&, Material&)>& setup) {
    Scene s;
    s.stylization.style = "framework";
    const int g = addObject(s, "Ground", makePlane(6, 6, 4), glm::vec3(ground), glm::vec3(0));
    materialOf(s, g).painterly["diffuseFactor"] = 1.0;
    setup(s, materialOf(s, g));
    addObject(s, "Blocker", makeBox(glm::vec3(1.5f, 0.2f, 1.5f)), glm::vec3(0.5f), glm::vec3(0, 1.5f, 0));
    Light l;
    l.type = LightType::Directional;
    l.intensity = intensity;
    s.lights.push_back(l);
    Node n;
    n.light = 0;
    // -Z of the node points down: rotate +90 degrees about X.
    n.transform.rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
    s.nodes.push_back(n);
    s.roots.push_back(static_cast<int>(s.nodes.size()) - 1);
    return s;
}

// Painted values: linear in the object position, so that the rasteriser's interpolation is exact.
glm::vec3 groundPaint(int map, glm::vec3 p) {
    float m = static_cast<float>(map);
    return {0.1f * p.x - 0.05f * m, 0.2f - 0.08f * p.z, 0.05f * (p.x + p.z) + 0.1f * m};
}
glm::vec3 proxyPaint(int map, glm::vec3 p) {
    float m = static_cast<float>(map);
    return {0.3f + 0.2f * p.x, -0.25f + 0.05f * m, 0.15f * p.z - 0.1f};
}

} // namespace

TEST_F(Materials, ControlMapsAreNoisePlusMappedPlusProxy) {
    Scene scene;
    scene.stylization.style = "framework";
    const float groundSize = 8.0f, proxySize = 1.6f;
    const glm::vec3 proxyCentre(0.4f, 0.5f, -0.2f);
    int ground =
        addObject(scene, "Ground", makePlane(groundSize, groundSize, 8), glm::vec3(0.7f), glm::vec3(0.0f));
    paintAll(primitiveOf(scene, ground), groundPaint);
    Material& gm = materialOf(scene, ground);
    gm.noise[2] = noise(NoiseSpace::UV, 3.0f, 0.5f, 0.1f);     // pigment.density
    gm.noise[3] = noise(NoiseSpace::World, 4.0f, 0.7f, -0.2f); // substrate.distortion
    gm.noise[7] = noise(NoiseSpace::Object, 6.0f, 0.4f, 0.0f); // edge.width
    gm.noise[11] = noise(NoiseSpace::UV, 9.0f, -0.6f, 0.3f);   // abstraction.blending
    // Copied now: adding the proxy grows scene.materials, so `gm` must not be used after it.
    const std::array<NoiseFx, 12> groundNoise = gm.noise;
    int prox = addProxy(scene, "Proxy", makePlane(proxySize, proxySize, 2), proxyCentre);
    paintAll(primitiveOf(scene, prox), proxyPaint);
    Material& pm = materialOf(scene, prox);
    pm.painterly["feathering"] = 2.0;
    pm.painterly["controlScale"] = 0.75;
    pm.noise[0] = noise(NoiseSpace::UV, 5.0f, 0.3f, 0.05f);     // pigment.variation
    pm.noise[2] = noise(NoiseSpace::World, 7.0f, 0.5f, 0.0f);   // pigment.density
    pm.noise[10] = noise(NoiseSpace::Object, 3.0f, 1.0f, 0.2f); // abstraction.shape
    const std::array<NoiseFx, 12> proxyNoise = pm.noise;

    const int w = 96, h = 72;
    ViewCamera cam = lookAtCamera(w, h, glm::vec3(0.3f, 4.0f, 1.2f), glm::vec3(0.0f), glm::vec3(0, 0, -1));
    render(scene, cam);
    Image ctrl[4];
    for (int m = 0; m < 4; ++m) ctrl[m] = renderer->readTarget(kCtrlTargets[m]);

    const glm::vec3 eye = cam.position();
    double maxErr = 0.0;
    int samples = 0, proxySamples = 0;
    double noiseSpread = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::vec3 o, d;
            pixelRay(cam, x, y, o, d);
            if (std::abs(d.y) < 1e-4f) continue;
            glm::vec3 pg = o + d * (-o.y / d.y); // ground hit (y = 0)
            const float margin = 0.08f;
            if (std::abs(pg.x) > groundSize * 0.5f - margin || std::abs(pg.z) > groundSize * 0.5f - margin)
                continue;
            glm::vec3 pp = o + d * ((proxyCentre.y - o.y) / d.y); // proxy plane hit
            glm::vec3 local = pp - proxyCentre;
            float half = proxySize * 0.5f;
            bool nearEdge =
                std::abs(std::abs(local.x) - half) < margin || std::abs(std::abs(local.z) - half) < margin;
            if (nearEdge) continue;
            bool onProxy = std::abs(local.x) < half && std::abs(local.z) < half;
            glm::vec2 guv(pg.x / groundSize + 0.5f, pg.z / groundSize + 0.5f);
            glm::vec2 puv(local.x / proxySize + 0.5f, local.z / proxySize + 0.5f);
            float feather = std::pow(
                std::clamp(glm::dot(glm::vec3(0, 1, 0), glm::normalize(eye - pp)), 0.0f, 1.0f), 2.0f);
            for (int m = 0; m < 4; ++m) {
                glm::vec3 expect = groundPaint(m, pg);
                glm::vec3 proxyValue = proxyPaint(m, local);
                for (int c = 0; c < 3; ++c) {
                    int ch = m * 3 + c;
                    float n = noiseFxValue(groundNoise[static_cast<size_t>(ch)], guv, pg, pg);
                    noiseSpread = std::max(noiseSpread, static_cast<double>(std::abs(n)));
                    expect[c] += n;
                    if (onProxy)
                        expect[c] += (proxyValue[c] +
                                      noiseFxValue(proxyNoise[static_cast<size_t>(ch)], puv, local, pp)) *
                                     0.75f * feather;
                }
                glm::vec4 got = pixel(ctrl[m], x, y);
                for (int c = 0; c < 3; ++c) {
                    double err = std::abs(got[c] - expect[c]);
                    // Half-float targets: 2^-11 relative, plus the interpolation of positions.
                    double tol = 2e-3 + 2e-3 * std::abs(expect[c]);
                    EXPECT_LE(err, tol)
                        << kCtrlTargets[m] << "[" << c << "] at " << x << "," << y
                        << (onProxy ? " (proxy)" : "") << ": " << got[c] << " vs " << expect[c];
                    maxErr = std::max(maxErr, err);
                    if (err > tol) return;
                }
            }
            ++samples;
            proxySamples += onProxy;
        }
    EXPECT_GT(samples, w * h / 2);
    EXPECT_GT(proxySamples, 200);
    EXPECT_GT(noiseSpread, 0.3); // the noise is really there
    RecordProperty("maxError", std::to_string(maxErr));
}

TEST_F(Materials, OnlyTheNeededVariantsAreCompiled) {
    Scene scene;
    scene.stylization.style = "framework";
    int a =
        addObject(scene, "A", makeSphere(1.0f, 24, 12), glm::vec3(0.8f, 0.3f, 0.2f), glm::vec3(-1.2f, 1, 0));
    int b =
        addObject(scene, "B", makeSphere(1.0f, 24, 12), glm::vec3(0.2f, 0.3f, 0.8f), glm::vec3(1.2f, 1, 0));
    materialOf(scene, b).painterly[painterly::kReflectanceModel] = std::string("halfLambert");
    materialOf(scene, b).noise[2] = noise(NoiseSpace::UV, 2.0f, 1.0f, 0.0f);
    // A third object whose material has A's switches and other uniform values: no new variant.
    int c =
        addObject(scene, "C", makeBox(glm::vec3(1.0f)), glm::vec3(0.1f, 0.9f, 0.1f), glm::vec3(0, 0.5f, -2));
    materialOf(scene, c).painterly["cangiante"] = 0.7;
    ASSERT_EQ(materialDefines(materialOf(scene, a), scene), materialDefines(materialOf(scene, c), scene));
    ViewCamera cam = framedView(scene, 48, 32);
    render(scene, cam);
    auto names = materialVariants(*shaders);
    ASSERT_EQ(names.size(), 2u) << ::testing::PrintToString(names);
    EXPECT_TRUE(std::any_of(names.begin(), names.end(), [](const std::string& n) {
        return n.find("REFLECTANCE_HALF_LAMBERT") != std::string::npos &&
               n.find("NOISE_PIGMENT_DENSITY_UV") != std::string::npos;
    }));
    EXPECT_EQ(shaders->variantCount(), shaders->variantNames().size());
    // Toggling one switch compiles exactly one more variant; rendering again compiles nothing.
    materialOf(scene, a).painterly[painterly::kSpecularModel] = std::string("ward");
    size_t compiles = shaders->compileCount();
    render(scene, cam);
    EXPECT_EQ(materialVariants(*shaders).size(), 3u);
    EXPECT_EQ(shaders->compileCount(), compiles + 1);
    render(scene, cam);
    EXPECT_EQ(shaders->compileCount(), compiles + 1);
}

TEST_F(Materials, ShadowMapsDarkenTheGroundUnderAnObject) {
    auto build = [](bool receive) {
        return blockedGround(0.8f, 1.0f, [&](Scene&, Material& m) {
            if (!receive) m.painterly[painterly::kReceiveShadows] = false;
        });
    };
    ViewCamera cam = lookAtCamera(64, 64, glm::vec3(0, 3.5f, 3.5f), glm::vec3(0), glm::vec3(0, 1, 0));
    Scene lit = build(false), shadowed = build(true);
    // Under the blocker (ground point (0, 0, 0.4)), and far from it ((2.4, 0, 2.4)).
    auto diffuseAt = [&](glm::vec3 p) {
        auto q = cam.project(p);
        EXPECT_TRUE(q.has_value());
        Image d = renderer->readTarget("diffuse");
        return pixel(d, static_cast<int>(q->x * 64.0f), static_cast<int>(q->y * 64.0f)).r;
    };
    render(lit, cam);
    EXPECT_EQ(renderer->graph().targets().empty(), false);
    float litUnder = diffuseAt(glm::vec3(0, 0, 0.4f)), litFar = diffuseAt(glm::vec3(2.2f, 0, 2.2f));
    render(shadowed, cam);
    float shadowUnder = diffuseAt(glm::vec3(0, 0, 0.4f)), shadowFar = diffuseAt(glm::vec3(2.2f, 0, 2.2f));
    EXPECT_NEAR(litUnder, litFar, 0.02f);    // no shadow: the ground is evenly lit from above
    EXPECT_NEAR(shadowFar, litFar, 0.02f);   // outside the shadow: unchanged
    EXPECT_LT(shadowUnder, litUnder - 0.3f); // in the shadow: dark
}

// Emission (glTF emissiveFactor x KHR_materials_emissive_strength x emissiveTexture) is light of the
// surface's own: added after shading, so an emissive ground is brighter in the blocker's shadow by the same
// amount as in the light, and a black emissive texture turns it off.
TEST_F(Materials, EmissionShowsInShadow) {
    auto build = [](glm::vec3 emissive, float strength, int texel) {
        return blockedGround(0.5f, 0.6f, [&](Scene& s, Material& m) {
            m.emissiveFactor = emissive;
            m.emissiveStrength = strength;
            if (texel < 0) return;
            Texture t;
            t.width = t.height = 1;
            t.channels = 3;
            const auto c = static_cast<unsigned char>(texel);
            t.pixels = {c, c, c};
            s.textures.push_back(t);
            m.emissiveTexture.texture = static_cast<int>(s.textures.size()) - 1;
        });
    };
    ViewCamera cam = lookAtCamera(64, 64, glm::vec3(0, 3.5f, 3.5f), glm::vec3(0), glm::vec3(0, 1, 0));
    auto lumaAt = [&](const Scene& s, glm::vec3 p) {
        renderer->invalidateScene(); // another scene: its textures are uploaded again
        render(s, cam);
        auto q = cam.project(p);
        EXPECT_TRUE(q.has_value());
        Image out = renderer->readTarget("output");
        return lumaOf(glm::vec3(pixel(out, static_cast<int>(q->x * 64.0f), static_cast<int>(q->y * 64.0f))));
    };
    const glm::vec3 under(0, 0, 0.4f), far(2.2f, 0, 2.2f);
    const Scene plain = build(glm::vec3(0.0f), 1.0f, -1);
    const Scene glowing = build(glm::vec3(0.1f, 0.08f, 0.05f), 2.5f, -1); // luma ~0.2
    const Scene textured = build(glm::vec3(0.1f, 0.08f, 0.05f), 2.5f, 255);
    const Scene blackTexture = build(glm::vec3(0.1f, 0.08f, 0.05f), 2.5f, 0);
    const float plainUnder = lumaAt(plain, under), plainFar = lumaAt(plain, far);
    const float glowUnder = lumaAt(glowing, under), glowFar = lumaAt(glowing, far);
    ASSERT_LT(plainUnder, plainFar - 0.1f) << "the blocker must shadow the ground";
    EXPECT_GT(glowUnder, plainUnder + 0.1f) << "emission must show in shadow";
    // Not shadowed: the same gain in the shadow as in the light.
    EXPECT_NEAR(glowUnder - plainUnder, glowFar - plainFar, 0.03f);
    EXPECT_NEAR(lumaAt(textured, under), glowUnder, 0.01f);      // a white texture: the factor alone
    EXPECT_NEAR(lumaAt(blackTexture, under), plainUnder, 0.01f); // a black texture: no emission
}

TEST_F(Materials, ExtremeAttributesGrazingLightAndZeroNormalsStayFinite) {
    const double nan = std::numeric_limits<double>::quiet_NaN(),
                 inf = std::numeric_limits<double>::infinity();
    // Value sets: every attribute at its hard minimum, its hard maximum, far beyond each, NaN and Inf.
    std::vector<std::function<double(const ParamDecl&)>> numbers = {
        [](const ParamDecl& d) { return d.hardMin; },
        [](const ParamDecl& d) { return d.hardMax; },
        [](const ParamDecl& d) { return d.hardMin - 1e6; },
        [](const ParamDecl& d) { return d.hardMax + 1e6; },
        [nan](const ParamDecl&) { return nan; },
        [inf](const ParamDecl&) { return inf; },
        [inf](const ParamDecl&) { return -inf; },
    };
    for (size_t k = 0; k < numbers.size(); ++k)
        for (const char* spec : {"blinn", "ward"}) {
            Scene scene;
            scene.stylization.style = "framework";
            // A normal map and a specular map, so that those switches are on too.
            Texture tex;
            tex.width = tex.height = 2;
            tex.channels = 4;
            tex.pixels = {255, 0, 128, 0, 0, 255, 255, 255, 128, 128, 0, 128, 255, 255, 255, 255};
            scene.textures.push_back(tex);
            int sphere = addObject(scene, "S", makeSphere(1.0f, 24, 12), glm::vec3(0.5f), glm::vec3(0, 1, 0));
            int plane = addObject(scene, "P", makePlane(5, 5, 2), glm::vec3(0.5f), glm::vec3(0));
            // Zero-length normals on the sphere.
            Primitive& sp = primitiveOf(scene, sphere);
            for (auto vh : sp.mesh.vertices()) sp.mesh.set_normal(vh, TriMesh::Normal(0, 0, 0));
            for (int node : {sphere, plane}) {
                Material& m = materialOf(scene, node);
                m.baseColorTexture.texture = m.normalTexture.texture = m.specularTexture.texture = 0;
                for (const ParamDecl& d : painterlyParams().decls()) {
                    if (d.type == ParamType::Float) m.painterly[d.name] = numbers[k](d);
                    if (d.type == ParamType::Color) {
                        auto v = static_cast<float>(numbers[k](d));
                        m.painterly[d.name] = glm::vec3(v, -v, v);
                    }
                    if (d.type == ParamType::Bool)
                        m.painterly[d.name] = (k % 2 == 0) != (d.name == "shadeOverride");
                }
                m.painterly[painterly::kSpecularModel] = std::string(spec);
                m.painterly[painterly::kReflectanceModel] = std::string(std::array<const char*, 4>{
                    "lambert", "halfLambert", "extendedLambert", "angularLambert"}[k % 4]);
                m.painterly[painterly::kTransparent] = k % 3 == 0;
                m.painterly[painterly::kAlphaMask] = k % 3 == 1;
                m.baseColorFactor = glm::vec4(static_cast<float>(numbers[k](painterlyParams().decls()[0])));
                for (NoiseFx& n : m.noise) {
                    n = noise(static_cast<NoiseSpace>(k % 3),
                              static_cast<float>(numbers[k](*noiseParams().find("scale"))),
                              static_cast<float>(numbers[k](*noiseParams().find("intensity"))),
                              static_cast<float>(numbers[k](*noiseParams().find("shift"))));
                }
            }
            // Grazing lights: a directional light exactly in the ground's plane, a spot at the ground.
            for (LightType type : {LightType::Directional, LightType::Spot, LightType::Point}) {
                Light l;
                l.type = type;
                l.intensity = k < 2 ? 1.0f : static_cast<float>(numbers[k](ParamDecl{}));
                l.range = type == LightType::Point ? 0.0f : 3.0f;
                scene.lights.push_back(l);
                Node n;
                n.light = static_cast<int>(scene.lights.size()) - 1;
                n.transform.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0)); // -Z -> -X
                n.transform.translation = type == LightType::Directional ? glm::vec3(0) : glm::vec3(3, 0, 0);
                scene.nodes.push_back(n);
                scene.roots.push_back(static_cast<int>(scene.nodes.size()) - 1);
            }
            ViewCamera cam =
                lookAtCamera(48, 32, glm::vec3(0, 0.001f, 6), glm::vec3(0, 0.5f, 0), glm::vec3(0, 1, 0));
            render(scene, cam);
            for (const auto& t : renderer->graph().targets())
                EXPECT_TRUE(allFinite(renderer->readTarget(t.name)))
                    << t.name << " value set " << k << " " << spec;
        }
}
