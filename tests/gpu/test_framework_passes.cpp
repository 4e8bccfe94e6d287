// Framework passes against CPU references computed from the same frame's read-back inputs.
#include "gpu_fixture.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "style/style.h"

#include <algorithm>

using namespace easel;
using namespace easel::testing;

namespace {

class FrameworkPasses : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        scene = makeDemoScene();
        scene.stylization.style = "framework";
        shaders = std::make_unique<gpu::ShaderLibrary>(shaderRoot());
        renderer = std::make_unique<render::Renderer>(*shaders);
    }
    void renderFrame(int w, int h, float scale = 1.0f) {
        ViewCamera cam = framedView(scene, w, h);
        renderer->render(scene, cam, {w, h}, scale);
        ASSERT_TRUE(shaders->diagnostics().empty()) << shaders->diagnostics().front().log;
    }
    Scene scene;
    std::unique_ptr<gpu::ShaderLibrary> shaders;
    std::unique_ptr<render::Renderer> renderer;
};

} // namespace

TEST_F(FrameworkPasses, EveryTargetIsFiniteAndTheSceneIsVisible) {
    renderer->setTargetSharing(false); // every target is read after the frame
    renderFrame(96, 64);
    for (const auto& t : renderer->graph().targets()) {
        Image img = renderer->readTarget(t.name);
        EXPECT_TRUE(allFinite(img)) << t.name;
    }
    // Coverage: objects cover part of the view, not all of it and not nothing.
    Image colour = renderer->readTarget("colour");
    int covered = 0;
    for (int y = 0; y < colour.height; ++y)
        for (int x = 0; x < colour.width; ++x) covered += colour.at(x, y, 3) > 0.5f;
    EXPECT_GT(covered, colour.width * colour.height / 10);
    EXPECT_LT(covered, colour.width * colour.height);
}

TEST_F(FrameworkPasses, AdjustLoadMatchesCpuReference) {
    scene.stylization.params["saturation"] = 0.6;
    scene.stylization.params["contrast"] = 1.3;
    scene.stylization.params["brightness"] = 1.1;
    scene.stylization.params["substrateColor"] = glm::vec3(0.95f, 0.9f, 0.8f);
    renderer->keepTargets({"diffuse", "specular"}); // read after the frame
    renderFrame(80, 48);
    Image colour = renderer->readTarget("colour"), diffuse = renderer->readTarget("diffuse");
    Image specular = renderer->readTarget("specular"), styl = renderer->readTarget("stylization");
    double maxErr = 0.0;
    for (int y = 0; y < colour.height; ++y)
        for (int x = 0; x < colour.width; ++x) {
            glm::vec4 c = pixel(colour, x, y);
            glm::vec3 rgb(c);
            glm::vec4 s = pixel(specular, x, y);
            if (s.a > 0.0f)
                rgb =
                    rgb * glm::pow(glm::max(glm::vec3(pixel(diffuse, x, y)), 0.0f), glm::vec3(1.0f / 2.2f)) +
                    glm::vec3(s);
            float l = lumaOf(rgb);
            rgb = glm::mix(glm::vec3(l), rgb, 0.6f);
            rgb = glm::mix(glm::vec3(0.5f), rgb, 0.5f * 1.3f + 0.5f);
            rgb = glm::clamp(rgb + 0.1f, 0.0f, 1.0f);
            rgb = glm::min(rgb, glm::vec3(0.95f, 0.9f, 0.8f)); // paint never lighter than the paper
            rgb = glm::mix(glm::vec3(0.95f, 0.9f, 0.8f), rgb, std::clamp(c.a, 0.0f, 1.0f));
            glm::vec3 gpu(pixel(styl, x, y));
            maxErr = std::max(maxErr, static_cast<double>(glm::length(gpu - rgb)));
        }
    // stylization is RGBA16F: half precision (~1e-3 relative) plus 8-bit colour inputs.
    EXPECT_LT(maxErr, 4e-3);
}

TEST_F(FrameworkPasses, LinearDepthSpansTheSceneAndBackgroundIsOne) {
    renderFrame(80, 48);
    Image ld = renderer->readTarget("linearDepth"), depth = renderer->readTarget("depth");
    float lo = 1e9f, hi = -1e9f;
    for (int y = 0; y < ld.height; ++y)
        for (int x = 0; x < ld.width; ++x) {
            float d = ld.at(x, y, 0);
            if (depth.at(x, y, 0) >= 1.0f) {
                EXPECT_FLOAT_EQ(d, 1.0f);
                continue;
            }
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
    // The range derived from the scene bounds puts visible geometry inside 0..1 (with the margin).
    EXPECT_GE(lo, 0.0f);
    EXPECT_LE(hi, 1.0f);
    EXPECT_GT(hi - lo, 0.3f);
}

TEST_F(FrameworkPasses, TinyAndHugeScenesGiveTheSameLinearDepth) {
    renderFrame(64, 40);
    Image ref = renderer->readTarget("linearDepth");
    for (float s : {1e-4f, 1e4f}) {
        Scene scaled = makeDemoScene();
        scaled.stylization.style = "framework";
        for (int r : scaled.roots) {
            Node& n = scaled.nodes[static_cast<size_t>(r)];
            n.transform.translation *= s;
            n.transform.scale *= s;
        }
        ViewCamera cam = framedView(scaled, 64, 40);
        renderer->invalidateScene();
        renderer->render(scaled, cam, {64, 40}, 1.0f);
        Image img = renderer->readTarget("linearDepth");
        ASSERT_TRUE(allFinite(img));
        double err = 0.0;
        int n = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                err += std::abs(img.at(x, y, 0) - ref.at(x, y, 0));
                ++n;
            }
        EXPECT_LT(err / n, 0.01) << "scale " << s;
    }
}

