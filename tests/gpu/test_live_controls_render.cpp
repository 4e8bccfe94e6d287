// Model only what the scene requires: a style pass compiles the effect of a control channel only when
// something in the scene drives it, and a pass that would change nothing is skipped. The image must be the
// one the full shaders give (every channel live), painted or not, in every style.
#include "gpu/shader_library.h"
#include "gpu_fixture.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "style/style.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

using namespace easel;
using namespace easel::testing;

namespace {

constexpr int kW = 160, kH = 96;

struct Frame {
    Image output;
    size_t skipped = 0;
    ControlSet live;
    std::vector<std::string> variants;
};

// Two frames (oil advects its noise from the previous one) of `scene` in a fresh renderer.
Frame renderTwice(gpu::ShaderLibrary& shaders, const Scene& scene, bool allLive) {
    render::Renderer r(shaders);
    r.setAllControlsLive(allLive);
    const ViewCamera cam = framedView(scene, kW, kH);
    r.render(scene, cam, {kW, kH});
    r.render(scene, cam, {kW, kH});
    Frame f{r.readTarget("output"), r.counts().passesSkipped, r.liveControls(), shaders.variantNames()};
    return f;
}

float maxAbsDiff(const Image& a, const Image& b) {
    EXPECT_EQ(a.pixels.size(), b.pixels.size());
    float m = 0.0f;
    for (size_t i = 0; i < std::min(a.pixels.size(), b.pixels.size()); ++i)
        m = std::max(m, std::abs(a.pixels[i] - b.pixels[i]));
    return m;
}

// How many values differ by more than `tol`.
size_t countDiffering(const Image& a, const Image& b, float tol) {
    size_t n = 0;
    for (size_t i = 0; i < std::min(a.pixels.size(), b.pixels.size()); ++i)
        n += std::abs(a.pixels[i] - b.pixels[i]) > tol ? 1 : 0;
    return n;
}

// How many LIVE_ defines the variants carry in all (one per control channel whose effect a program holds).
size_t liveDefines(const std::vector<std::string>& variants) {
    size_t n = 0;
    for (const auto& v : variants)
        for (size_t at = v.find("LIVE_"); at != std::string::npos; at = v.find("LIVE_", at + 1)) ++n;
    return n;
}

bool finite(const Image& img) {
    return std::all_of(img.pixels.begin(), img.pixels.end(), [](float v) { return std::isfinite(v); });
}

} // namespace

class LiveControlsRender : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        shaders = std::make_unique<gpu::ShaderLibrary>(shaderRoot());
    }
    // The scene's image with the variants its live channels select equals the full shaders' image. Each
    // render has a library of its own, so that its variants are the ones it compiled. `leaner`: the style's
    // passes hold the effect of a channel the scene leaves unpainted, so the lean frame must compile fewer
    // LIVE_ defines than the full one (and skip at least as many passes).
    void expectSameAsAllLive(const Scene& scene, const std::string& what, bool leaner) {
        gpu::ShaderLibrary leanShaders(shaderRoot()), fullShaders(shaderRoot());
        Frame lean = renderTwice(leanShaders, scene, false);
        Frame full = renderTwice(fullShaders, scene, true);
        ASSERT_TRUE(leanShaders.diagnostics().empty()) << leanShaders.diagnostics().front().log;
        ASSERT_TRUE(fullShaders.diagnostics().empty()) << fullShaders.diagnostics().front().log;
        std::printf("%s: live %zu / %zu channels, LIVE_ defines %zu / %zu, skipped %zu / %zu\n", what.c_str(),
                    lean.live.count(), full.live.count(), liveDefines(lean.variants),
                    liveDefines(full.variants), lean.skipped, full.skipped);
        // The lean frame's channels are the scene's; the full frame's are all of them.
        EXPECT_EQ(lean.live, easel::liveControls(scene)) << what;
        EXPECT_TRUE(full.live.all()) << what;
        if (leaner) {
            EXPECT_LT(liveDefines(lean.variants), liveDefines(full.variants)) << what;
            EXPECT_GE(lean.skipped, full.skipped) << what;
        }
        EXPECT_TRUE(finite(lean.output)) << what;
        // Where a channel is the constant 0 the compiler folds what the full shader computes at run time
        // (pow(x, 1.0 + 0) becomes x): a few ulps, which flip the rounding of an 8-bit value now and then.
        // At most one step, on fewer than 1 in 1000 values.
        EXPECT_LE(maxAbsDiff(lean.output, full.output), 1.5f / 255.0f) << what;
        EXPECT_LE(countDiffering(lean.output, full.output, 0.5f / 255.0f), lean.output.pixels.size() / 1000)
            << what;
        EXPECT_EQ(full.skipped, 0u) << what;
    }
    std::unique_ptr<gpu::ShaderLibrary> shaders;
};

