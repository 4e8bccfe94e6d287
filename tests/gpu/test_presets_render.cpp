// Every shipped style preset loads without warnings and renders (no NaN/Inf), and the watercolor presets
// look different from each other.
#include "gpu_fixture.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "io/preset_file.h"

#include <filesystem>

using namespace easel;
using namespace easel::testing;

class ShippedPresets : public GpuTest {};

TEST_F(ShippedPresets, LoadWithoutWarningsRenderAndDiffer) {
    gpu::ShaderLibrary shaders(shaderRoot());
    render::Renderer renderer(shaders);
    std::vector<std::pair<std::string, Image>> watercolor;
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(shippedPresetFolder(PresetType::Style))) {
        if (entry.path().extension() != ".json") continue;
        ++count;
        Scene scene = makeDemoScene();
        PresetApplyResult r = applyStylePresetFile(entry.path().string(), scene.stylization);
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_TRUE(r.warnings.empty()) << entry.path() << ": " << r.warnings.front();
        renderer.render(scene, framedView(scene, 96, 54), {96, 54});
        ASSERT_TRUE(shaders.diagnostics().empty()) << shaders.diagnostics().front().log;
        Image out = renderer.readTarget("output");
        EXPECT_TRUE(allFinite(out)) << entry.path();
        EXPECT_TRUE(std::filesystem::exists(presetThumbnailPath(entry.path().string())))
            << "no thumbnail beside " << entry.path();
        if (scene.stylization.style == "watercolor")
            watercolor.emplace_back(entry.path().stem().string(), out);
    }
    EXPECT_GE(count, 6);
    ASSERT_GE(watercolor.size(), 5u);
    for (size_t a = 0; a < watercolor.size(); ++a)
        for (size_t b = a + 1; b < watercolor.size(); ++b) {
            double diff = 0.0;
            const auto& pa = watercolor[a].second.pixels;
            const auto& pb = watercolor[b].second.pixels;
            for (size_t i = 0; i < pa.size(); ++i) diff += std::abs(pa[i] - pb[i]);
            EXPECT_GT(diff / static_cast<double>(pa.size()), 0.005)
                << watercolor[a].first << " vs " << watercolor[b].first;
        }
}
