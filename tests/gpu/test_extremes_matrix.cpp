// The extremes matrix, per style (every style of styleDecls(), so styles added later are covered): target
// sizes 1x1 to 4096 wide and a 2048x2048 output, render scale 0.25 and 2, every parameter at and beyond its
// hard limits, scene-wide controls at +-10 and +-1000, every target precision and anti-aliasing variant,
// and degenerate geometry (zero-area triangles, coordinates 1e7 from the origin, depth ranges of 1e-4 and
// 1e6). No NaN or Inf may reach any target, and no shader may fail.
#include "gpu_fixture.h"
#include "io/mesh/primitive_builder.h"
#include "metrics/image_metrics.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "style/quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

using namespace easel;
using namespace easel::testing;

namespace {

class ExtremesMatrix : public GpuTest {
  protected:
    // Renders two frames (the second reads the first's history) and checks every target.
    void expectFinite(render::Renderer& renderer, gpu::ShaderLibrary& shaders, const Scene& scene, int w,
                      int h, float scale, const std::string& what, bool onlyOutputs = false) {
        ViewCamera cam = framedView(scene, w, h);
        renderer.render(scene, cam, {w, h}, scale);
        renderer.render(scene, cam, {w, h}, scale);
        ASSERT_TRUE(shaders.diagnostics().empty()) << scene.stylization.style << ": " << what;
        for (const auto& t : renderer.graph().targets()) {
            if (onlyOutputs && t.name != "output" && t.name != "stylization") continue; // small read-back
            Image img = renderer.readTarget(t.name);
            EXPECT_TRUE(allFinite(img)) << scene.stylization.style << ": " << t.name << " with " << what;
        }
        ASSERT_NE(renderer.graph().target("output"), nullptr);
        EXPECT_EQ(renderer.graph().target("output")->width(), w) << what;
    }
};

Scene demoIn(const std::string& style) {
    Scene s = makeDemoScene();
    s.stylization.style = style;
    return s;
}

std::vector<const ParamDecl*> numericParams(const StyleDecl& style) {
    std::vector<const ParamDecl*> out;
    for (const auto& d : frameworkDecl().params.decls())
        if (d.type == ParamType::Float || d.type == ParamType::Int) out.push_back(&d);
    for (const auto& d : style.params.decls())
        if (d.type == ParamType::Float || d.type == ParamType::Int) out.push_back(&d);
    return out;
}

} // namespace

TEST_F(ExtremesMatrix, SizesAndScales) {
    for (const StyleDecl& style : styleDecls()) {
        Scene scene = demoIn(style.name);
        gpu::ShaderLibrary shaders(shaderRoot());
        render::Renderer renderer(shaders);
        renderer.setTargetSharing(false); // every target is checked after the frame
        struct Case {
            int w, h;
            float scale;
        };
        for (Case c : {Case{1, 1, 1.0f}, Case{1, 1, 0.25f}, Case{1, 1, 2.0f}, Case{3, 2, 2.0f},
                       Case{48, 27, 0.25f}, Case{48, 27, 2.0f}})
            expectFinite(renderer, shaders, scene, c.w, c.h, c.scale,
                         std::to_string(c.w) + "x" + std::to_string(c.h) + " scale " +
                             std::to_string(c.scale));
        // Large: a 4096-wide strip at scale 2 (8192-texel kernels' rows) and a 2048x2048 output.
        expectFinite(renderer, shaders, scene, 4096, 8, 2.0f, "4096x8 scale 2", true);
        expectFinite(renderer, shaders, scene, 2048, 2048, 0.25f, "2048x2048 scale 0.25", true);
        // Beyond the driver's texture limit: a viewport as wide as the limit at scale 2 renders at the limit
        // (the scale lowered to fit), with no GL error (the fixture fails on one).
        const int limit = gpu::maxTextureSize(), wide = std::min(limit, 16384);
        expectFinite(renderer, shaders, scene, wide, 2, 2.0f, std::to_string(wide) + "x2 scale 2", true);
        EXPECT_LE(renderer.graph().scaledExtent().width, limit);
        EXPECT_EQ(renderer.graph().scaledExtent().width, std::min(limit, 2 * wide));
    }
}

