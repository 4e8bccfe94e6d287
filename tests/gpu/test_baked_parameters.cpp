// Parameters compiled into the passes' programs (render::Renderer::setBakePolicy): a parameter a shader
// guards with BAKED_u_<name> becomes a constant, which gives the loops it sizes fixed counts. The image must
// be the one the uniforms give, in every style, painted or not; a value that is changing stays a uniform;
// the variants compiled per pass are bounded.
#include "gpu/shader_library.h"
#include "gpu_fixture.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "style/style.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

using namespace easel;
using namespace easel::testing;
using Policy = render::Renderer::BakePolicy;

namespace {

constexpr int kW = 160, kH = 96;

Scene twoObjects(const std::string& style) {
    Scene scene;
    addObject(scene, "Left", makeSphere(0.9f, 32, 16), glm::vec3(0.3f, 0.5f, 0.8f), glm::vec3(-1.2f, 0, 0));
    addObject(scene, "Right", makeBox(glm::vec3(1.4f)), glm::vec3(0.8f, 0.4f, 0.2f), glm::vec3(1.2f, 0, 0));
    scene.stylization.style = style;
    return scene;
}

struct Frame {
    Image output;
    size_t baked = 0;
};

// `frames` frames (oil advects its noise from the previous one) in a fresh renderer.
Frame renderFrames(gpu::ShaderLibrary& shaders, const Scene& scene, Policy policy, int frames = 2) {
    render::Renderer r(shaders);
    r.setBakePolicy(policy);
    const ViewCamera cam = framedView(scene, kW, kH);
    for (int f = 0; f < frames; ++f) r.render(scene, cam, {kW, kH});
    return {r.readTarget("output"), r.counts().parametersBaked};
}

// How many values differ by more than `tol`, and the largest difference.
size_t countDiffering(const Image& a, const Image& b, float tol, float* largest = nullptr) {
    EXPECT_EQ(a.pixels.size(), b.pixels.size());
    size_t n = 0;
    float m = 0.0f;
    for (size_t i = 0; i < std::min(a.pixels.size(), b.pixels.size()); ++i) {
        const float d = std::abs(a.pixels[i] - b.pixels[i]);
        n += d > tol ? 1 : 0;
        m = std::max(m, std::isfinite(d) ? d : 1e30f);
    }
    if (largest) *largest = m;
    return n;
}

size_t bakedVariants(const gpu::ShaderLibrary& shaders, const std::string& shader) {
    size_t n = 0;
    for (const auto& v : shaders.variantNames())
        n += v.rfind(shader, 0) == 0 && v.find("BAKED_") != std::string::npos ? 1 : 0;
    return n;
}

} // namespace

class BakedParameters : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        shaders = std::make_unique<gpu::ShaderLibrary>(shaderRoot());
    }
    // The baked programs' image equals the uniforms' image: the compiler folds the constants (a few ulps
    // of difference flip an 8-bit rounding now and then: at most one step, on fewer than 1 in 1000 values).
    void expectSameImage(const Scene& scene, const std::string& what) {
        const Frame uniforms = renderFrames(*shaders, scene, Policy::Off);
        const Frame baked = renderFrames(*shaders, scene, Policy::Always);
        ASSERT_TRUE(shaders->diagnostics().empty()) << shaders->diagnostics().front().log;
        EXPECT_EQ(uniforms.baked, 0u) << what;
        float largest = 0.0f;
        const size_t n = countDiffering(uniforms.output, baked.output, 0.5f / 255.0f, &largest);
        EXPECT_LE(largest, 1.5f / 255.0f) << what;
        EXPECT_LE(n, baked.output.pixels.size() / 1000) << what;
    }
    std::unique_ptr<gpu::ShaderLibrary> shaders;
};

// Every guard names a number parameter of the style the pass belongs to (or of the framework): a guard with
// a misspelt name would never be baked.
TEST_F(BakedParameters, EveryBakeableUniformIsANumberParameterOfItsStyle) {
    size_t guards = 0;
    for (const auto& style : styleDecls()) {
        for (const auto& pass : framePasses(style)) {
            if (pass.kind != PassKind::Fullscreen) continue;
            for (const auto& u : shaders->bakeableUniforms(pass.shader)) {
                ++guards;
                ASSERT_EQ(u.rfind("u_", 0), 0u) << pass.shader;
                const ParamDecl* d = findParam(style, u.substr(2));
                ASSERT_NE(d, nullptr) << pass.shader << ": " << u << " is no parameter of " << style.name;
                EXPECT_TRUE(d->type == ParamType::Float || d->type == ParamType::Int)
                    << pass.shader << ": " << u;
            }
        }
    }
    EXPECT_GE(guards, 6u); // watercolor's blur and gaps, oil's smoothings and strokes
}