TEST_F(LiveControlsRender, EveryStyleRendersTheSameImageWithOnlyTheLiveChannelsCompiled) {
    for (const std::string style : {"watercolor", "oil", "charcoal"}) {
        Scene scene;
        const int left = addObject(scene, "Left", makeSphere(0.9f, 32, 16), glm::vec3(0.3f, 0.5f, 0.8f),
                                   glm::vec3(-1.2f, 0.0f, 0.0f));
        const int right = addObject(scene, "Right", makeBox(glm::vec3(1.4f)), glm::vec3(0.8f, 0.4f, 0.2f),
                                    glm::vec3(1.2f, 0.0f, 0.0f));
        scene.stylization.style = style;
        // Watercolor's and oil's passes hold the effects of channels this scene never paints.
        const bool leaner = style != "charcoal";
        expectSameAsAllLive(scene, style + ", nothing painted", leaner);
        // Some channels painted, some not: bleeding and density on one object, gaps on the other.
        paint(scene, left, ControlMap::Abstraction, glm::vec3(0.0f, 0.0f, 1.0f));
        paint(scene, left, ControlMap::Pigment, glm::vec3(0.0f, 0.0f, 0.6f));
        paint(scene, right, ControlMap::Edge, glm::vec3(0.0f, 0.0f, -1.0f));
        expectSameAsAllLive(scene, style + ", three channels painted", leaner);
    }
}

TEST_F(LiveControlsRender, WatercolorSkipsBleedingAndGapsUntilTheirChannelsArePainted) {
    Scene scene = makeDemoScene();
    for (auto& mesh : scene.meshes)
        for (auto& prim : mesh.primitives) {
            prim.painted.clearAll();
            prim.keys = {};
        }
    for (auto& m : scene.materials) m.noise = {};
    scene.stylization.controls = {};
    scene.stylization.style = "watercolor";
    Frame bare = renderTwice(*shaders, scene, false);
    EXPECT_TRUE(bare.live.none());
    EXPECT_EQ(bare.skipped, 2u); // bleeding, gaps and overlaps
    // No variant of the watercolor passes carries a LIVE_ define.
    for (const auto& v : bare.variants) {
        if (v.find("watercolor/") != std::string::npos) {
            EXPECT_EQ(v.find("LIVE_"), std::string::npos) << v;
        }
    }

    int sphere = -1;
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        if (scene.nodes[i].name == "Sphere" && scene.nodes[i].mesh >= 0) sphere = static_cast<int>(i);
    }
    ASSERT_GE(sphere, 0);
    paint(scene, sphere, ControlMap::Abstraction, glm::vec3(0.0f, 0.0f, 0.8f)); // bleeding
    Frame bleeding = renderTwice(*shaders, scene, false);
    EXPECT_EQ(controlNames(bleeding.live), std::vector<std::string>{"abstraction.blending"});
    EXPECT_EQ(bleeding.skipped, 1u);                            // gaps and overlaps only
    EXPECT_GT(maxAbsDiff(bare.output, bleeding.output), 0.05f); // and the bleeding shows
    bool sawBleedVariant = false;
    for (const auto& v : shaders->variantNames())
        sawBleedVariant = sawBleedVariant || (v.find("separable") != std::string::npos &&
                                              v.find("LIVE_ABSTRACTION_BLENDING") != std::string::npos);
    EXPECT_TRUE(sawBleedVariant);
}