TEST_F(ExtremesMatrix, ParametersAtAndBeyondTheirLimits) {
    for (const StyleDecl& style : styleDecls()) {
        gpu::ShaderLibrary shaders(shaderRoot());
        render::Renderer renderer(shaders);
        renderer.setTargetSharing(false); // every target is checked after the frame
        const auto params = numericParams(style);
        // Every parameter at once at its hard minimum, at its maximum, and far beyond both (values that a
        // hand-edited file could hold before validation).
        struct Case {
            const char* what;
            double minFactor, maxFactor; // value = hardMin + minFactor, or hardMax + maxFactor
            bool atMax;
        };
        for (Case c :
             {Case{"hard minimum", 0.0, 0.0, false}, Case{"hard maximum", 0.0, 0.0, true},
              Case{"minimum - 1000", -1000.0, 0.0, false}, Case{"maximum + 1000", 0.0, 1000.0, true}}) {
            Scene scene = demoIn(style.name);
            for (const ParamDecl* d : params)
                scene.stylization.params[d->name] =
                    c.atMax ? d->hardMax + c.maxFactor : d->hardMin + c.minFactor;
            expectFinite(renderer, shaders, scene, 48, 27, 0.0f, c.what);
        }
        // Each parameter alone beyond both limits (a lone extreme can hit a division the others hide).
        for (const ParamDecl* d : params)
            for (double v : {d->hardMin - 1e6, d->hardMax + 1e6, 1e30, -1e30}) {
                Scene scene = demoIn(style.name);
                scene.stylization.params[d->name] = v;
                std::ostringstream what;
                what << d->name << " = " << v;
                expectFinite(renderer, shaders, scene, 24, 14, 0.0f, what.str());
            }
    }
}

TEST_F(ExtremesMatrix, ControlsAtPlusMinus10And1000) {
    for (const StyleDecl& style : styleDecls()) {
        gpu::ShaderLibrary shaders(shaderRoot());
        render::Renderer renderer(shaders);
        renderer.setTargetSharing(false); // every target is checked after the frame
        for (float v : {10.0f, -10.0f, 1000.0f, -1000.0f}) {
            Scene scene = demoIn(style.name);
            scene.stylization.controls.offset.fill(v);
            expectFinite(renderer, shaders, scene, 48, 27, 1.0f, "every control at " + std::to_string(v));
        }
        // Painted per object with alternating signs (+10 / -10 / +10 across a map's channels, flipped on the
        // next object), so that neighbours pull in opposite directions; then on black paper lit from the
        // horizon (colours driven to 0, the paper's shading at its steepest).
        Scene scene = demoIn(style.name);
        int k = 0;
        for (size_t i = 0; i < scene.nodes.size(); ++i) {
            if (scene.nodes[i].mesh < 0) continue;
            const float v = (k++ % 2) ? 10.0f : -10.0f;
            for (int m = 0; m < kControlMapCount; ++m)
                paint(scene, static_cast<int>(i), static_cast<ControlMap>(m), glm::vec3(v, -v, v));
        }
        expectFinite(renderer, shaders, scene, 48, 27, 1.0f, "painted +-10 per object");
        expectFinite(renderer, shaders, scene, 48, 27, 2.0f, "painted +-10 per object, scale 2");
        scene.stylization.params["substrateColor"] = glm::vec3(0.0f);
        scene.stylization.params["substrateLightTilt"] = 0.0;
        expectFinite(renderer, shaders, scene, 48, 27, 1.0f,
                     "painted +-10 on black paper, light at the horizon");
    }
}

TEST_F(ExtremesMatrix, PrecisionsAndAntiAliasing) {
    for (const StyleDecl& style : styleDecls()) {
        gpu::ShaderLibrary shaders(shaderRoot());
        render::Renderer renderer(shaders);
        renderer.setTargetSharing(false); // every target is checked after the frame
        Scene scene = demoIn(style.name);
        scene.stylization.controls.offset.fill(-10.0f); // signed controls through every precision
        for (TargetPrecision p :
             {TargetPrecision::Low, TargetPrecision::Declared, TargetPrecision::Half, TargetPrecision::Full})
            for (AntiAliasingMode aa :
                 {AntiAliasingMode::Off, AntiAliasingMode::Fast, AntiAliasingMode::Full}) {
                RenderQuality q;
                q.precision = p;
                q.antiAliasing = aa;
                q.shadowMapSize = 16; // the smallest
                q.maxLights = 1;
                renderer.setQuality(q);
                expectFinite(renderer, shaders, scene, 32, 18, 1.0f,
                             std::string("precision ") + precisionName(p) + ", AA " + antiAliasingName(aa));
            }
    }
}

