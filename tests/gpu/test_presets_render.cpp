// Every shipped style preset loads without warnings and renders (no NaN/Inf), and the watercolor presets
// look different from each other.
#include "gpu_fixture.h"
#include "io/image.h"
#include "io/preset/preset_file.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "style/style.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

using namespace easel;
using namespace easel::testing;

class ShippedPresets : public GpuTest {};

// The least mean absolute difference (0..1 per channel) between two material preset thumbnails.
constexpr double kMinThumbnailDifference = 0.01;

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
    EXPECT_GE(count, 9); // eight watercolor techniques and the framework alone
    ASSERT_GE(watercolor.size(), 8u);
    for (size_t a = 0; a < watercolor.size(); ++a)
        for (size_t b = a + 1; b < watercolor.size(); ++b)
            EXPECT_GT(meanAbsDifference(watercolor[a].second, watercolor[b].second), 0.005)
                << watercolor[a].first << " vs " << watercolor[b].first;
}

// Material preset thumbnails (the app renders makeMaterialPreviewScene at 100 x 100 with two frames) show
// each preset's character: every pair of shipped presets differs visibly under the default watercolor
// style, and so does every pair of the shipped thumbnail PNGs beside them.
TEST_F(ShippedPresets, MaterialPresetThumbnailsDifferPairwise) {
    gpu::ShaderLibrary shaders(shaderRoot());
    std::vector<std::pair<std::string, Image>> thumbs, shipped;
    for (const auto& entry : std::filesystem::directory_iterator(shippedPresetFolder(PresetType::Material))) {
        if (entry.path().extension() != ".json") continue;
        Material m;
        std::vector<Texture> textures;
        PresetApplyResult r = applyMaterialPresetFile(entry.path().string(), m, textures);
        ASSERT_TRUE(r.ok) << r.error;
        const Scene scene = makeMaterialPreviewScene(Stylization{}, m);
        const auto cam = firstSceneCamera(scene, 100, 100);
        ASSERT_TRUE(cam.has_value());
        render::Renderer renderer(shaders);
        for (int i = 0; i < 2; ++i) renderer.render(scene, *cam, {100, 100});
        ASSERT_TRUE(shaders.diagnostics().empty()) << shaders.diagnostics().front().log;
        Image out = renderer.readTarget("output");
        ASSERT_TRUE(allFinite(out)) << entry.path();
        const std::string png = presetThumbnailPath(entry.path().string());
        ASSERT_TRUE(std::filesystem::exists(png)) << "no thumbnail beside " << entry.path();
        shipped.emplace_back(entry.path().stem().string(), readImage(png));
        thumbs.emplace_back(entry.path().stem().string(), out);
    }
    ASSERT_GE(thumbs.size(), 7u);
    for (const auto* set : {&thumbs, &shipped}) {
        double closest = 1.0;
        std::string closestPair;
        for (size_t a = 0; a < set->size(); ++a)
            for (size_t b = a + 1; b < set->size(); ++b) {
                const auto &x = (*set)[a], &y = (*set)[b];
                const double d = meanAbsDifference(x.second, y.second);
                if (d < closest) closest = d, closestPair = x.first + " vs " + y.first;
                EXPECT_GT(d, kMinThumbnailDifference)
                    << x.first << " vs " << y.first << (set == &shipped ? " (shipped PNGs)" : " (rendered)");
            }
        std::printf("closest pair of %s material thumbnails: %s, mean abs difference %.4f\n",
                    set == &shipped ? "shipped" : "rendered", closestPair.c_str(), closest);
    }
}

namespace {

// The demo scene with a shipped preset applied (no painted values): its output and a few targets.
struct PresetFrame {
    Image output, colour, bleeding, stylization;
    glm::vec3 paper{1.0f};
};

PresetFrame renderPreset(render::Renderer& renderer, gpu::ShaderLibrary& shaders, const std::string& id,
                         int w, int h) {
    Scene scene = makeDemoScene();
    PresetApplyResult r =
        applyStylePresetFile(shippedPresetFolder(PresetType::Style) + "/" + id + ".json", scene.stylization);
    EXPECT_TRUE(r.ok) << r.error;
    renderer.invalidateScene();
    renderer.render(scene, framedView(scene, w, h), {w, h});
    EXPECT_TRUE(shaders.diagnostics().empty()) << shaders.diagnostics().front().log;
    PresetFrame f;
    f.output = renderer.readTarget("output");
    f.colour = renderer.readTarget("colour");
    f.bleeding = renderer.readTarget("bleeding");
    f.stylization = renderer.readTarget("stylization");
    if (const ParamDecl* d = frameworkDecl().params.find("substrateColor"))
        f.paper = paramColor(scene.stylization.params, *d);
    return f;
}

// Share of the covered pixels (colour alpha > 0.5) whose stylized colour is within 0.05 of the paper.
double paperShareOnObjects(const PresetFrame& f) {
    int n = 0, paper = 0;
    for (int y = 0; y < f.colour.height; ++y)
        for (int x = 0; x < f.colour.width; ++x) {
            if (f.colour.at(x, y, 3) <= 0.5f) continue;
            ++n;
            paper += glm::length(glm::vec3(pixel(f.stylization, x, y)) - f.paper) < 0.05f;
        }
    return n ? static_cast<double>(paper) / n : 0.0;
}

} // namespace

TEST_F(ShippedPresets, WetOnWetBleedsOnAnUnpaintedScene) {
    gpu::ShaderLibrary shaders(shaderRoot());
    render::Renderer renderer(shaders);
    PresetFrame wet = renderPreset(renderer, shaders, "wet-on-wet", 160, 90);
    PresetFrame def = renderPreset(renderer, shaders, "watercolor-default", 160, 90);
    auto bleedStats = [](const PresetFrame& f, float& maxMask) {
        int n = 0;
        maxMask = 0.0f;
        for (int y = 0; y < f.bleeding.height; ++y)
            for (int x = 0; x < f.bleeding.width; ++x) {
                maxMask = std::max(maxMask, f.bleeding.at(x, y, 3));
                n += f.bleeding.at(x, y, 3) > 0.05f;
            }
        return n;
    };
    float wetMax = 0.0f, defMax = 0.0f;
    int wetPixels = bleedStats(wet, wetMax), defPixels = bleedStats(def, defMax);
    std::printf("wet on wet: bleed mask max %.2f over %d pixels; default %.2f over %d\n", wetMax, wetPixels,
                defMax, defPixels);
    EXPECT_GT(wetMax, 0.3f);
    EXPECT_GT(wetPixels, 160 * 90 / 20);
    EXPECT_EQ(defPixels, 0);
}

TEST_F(ShippedPresets, DryBrushShowsPaperOnObjects) {
    gpu::ShaderLibrary shaders(shaderRoot());
    render::Renderer renderer(shaders);
    double dry = paperShareOnObjects(renderPreset(renderer, shaders, "dry-brush", 160, 90));
    double def = paperShareOnObjects(renderPreset(renderer, shaders, "watercolor-default", 160, 90));
    std::printf("paper on objects: dry brush %.1f%%, default %.1f%%\n", 100 * dry, 100 * def);
    EXPECT_GT(dry, 0.08);
    EXPECT_GT(dry, 4.0 * def);
}
