// Quality settings: target formats per precision, the cost-knob declarations of every style, and the
// quality-level files (round trip and errors that name the field).
#include "style/quality.h"
#include "style/quality_lights.h"
#include "style/style.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace easel;

namespace {

const TargetDecl& frameworkTarget(const std::string& name) {
    for (const auto& t : frameworkDecl().targets)
        if (t.name == name) return t;
    throw std::runtime_error("no framework target " + name);
}

} // namespace

TEST(Quality, PrecisionMapsTargetFormats) {
    const TargetDecl& stylization = frameworkTarget("stylization"); // RGBA16F, 0..1
    const TargetDecl& control = frameworkTarget("pigmentCtrl");     // RGBA16F, signed
    const TargetDecl& colour = frameworkTarget("colour");           // RGBA8
    const TargetDecl& linearDepth = frameworkTarget("linearDepth"); // RG16F
    const TargetDecl& depth = frameworkTarget("depth");
    EXPECT_EQ(targetFormatFor(stylization, TargetPrecision::Declared), TargetFormat::RGBA16F);
    EXPECT_EQ(targetFormatFor(stylization, TargetPrecision::Low), TargetFormat::RGBA8);
    EXPECT_EQ(targetFormatFor(control, TargetPrecision::Low), TargetFormat::RGBA16F); // never 8-bit
    EXPECT_EQ(targetFormatFor(colour, TargetPrecision::Half), TargetFormat::RGBA16F);
    EXPECT_EQ(targetFormatFor(colour, TargetPrecision::Full), TargetFormat::RGBA32F);
    EXPECT_EQ(targetFormatFor(linearDepth, TargetPrecision::Half), TargetFormat::RG16F);
    EXPECT_EQ(targetFormatFor(linearDepth, TargetPrecision::Full), TargetFormat::RGBA32F);
    for (auto p :
         {TargetPrecision::Declared, TargetPrecision::Low, TargetPrecision::Half, TargetPrecision::Full})
        EXPECT_EQ(targetFormatFor(depth, p), TargetFormat::Depth32F);
}

TEST(Quality, SignedAndDepthTargetsAreUnbounded) {
    // 8 bits would clip negative controls and depth: every style must mark them (TargetDecl::unbounded).
    for (const auto& t : frameworkDecl().targets) {
        bool signedOrDepth = t.description.find("signed") != std::string::npos ||
                             t.format == TargetFormat::Depth32F || t.format == TargetFormat::RG16F;
        if (signedOrDepth) {
            EXPECT_TRUE(t.unbounded) << t.name;
        }
    }
    for (const char* name : {"stylization", "colour", "output", "substrate"})
        EXPECT_FALSE(frameworkTarget(name).unbounded) << name;
}

TEST(Quality, CostKnobLaddersAreCheapestFirstAndInRange) {
    size_t knobs = 0;
    auto check = [&](const ParamDecl& d, const std::string& owner) {
        if (d.ladder.empty()) return;
        ++knobs;
        EXPECT_TRUE(d.type == ParamType::Float || d.type == ParamType::Int) << owner << "." << d.name;
        EXPECT_GE(d.ladder.size(), 2u) << owner << "." << d.name;
        for (size_t i = 0; i < d.ladder.size(); ++i) {
            EXPECT_GE(d.ladder[i], d.hardMin) << owner << "." << d.name;
            EXPECT_LE(d.ladder[i], d.hardMax) << owner << "." << d.name;
            if (i) {
                EXPECT_GT(d.ladder[i], d.ladder[i - 1]) << owner << "." << d.name;
            }
        }
    };
    for (const auto& d : frameworkDecl().params.decls()) check(d, "framework");
    for (const auto& s : styleDecls())
        for (const auto& d : s.params.decls()) check(d, s.name);
    const StyleDecl* wc = findStyle("watercolor");
    ASSERT_NE(wc, nullptr);
    EXPECT_FALSE(wc->params.find("bleedingRadius")->ladder.empty());
    EXPECT_GE(knobs, 3u);
}

TEST(Quality, LevelsRoundTrip) {
    QualityLevels q;
    q.style = "watercolor";
    q.measuredOn = "demo 960x540";
    QualityLevel l;
    l.name = "Preview";
    l.settings.renderScale = 0.75f;
    l.settings.precision = TargetPrecision::Low;
    l.settings.antiAliasing = AntiAliasingMode::Fast;
    l.settings.shadowMapSize = 512;
    l.settings.maxLights = 2;
    l.ms = 55.25;
    l.psnrDb = 32.5;
    l.ssim = 0.97;
    q.levels.push_back(l);
    QualityLevels back = parseQualityLevels(qualityLevelsToJson(q), "test.json");
    EXPECT_EQ(back.style, "watercolor");
    ASSERT_EQ(back.levels.size(), 1u);
    EXPECT_EQ(back.levels[0].settings, l.settings);
    EXPECT_NEAR(back.levels[0].ms, 55.3, 1e-9); // rounded to 0.1 ms
    EXPECT_NEAR(back.levels[0].psnrDb, 32.5, 1e-9);
    ASSERT_NE(back.find("preview"), nullptr); // case-insensitive
    EXPECT_EQ(back.find("Final"), nullptr);
}

TEST(Quality, LevelErrorsNameTheField) {
    auto error = [](const std::string& text) {
        try {
            parseQualityLevels(text, "q.json");
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(error("[1]"), "q.json: not a JSON object");
    EXPECT_EQ(error("{}"), "q.json: 'levels' must be an array");
    const std::string good = R"("name":"Draft","renderScale":0.5,"precision":"8bit","antiAliasing":"off",)"
                             R"("shadowMapSize":512,"maxLights":4,"ms":1,"psnrDb":20,"ssim":0.9)";
    EXPECT_EQ(error("{\"levels\":[{" + good + "}]}"), "(no error)");
    std::string badScale = good;
    badScale.replace(badScale.find("0.5"), 3, "3.0");
    EXPECT_NE(error("{\"levels\":[{" + badScale + "}]}").find("levels[0].renderScale must be from"),
              std::string::npos);
    std::string badAa = good;
    badAa.replace(badAa.find("\"off\""), 5, "\"some\"");
    EXPECT_EQ(error("{\"levels\":[{" + badAa + "}]}"),
              "q.json: levels[0].antiAliasing must be off, fast or full");
}

TEST(Quality, ALevelNeverDropsTheScenesLights) {
    RenderQuality q;
    q.maxLights = 1;
    EXPECT_EQ(withSceneLights(q, 3).maxLights, 3);
    EXPECT_EQ(withSceneLights(q, 0).maxLights, 1);
    q.maxLights = 8;
    EXPECT_EQ(withSceneLights(q, 3).maxLights, 8);
    EXPECT_EQ(withSceneLights(q, 40).maxLights, 16); // the renderer's limit
}