// The Low precision setting ("8bit", every quality level of every style) stores each half-float target not
// marked unbounded in 8 bits (0..1). So a style's passes must keep those targets within 0..1 wherever the
// controls are: with the declared formats, scene-wide controls at +3 and -3, and every channel painted +3
// on every object, leave no value of such a target outside 0..1. A value outside means the target is
// clipped at "8bit": mark it unbounded.
TEST_F(ExtremesMatrix, TargetsNotMarkedUnboundedStayWithinZeroToOne) {
    auto declOf = [](const StyleDecl& style, const std::string& name) -> const TargetDecl* {
        for (const auto* targets : {&style.targets, &frameworkDecl().targets})
            for (const TargetDecl& t : *targets)
                if (t.name == name) return &t;
        return nullptr;
    };
    for (const StyleDecl& style : styleDecls()) {
        gpu::ShaderLibrary shaders(shaderRoot());
        render::Renderer renderer(shaders);
        renderer.setTargetSharing(false); // every target is read after the frame
        struct Case {
            const char* what;
            float offset, painted;
        };
        for (const Case& c : {Case{"scene-wide +3", 3.0f, 0.0f}, Case{"scene-wide -3", -3.0f, 0.0f},
                              Case{"painted +3", 0.0f, 3.0f}}) {
            Scene scene = demoIn(style.name);
            scene.stylization.controls.offset.fill(c.offset);
            if (c.painted != 0.0f)
                for (Mesh& m : scene.meshes)
                    for (Primitive& p : m.primitives)
                        for (int map = 0; map < kControlMapCount; ++map) {
                            auto& v = p.painted.ensure(static_cast<ControlMap>(map), p.vertexCount());
                            std::fill(v.begin(), v.end(), glm::vec3(c.painted));
                        }
            const int w = 64, h = 36;
            ViewCamera cam = framedView(scene, w, h);
            renderer.render(scene, cam, {w, h}, 1.0f);
            renderer.render(scene, cam, {w, h}, 1.0f);
            ASSERT_TRUE(shaders.diagnostics().empty()) << style.name;
            size_t checked = 0;
            for (const auto& t : renderer.graph().targets()) {
                const TargetDecl* d = declOf(style, t.name);
                ASSERT_NE(d, nullptr) << style.name << ": " << t.name;
                if (d->format == TargetFormat::RGBA8 ||
                    targetFormatFor(*d, TargetPrecision::Low) != TargetFormat::RGBA8)
                    continue; // not stored in 8 bits by Low
                ++checked;
                Image img = renderer.readTarget(t.name);
                float lo = 0.0f, hi = 0.0f;
                for (float v : img.pixels)
                    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
                EXPECT_GE(lo, -2e-3f) << style.name << ": " << t.name << " with " << c.what;
                EXPECT_LE(hi, 1.0f + 2e-3f) << style.name << ": " << t.name << " with " << c.what;
            }
            EXPECT_GT(checked, 0u) << style.name;
        }
    }
}

