// Extremes of the framework: 1x1 and 4096x4096 targets, render scale 0.25 and 2: no NaN/Inf anywhere.
#include "gpu_fixture.h"
#include "render_helpers.h"
#include "scene/primitives.h"

using namespace easel;
using namespace easel::testing;

class FrameworkExtremes : public GpuTest {};

TEST_F(FrameworkExtremes, TargetSizesAndScales) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "framework";
    gpu::ShaderLibrary shaders(shaderRoot());
    render::Renderer renderer(shaders);
    renderer.setTargetSharing(false); // every target is read after the frame
    struct Case {
        int w, h;
        float scale;
    };
    for (Case c : {Case{1, 1, 1.0f}, Case{1, 1, 0.25f}, Case{3, 2, 2.0f}, Case{64, 36, 0.25f},
                   Case{64, 36, 2.0f}, Case{4096, 4096, 1.0f}}) {
        ViewCamera cam = framedView(scene, c.w, c.h);
        renderer.render(scene, cam, {c.w, c.h}, c.scale);
        ASSERT_TRUE(shaders.diagnostics().empty());
        for (const auto& t : renderer.graph().targets()) {
            if (c.w >= 4096 && t.name != "output" && t.name != "stylization")
                continue; // keep read-back small
            Image img = renderer.readTarget(t.name);
            EXPECT_TRUE(allFinite(img)) << t.name << " at " << c.w << "x" << c.h << " scale " << c.scale;
            int expectW = t.extent.width;
            EXPECT_EQ(img.width, expectW);
        }
        auto out = renderer.graph().target("output");
        ASSERT_NE(out, nullptr);
        EXPECT_EQ(out->width(), c.w);
        EXPECT_EQ(out->height(), c.h);
        EXPECT_EQ(renderer.graph().target("colour")->width(),
                  std::max(1, static_cast<int>(std::lround(c.w * c.scale))));
    }
}