TEST_F(BakedParameters, EveryStyleRendersTheSameImageBakedOrNot) {
    for (const std::string style : {"watercolor", "oil", "charcoal"}) {
        Scene scene = twoObjects(style);
        expectSameImage(scene, style + ", nothing painted");
        // Painted abstraction makes the stroke length and blur radius vary per pixel: the loops stay
        // dynamic, the constants still fold.
        paint(scene, 0, ControlMap::Abstraction, glm::vec3(0.5f, 0.0f, 1.0f));
        paint(scene, 1, ControlMap::Edge, glm::vec3(0.0f, 0.0f, -1.0f));
        expectSameImage(scene, style + ", painted");
        // Parameters away from their defaults, at render scale 1.5.
        scene.stylization.params["renderScale"] = 1.5;
        if (style == "oil") scene.stylization.params["paintStrokeLength"] = 17.5;
        if (style == "watercolor") scene.stylization.params["bleedingRadius"] = 13.0;
        expectSameImage(scene, style + ", other values");
    }
    // The styles whose loops are sized by parameters bake them.
    EXPECT_GT(renderFrames(*shaders, twoObjects("oil"), Policy::Always).baked, 0u);
    EXPECT_GT(renderFrames(*shaders, twoObjects("watercolor"), Policy::Always).baked, 0u);
}

TEST_F(BakedParameters, AChangingValueStaysAUniformUntilItHolds) {
    Scene scene = twoObjects("oil");
    render::Renderer r(*shaders);
    const ViewCamera cam = framedView(scene, kW, kH);
    auto frame = [&](double length) {
        scene.stylization.params["paintStrokeLength"] = length;
        r.render(scene, cam, {kW, kH});
        return r.counts().parametersBaked;
    };
    const size_t first = frame(6.0); // nothing has held yet: every value held back for the next frame
    EXPECT_EQ(first, 0u);
    const size_t bakeable = r.counts().parametersHeldBack;
    const size_t held = frame(6.0); // everything held since the first frame
    EXPECT_GT(held, 0u);
    EXPECT_EQ(held, bakeable);
    EXPECT_EQ(r.counts().parametersHeldBack, 0u); // the editor renders no more frames for them
    EXPECT_EQ(frame(7.0), held - 1);              // the stroke length changed this frame: a uniform
    EXPECT_EQ(r.counts().parametersHeldBack, 1u);
    EXPECT_EQ(frame(8.0), held - 1);
    EXPECT_EQ(frame(8.0), held); // and held since the frame before
    EXPECT_EQ(r.counts().parametersHeldBack, 0u);
    bool saw = false;
    for (const auto& v : shaders->variantNames())
        saw = saw || v.find("BAKED_u_paintStrokeLength=8") != std::string::npos;
    EXPECT_TRUE(saw);
    for (const auto& v : shaders->variantNames()) {
        EXPECT_EQ(v.find("BAKED_u_paintStrokeLength=7"), std::string::npos) << v; // never held
    }
}

TEST_F(BakedParameters, AtMostEightBakedVariantsPerPassAndTheRestStayUniforms) {
    Scene scene = twoObjects("oil");
    render::Renderer r(*shaders);
    r.setBakePolicy(Policy::Always);
    const ViewCamera cam = framedView(scene, kW, kH);
    size_t lastBaked = 0;
    for (int i = 0; i < 12; ++i) {
        scene.stylization.params["paintStrokeLength"] = 2.0 + i;
        r.render(scene, cam, {kW, kH});
        lastBaked = r.counts().parametersBaked;
    }
    EXPECT_EQ(bakedVariants(*shaders, "oil/flow_smoothing.frag"), render::Renderer::kMaxBakedVariants);
    // The twelfth value is a uniform in the stroke pass, and the image is still the uniforms' image.
    const size_t allBaked = renderFrames(*shaders, scene, Policy::Always).baked;
    EXPECT_EQ(lastBaked, allBaked - 1);
    r.render(scene, cam, {kW, kH});
    const Image capped = r.readTarget("output");
    const Image uniforms = renderFrames(*shaders, scene, Policy::Off, 13).output;
    float largest = 0.0f;
    countDiffering(capped, uniforms, 0.5f / 255.0f, &largest);
    EXPECT_LE(largest, 1.5f / 255.0f);
}