TEST_F(FrameworkPasses, EdgeDetectionMatchesCpuSobel) {
    renderFrame(64, 48);
    Image styl = renderer->readTarget("stylization"), ld = renderer->readTarget("linearDepth");
    Image edges = renderer->readTarget("edges");
    auto at = [&](int x, int y) {
        x = std::clamp(x, 0, styl.width - 1);
        y = std::clamp(y, 0, styl.height - 1);
        return glm::vec4(styl.at(x, y, 0), styl.at(x, y, 1), styl.at(x, y, 2), ld.at(x, y, 0) * 5.0f);
    };
    double maxErr = 0.0;
    for (int y = 0; y < styl.height; ++y)
        for (int x = 0; x < styl.width; ++x) {
            // Image rows run top-down here; Sobel magnitude is symmetric in the flip.
            glm::vec4 gh = (at(x + 1, y - 1) + 2.0f * at(x + 1, y) + at(x + 1, y + 1)) -
                           (at(x - 1, y - 1) + 2.0f * at(x - 1, y) + at(x - 1, y + 1));
            glm::vec4 gv = (at(x - 1, y - 1) + 2.0f * at(x, y - 1) + at(x + 1, y - 1)) -
                           (at(x - 1, y + 1) + 2.0f * at(x, y + 1) + at(x + 1, y + 1));
            float e = std::sqrt(glm::dot(gh, gh) + glm::dot(gv, gv));
            maxErr =
                std::max(maxErr, static_cast<double>(std::abs(e - edges.at(x, y, 0)) / std::max(1.0f, e)));
        }
    EXPECT_LT(maxErr, 5e-3);
}

TEST_F(FrameworkPasses, SubstrateLightingMatchesCpuReference) {
    scene.stylization.params["substrateShading"] = 1.0;
    scene.stylization.params["substrateLightDir"] = 30.0;
    scene.stylization.params["substrateLightTilt"] = 40.0;
    renderFrame(64, 48);
    ASSERT_TRUE(renderer->graph().setEnabled("substrateLighting", false));
    renderFrame(64, 48);
    Image unlit = renderer->readTarget("output");
    renderer->graph().setEnabled("substrateLighting", true);
    renderFrame(64, 48);
    Image lit = renderer->readTarget("output"), paper = renderer->readTarget("substrate");
    ASSERT_EQ(paper.width, lit.width); // scale 1: same sizes
    float th = glm::radians(30.0f);
    glm::vec3 L(std::sin(th), std::cos(th), 40.0f / 89.0f);
    double maxErr = 0.0;
    for (int y = 0; y < lit.height; ++y)
        for (int x = 0; x < lit.width; ++x) {
            glm::vec3 n(-(paper.at(x, y, 0) - 0.5f), -(paper.at(x, y, 1) - 0.5f), 1.0f);
            // The reference's formula with N.L kept at or below 1: the relief only darkens (s <= 1).
            float s = 1.0f - std::pow(1.0f - std::clamp(glm::dot(n, L), -1.0f, 1.0f), 2.0f);
            s = std::clamp(s, 0.0f, 1.0f);
            for (int c = 0; c < 3; ++c) {
                // Default paper colour (white): the paper clamp leaves the unlit image as it is.
                float expect = std::clamp(unlit.at(x, y, c) * s, 0.0f, 1.0f);
                maxErr = std::max(maxErr, static_cast<double>(std::abs(expect - lit.at(x, y, c))));
            }
        }
    EXPECT_LT(maxErr, 2.5 / 255.0); // 8-bit output, rounding twice
}

TEST_F(FrameworkPasses, FxaaSmoothsEdgesKeepsFlatAreasAndAlpha) {
    scene.stylization.params["antiAliasing"] = false;
    renderFrame(96, 64);
    // Without substrate lighting, "output" is FXAA's own result (alpha included).
    ASSERT_TRUE(renderer->graph().setEnabled("substrateLighting", false));
    renderFrame(96, 64);
    Image raw = renderer->readTarget("output");
    scene.stylization.params["antiAliasing"] = true;
    renderFrame(96, 64);
    Image aa = renderer->readTarget("output"), styl = renderer->readTarget("stylization");
    int changedFlat = 0, changedEdges = 0;
    for (int y = 1; y < aa.height - 1; ++y)
        for (int x = 1; x < aa.width - 1; ++x) {
            float d = 0.0f;
            for (int c = 0; c < 3; ++c) d += std::abs(aa.at(x, y, c) - raw.at(x, y, c));
            // Flat neighbourhood in the input: FXAA must leave it alone.
            float lMax = 0.0f, lMin = 1e9f;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    glm::vec3 c(pixel(styl, x + dx, y + dy));
                    float l = std::sqrt(glm::dot(c, glm::vec3(0.299f, 0.587f, 0.114f)));
                    lMax = std::max(lMax, l);
                    lMin = std::min(lMin, l);
                }
            if (lMax - lMin < 0.02f)
                changedFlat += d > 3.0f / 255.0f;
            else
                changedEdges += d > 3.0f / 255.0f;
            EXPECT_FLOAT_EQ(aa.at(x, y, 3), raw.at(x, y, 3));
        }
    EXPECT_EQ(changedFlat, 0);
    EXPECT_GT(changedEdges, 10);
}