TEST_F(ExtremesMatrix, DegenerateAndHugeGeometry) {
    // Zero-area triangles (collinear, and repeated indices as a file may hold them, through the importer's
    // builder) beside a real one.
    auto degenerate = [] {
        SourceGeometry g;
        g.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}};
        g.triangles = {{0, 1, 2}, {3, 3, 3}, {0, 0, 4}, {0, 4, 3}};
        BuildStats stats;
        Primitive p;
        buildPrimitive(g, stats, p);
        return p;
    };
    struct Case {
        const char* what;
        std::function<Scene()> make;
    };
    const std::vector<Case> cases = {
        {"zero-area triangles",
         [&] {
             Scene s;
             addObject(s, "degenerate", degenerate(), {0.8f, 0.3f, 0.2f}, glm::vec3(0.0f));
             return s;
         }},
        {"coordinates 1e7 from the origin",
         [] {
             Scene s;
             addObject(s, "far", makeSphere(1.0f, 16, 8), {0.2f, 0.4f, 0.8f}, glm::vec3(1e7f, -1e7f, 1e7f));
             addObject(s, "far2", makeBox(glm::vec3(2.0f)), {0.8f, 0.4f, 0.2f},
                       glm::vec3(1e7f + 3.0f, -1e7f, 1e7f));
             return s;
         }},
        {"depth range 1e-4",
         [] {
             Scene s;
             addObject(s, "tiny", makeSphere(5e-5f, 16, 8), {0.2f, 0.7f, 0.3f}, glm::vec3(0.0f));
             return s;
         }},
        {"depth range 1e6",
         [] {
             Scene s;
             addObject(s, "near", makeSphere(1.0f, 16, 8), {0.2f, 0.7f, 0.3f}, glm::vec3(0.0f));
             addObject(s, "far", makeBox(glm::vec3(1e4f)), {0.7f, 0.2f, 0.3f}, glm::vec3(0.0f, 0.0f, -1e6f));
             return s;
         }},
        {"an empty scene", [] { return Scene{}; }},
    };
    for (const StyleDecl& style : styleDecls()) {
        gpu::ShaderLibrary shaders(shaderRoot());
        render::Renderer renderer(shaders);
        renderer.setTargetSharing(false); // every target is checked after the frame
        for (const Case& c : cases) {
            Scene scene = c.make();
            scene.stylization.style = style.name;
            expectFinite(renderer, shaders, scene, 48, 27, 1.0f, c.what);
        }
    }
}

// Precision loss (docs/performance.md, "Target precision"): against 32-bit float targets at the same render
// scale, the declared formats stay above 45 dB and 8-bit 0..1 targets above 40 dB on the demo, for every
// style; and a control value near 0 (1e-3) survives the signed 16-bit float control maps.
TEST_F(ExtremesMatrix, PrecisionLossOfTheDefaultsIsBounded) {
    for (const StyleDecl& style : styleDecls()) {
        gpu::ShaderLibrary shaders(shaderRoot());
        render::Renderer renderer(shaders);
        Scene scene = demoIn(style.name);
        const int w = 160, h = 90;
        ViewCamera cam = framedView(scene, w, h);
        auto outputAt = [&](TargetPrecision p) {
            RenderQuality q;
            q.precision = p;
            renderer.setQuality(q);
            renderer.render(scene, cam, {w, h}, 1.0f);
            renderer.render(scene, cam, {w, h}, 1.0f);
            return renderer.readTarget("output");
        };
        const Image full = outputAt(TargetPrecision::Full);
        const double declared = psnr(outputAt(TargetPrecision::Declared), full);
        const double low = psnr(outputAt(TargetPrecision::Low), full);
        std::printf("%s: declared %.2f dB, 8-bit %.2f dB against 32-bit float\n", style.name.c_str(),
                    declared, low);
        EXPECT_GE(declared, 45.0) << style.name;
        EXPECT_GE(low, 40.0) << style.name;

        // Near 0: every control at 1e-3 (16-bit float: a step of 2^-21 there; 8 bits would give 0 or 1/255).
        scene.stylization.controls.offset.fill(1e-3f);
        outputAt(TargetPrecision::Declared);
        Image ctrl = renderer.readTarget("pigmentCtrl");
        Image colour = renderer.readTarget("colour");
        size_t covered = 0;
        for (int y = 0; y < ctrl.height; ++y)
            for (int x = 0; x < ctrl.width; ++x) {
                if (colour.at(x, y, 3) < 1.0f) continue; // painted objects only
                ++covered;
                EXPECT_NEAR(ctrl.at(x, y, 2), 1e-3f, 1e-6f) << style.name << " at " << x << "," << y;
                if (::testing::Test::HasFailure()) return;
            }
        EXPECT_GT(covered, 100u) << style.name;
    }
}
