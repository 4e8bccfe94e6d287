#include "io/atomic_file.h"
#include "io/image.h"
#include "io/preset/preset_file.h"
#include "io/scene_io.h"
#include "scene/primitives.h"
#include "style/material_decl.h"
#include "style/style.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

using namespace easel;
namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeFile(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

bool anyContains(const std::vector<std::string>& v, const std::string& a, const std::string& b = "") {
    return std::any_of(v.begin(), v.end(), [&](const std::string& s) {
        return s.find(a) != std::string::npos && (b.empty() || s.find(b) != std::string::npos);
    });
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += x + "\n";
    return s;
}

class PresetFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("easel-presets-" + std::to_string(::getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;

    // A minimal watercolor preset with one extra entry spliced into "params".
    std::string styleWith(const std::string& paramsBody, const std::string& extraTop = "") {
        return "{\"name\": \"T\", \"style\": \"watercolor\"" + extraTop + ", \"params\": {" + paramsBody +
               "}}";
    }
};

const StyleDecl& watercolor() {
    return *findStyle("watercolor");
}

std::vector<const ParamDecl*> allStyleDecls(const StyleDecl& s) {
    std::vector<const ParamDecl*> v;
    for (const auto& d : frameworkDecl().params.decls()) v.push_back(&d);
    for (const auto& d : s.params.decls()) v.push_back(&d);
    return v;
}

// A stylization in which every declared value differs from its default.
Stylization everythingChanged() {
    Stylization st;
    st.style = "watercolor";
    for (const ParamDecl* d : allStyleDecls(watercolor())) {
        switch (d->type) {
        case ParamType::Float:
            st.params[d->name] = d->softMin + (d->softMax - d->softMin) * 0.37;
            break;
        case ParamType::Int:
            st.params[d->name] = std::round(d->hardMin + (d->hardMax - d->hardMin) * 0.37);
            break;
        case ParamType::Bool:
            st.params[d->name] = !std::get<bool>(d->defaultValue);
            break;
        case ParamType::Color:
            st.params[d->name] = glm::vec3(0.1f, 0.25f, 0.7f);
            break;
        case ParamType::Enum:
            st.params[d->name] = d->options.back();
            break;
        case ParamType::String:
            break; // a substrate file is tested on its own
        }
    }
    return st;
}

void writeTestPng(const fs::path& p, float v) {
    Image img;
    img.width = img.height = 4;
    img.channels = 3;
    img.pixels.assign(4 * 4 * 3, v);
    writeImage(p.string(), img);
}

} // namespace

// ---- shipped presets ---------------------------------------------------------------------------------

TEST(ShippedPresets, StylePresetsLoadWithoutWarningsAndAreComplete) {
    const fs::path folder = shippedPresetFolder(PresetType::Style);
    int watercolorCount = 0, frameworkCount = 0;
    std::vector<ParamValues> watercolorLooks;
    for (const auto& f : fs::directory_iterator(folder)) {
        if (f.path().extension() != ".json") continue;
        SCOPED_TRACE(f.path().string());
        auto r = loadStylePreset(f.path().string());
        ASSERT_TRUE(r.ok()) << r.error;
        EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
        EXPECT_FALSE(r.preset->name.empty());
        // Every declared parameter of the framework and the style is written in the file.
        auto raw = nlohmann::json::parse(readFile(f.path()));
        const StyleDecl* style = findStyle(r.preset->style);
        ASSERT_NE(style, nullptr);
        for (const ParamDecl* d : allStyleDecls(*style)) {
            bool found = false;
            for (const char* section : {"params", "substrate", "colour"})
                found = found || (raw.contains(section) && raw[section].contains(d->name));
            EXPECT_TRUE(found) << d->name << " missing";
        }
        if (r.preset->style == "watercolor") {
            ++watercolorCount;
            watercolorLooks.push_back(r.preset->params);
        }
        if (r.preset->style == "framework") ++frameworkCount;
    }
    EXPECT_GE(watercolorCount, 5);
    EXPECT_GE(frameworkCount, 1);
    for (size_t i = 0; i < watercolorLooks.size(); ++i)
        for (size_t j = i + 1; j < watercolorLooks.size(); ++j)
            EXPECT_NE(watercolorLooks[i], watercolorLooks[j])
                << "two shipped watercolor presets are identical";
}

TEST(ShippedPresets, MaterialPresetsLoadWithoutWarnings) {
    int painterly = 0, proxies = 0;
    for (const auto& f : fs::directory_iterator(shippedPresetFolder(PresetType::Material))) {
        if (f.path().extension() != ".json") continue;
        SCOPED_TRACE(f.path().string());
        auto r = loadMaterialPreset(f.path().string());
        ASSERT_TRUE(r.ok()) << r.error;
        EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
        auto raw = nlohmann::json::parse(readFile(f.path()));
        for (const auto& d : materialParams(r.preset->kind).decls())
            EXPECT_TRUE(raw["params"].contains(d.name)) << d.name << " missing";
        (r.preset->kind == MaterialKind::Proxy ? proxies : painterly)++;
    }
    EXPECT_GE(painterly, 4);
    EXPECT_GE(proxies, 1);
}

TEST(ShippedPresets, GlossyUsesBlinnAndLensIsAProxy) {
    auto glossy = loadMaterialPreset(shippedPresetFolder(PresetType::Material) + "/glossy.json");
    ASSERT_TRUE(glossy.ok()) << glossy.error;
    Material m;
    std::vector<Texture> tex;
    applyMaterialPreset(*glossy.preset, m, tex);
    Scene s;
    auto d = materialDefines(m, s);
    EXPECT_NE(std::find(d.begin(), d.end(), "SPECULAR_BLINN"), d.end());
    auto lens = loadMaterialPreset(shippedPresetFolder(PresetType::Material) + "/feathered-lens.json");
    ASSERT_TRUE(lens.ok()) << lens.error;
    EXPECT_EQ(lens.preset->kind, MaterialKind::Proxy);
}

// ---- style presets: warnings and errors -------------------------------------------------------------

TEST_F(PresetFiles, StyleUnknownKeysWarnByName) {
    const fs::path p = dir / "unknown.json";
    writeFile(p, styleWith("\"bleedingRadius\": 12, \"fooBar\": 1", ", \"author\": \"me\""));
    auto r = loadStylePreset(p.string());
    ASSERT_TRUE(r.ok()) << r.error;
    // All unknown keys of the file make one warning, in file order.
    ASSERT_EQ(r.warnings.size(), 1u) << joined(r.warnings);
    EXPECT_EQ(r.warnings[0], p.string() + ": unknown keys ignored: author, params.fooBar");
    EXPECT_EQ(std::get<double>(r.preset->params.at("bleedingRadius")), 12.0);
    // Missing keys take their defaults; the preset is complete.
    EXPECT_EQ(r.preset->params.size(), allStyleDecls(watercolor()).size());
    EXPECT_EQ(std::get<double>(r.preset->params.at("pigmentDensity")), 5.0);
}

TEST_F(PresetFiles, StyleOutOfRangeIsClampedWithWarning) {
    const fs::path p = dir / "range.json";
    writeFile(p,
              "{\"style\": \"watercolor\", \"params\": {\"bleedingRadius\": 500, \"edgeDarkeningWidth\": -3,"
              " \"gapsOverlapsWidth\": 2.5}, \"substrate\": {\"substrateColor\": [2, 0.5, -1]},"
              " \"colour\": {\"saturation\": 11}}");
    auto r = loadStylePreset(p.string());
    ASSERT_TRUE(r.ok()) << r.error;
    const auto& v = r.preset->params;
    EXPECT_EQ(std::get<double>(v.at("bleedingRadius")), 40.0);
    EXPECT_EQ(std::get<double>(v.at("edgeDarkeningWidth")), 1.0);
    EXPECT_EQ(std::get<double>(v.at("gapsOverlapsWidth")), 2.5); // in range: untouched
    EXPECT_EQ(std::get<glm::vec3>(v.at("substrateColor")), glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_EQ(std::get<double>(v.at("saturation")), 10.0);
    EXPECT_EQ(r.warnings.size(), 4u) << joined(r.warnings);
    EXPECT_TRUE(anyContains(r.warnings, p.string(), "params.bleedingRadius"));
    EXPECT_TRUE(anyContains(r.warnings, "params.bleedingRadius", "clamped to 40"));
    EXPECT_TRUE(anyContains(r.warnings, "params.edgeDarkeningWidth", "clamped"));
    EXPECT_TRUE(anyContains(r.warnings, "substrate.substrateColor", "clamped"));
    EXPECT_TRUE(anyContains(r.warnings, "colour.saturation", "clamped"));
    // The name defaults to the file stem.
    EXPECT_EQ(r.preset->name, "range");
}

TEST_F(PresetFiles, StyleIntegerRoundedAndMisplacedKeyWarn) {
    const fs::path p = dir / "round.json";
    writeFile(p, styleWith("\"bleedingRadius\": 10.6, \"substrateScale\": 2"));
    auto r = loadStylePreset(p.string());
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(std::get<double>(r.preset->params.at("bleedingRadius")), 11.0);
    EXPECT_EQ(std::get<double>(r.preset->params.at("substrateScale")), 2.0);
    EXPECT_TRUE(anyContains(r.warnings, "params.bleedingRadius", "rounded")) << joined(r.warnings);
    EXPECT_TRUE(anyContains(r.warnings, "params.substrateScale", "substrate")) << joined(r.warnings);
}

TEST_F(PresetFiles, StyleWrongTypesAreRefusedNamingFileAndField) {
    struct Case {
        std::string text, field, problem;
    };
    const std::vector<Case> cases = {
        {styleWith("\"pigmentDensity\": 3, \"bleedingRadius\": \"ten\""), "params.bleedingRadius",
         "expected a number"},
        {styleWith("\"antiAliasing\": 1"), "params.antiAliasing", "expected true or false"},
        {"{\"style\": \"watercolor\", \"substrate\": {\"substrateColor\": [1, 1]}}",
         "substrate.substrateColor", "colour"},
        {"{\"style\": \"watercolor\", \"substrate\": {\"substrateTexture\": 3}}",
         "substrate.substrateTexture", "expected a string"},
        {"{\"style\": \"watercolor\", \"params\": [1, 2]}", "params", "expected an object"},
        {"{\"style\": 7}", "style", "expected a string"},
        {"{\"style\": \"oil-on-velvet\"}", "style", "unknown style"},
        {"{\"params\": {}}", "style", "missing"},
        {"{\"style\": \"watercolor\", \"name\": 5}", "name", "expected a string"},
        {"[1, 2, 3]", "", "top level"},
        {"{\"style\": \"watercolor\", ", "", "not valid JSON"},
    };
    int i = 0;
    for (const auto& c : cases) {
        const fs::path p = dir / ("bad" + std::to_string(i++) + ".json");
        writeFile(p, c.text);
        auto r = loadStylePreset(p.string());
        EXPECT_FALSE(r.ok()) << c.text;
        EXPECT_NE(r.error.find(p.string()), std::string::npos) << r.error;
        if (!c.field.empty()) {
            EXPECT_NE(r.error.find(c.field + ":"), std::string::npos) << r.error;
        }
        EXPECT_NE(r.error.find(c.problem), std::string::npos) << r.error;
        EXPECT_TRUE(r.warnings.empty());

        // Applying a refused file changes nothing.
        Stylization st = everythingChanged();
        const Stylization before = st;
        auto a = applyStylePresetFile(p.string(), st);
        EXPECT_FALSE(a.ok);
        EXPECT_EQ(a.error, r.error);
        EXPECT_EQ(st.style, before.style);
        EXPECT_EQ(st.params, before.params);
    }
    auto missing = loadStylePreset((dir / "nope.json").string());
    EXPECT_FALSE(missing.ok());
    EXPECT_NE(missing.error.find("nope.json"), std::string::npos);
}

// ---- style presets: save, load, apply ---------------------------------------------------------------

TEST_F(PresetFiles, StyleRoundTrip) {
    StylePreset p = stylePresetFromStylization(everythingChanged(), "Everything changed");
    p.description = "every value off its default";
    EXPECT_EQ(p.params.size(), allStyleDecls(watercolor()).size());
    const fs::path file = dir / "everything.json";
    saveStylePreset(p, file.string());
    auto r = loadStylePreset(file.string());
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
    EXPECT_EQ(*r.preset, p);
    // Saving what was loaded gives the same bytes.
    const fs::path again = dir / "again.json";
    saveStylePreset(*r.preset, again.string());
    EXPECT_EQ(readFile(again), readFile(file));

    // Applying reproduces the stylization; saving the stylization gives the preset back.
    Stylization st;
    st.style = "framework";
    st.params["someOtherStylesValue"] = 3.0;
    auto w = applyStylePreset(*r.preset, st);
    EXPECT_TRUE(w.empty()) << joined(w);
    EXPECT_EQ(st.style, "watercolor");
    EXPECT_EQ(st.params, everythingChanged().params);
    EXPECT_EQ(stylePresetFromStylization(st, p.name).params, p.params);
}

TEST_F(PresetFiles, StyleApplyKeepsOnlyNonDefaults) {
    auto r = loadStylePreset(shippedPresetFolder(PresetType::Style) + "/watercolor-default.json");
    ASSERT_TRUE(r.ok()) << r.error;
    Stylization st = everythingChanged();
    st.style = "framework";
    applyStylePreset(*r.preset, st);
    EXPECT_EQ(st.style, "watercolor");
    EXPECT_TRUE(st.params.empty());
}

TEST_F(PresetFiles, SubstrateFileRelativeToPresetAndFallback) {
    // A paper inside the preset's folder is named relative to it (one outside is copied beside the preset:
    // test_preset_limits.cpp).
    const fs::path paper = dir / "styles" / "papers" / "cold.png";
    fs::create_directories(paper.parent_path());
    writeTestPng(paper, 0.5f);
    StylePreset p = stylePresetFromStylization(Stylization{}, "Cold press");
    p.params["substrateTexture"] = paper.string();
    const fs::path file = dir / "styles" / "cold.json";
    saveStylePreset(p, file.string());
    auto raw = nlohmann::json::parse(readFile(file));
    EXPECT_EQ(raw["substrate"]["substrateTexture"], "papers/cold.png");
    auto r = loadStylePreset(file.string());
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(std::get<std::string>(r.preset->params.at("substrateTexture")),
              paper.lexically_normal().string());
    Stylization st;
    EXPECT_TRUE(applyStylePreset(*r.preset, st).empty());
    EXPECT_EQ(std::get<std::string>(st.params.at("substrateTexture")), paper.lexically_normal().string());

    // The file disappears: loading still works, applying falls back to the procedural paper with a warning.
    fs::remove(paper);
    auto a = applyStylePresetFile(file.string(), st);
    ASSERT_TRUE(a.ok) << a.error;
    EXPECT_TRUE(anyContains(a.warnings, "cold.png", "procedural")) << joined(a.warnings);
    EXPECT_EQ(st.params.count("substrateTexture"), 0u);
}

TEST_F(PresetFiles, StyleSaveIsAtomic) {
    const fs::path file = dir / "look.json";
    StylePreset a = stylePresetFromStylization(Stylization{}, "Look");
    saveStylePreset(a, file.string());
    const std::string before = readFile(file);
    StylePreset b = stylePresetFromStylization(everythingChanged(), "Look");
    simulateAtomicWriteFailureOnce();
    EXPECT_THROW(saveStylePreset(b, file.string()), std::runtime_error);
    EXPECT_EQ(readFile(file), before);
    size_t files = 0;
    for ([[maybe_unused]] const auto& f : fs::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, 1u) << "a temporary file was left behind";
    saveStylePreset(b, file.string()); // and the next save works
    EXPECT_NE(readFile(file), before);
}

// ---- material presets ------------------------------------------------------------------------------

TEST_F(PresetFiles, MaterialWarningsAndClamping) {
    const fs::path p = dir / "m.json";
    writeFile(p, R"({"kind": "painterly", "shininess": 3,
      "params": {"bumpDepth": 12, "specularModel": "phong", "glitter": 1, "cangiante": 0.5},
      "noise": {"pigment.density": {"enabled": true, "space": "world", "scale": 2000, "wobble": 1},
                "pigment.sparkle": {"enabled": true}},
      "textures": {"cookie": "x.png", "albedo": "missing.png"}})");
    auto r = loadMaterialPreset(p.string());
    ASSERT_TRUE(r.ok()) << r.error;
    const auto& w = r.warnings;
    ASSERT_EQ(w.size(), 5u) << joined(w);
    EXPECT_EQ(w[0], p.string() +
                        ": unknown keys ignored: shininess, params.glitter, noise.pigment.density.wobble, "
                        "noise.pigment.sparkle, textures.cookie");
    EXPECT_TRUE(anyContains(w, "params.bumpDepth", "clamped to 5")) << joined(w);
    EXPECT_TRUE(anyContains(w, "params.specularModel", "phong")) << joined(w);
    EXPECT_TRUE(anyContains(w, "noise.pigment.density.scale", "clamped")) << joined(w);
    EXPECT_TRUE(anyContains(w, p.string() + ": textures.albedo", "not found")) << joined(w);
    const MaterialPreset& m = *r.preset;
    EXPECT_EQ(std::get<double>(m.params.at("bumpDepth")), 5.0);
    EXPECT_EQ(std::get<std::string>(m.params.at("specularModel")), "none");
    EXPECT_EQ(std::get<double>(m.params.at("cangiante")), 0.5);
    const NoiseFx& n = m.noise[2];
    EXPECT_TRUE(n.enabled);
    EXPECT_EQ(n.space, NoiseSpace::World);
    EXPECT_EQ(n.scale, 1000.0f);
    EXPECT_TRUE(m.textures.empty());
}

TEST_F(PresetFiles, MaterialWrongTypesRefusedAndTargetUnchanged) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {R"({"kind": "painterly", "params": {"cangiante": "lots"}})", "params.cangiante"},
        {R"({"kind": "painterly", "noise": {"edge.width": {"enabled": "yes"}}})", "noise.edge.width.enabled"},
        {R"({"kind": "painterly", "noise": {"edge.width": 1}})", "noise.edge.width"},
        {R"({"kind": "painterly", "textures": {"albedo": 4}})", "textures.albedo"},
        {R"({"kind": "metal"})", "kind"},
        {R"({"params": {}})", "kind"},
        {R"({"kind": "proxy", "params": {"feathering": true}})", "params.feathering"},
    };
    int i = 0;
    for (const auto& [text, field] : cases) {
        const fs::path p = dir / ("bad" + std::to_string(i++) + ".json");
        writeFile(p, text);
        Material m;
        m.name = "target";
        m.painterly["cangiante"] = 0.9;
        m.noise[3].enabled = true;
        m.baseColorTexture.texture = 0;
        std::vector<Texture> textures(1);
        const Material before = m;
        auto a = applyMaterialPresetFile(p.string(), m, textures);
        EXPECT_FALSE(a.ok) << text;
        EXPECT_NE(a.error.find(p.string()), std::string::npos) << a.error;
        EXPECT_NE(a.error.find(field + ":"), std::string::npos) << a.error;
        EXPECT_TRUE(m == before) << text;
        EXPECT_EQ(textures.size(), 1u);
    }
}

TEST_F(PresetFiles, MaterialRoundTripWithNoiseAndTexture) {
    const fs::path tex = dir / "tex" / "albedo.png";
    fs::create_directories(tex.parent_path());
    writeTestPng(tex, 0.25f);
    Material src;
    src.name = "clay";
    src.painterly["specularModel"] = std::string("ward");
    src.painterly["specularRollOffU"] = 0.05;
    src.painterly["shadeColor"] = glm::vec3(0.2f, 0.1f, 0.4f);
    src.painterly["flipBackFaces"] = true;
    src.noise[5].enabled = true;
    src.noise[5].space = NoiseSpace::Object;
    src.noise[5].scale = 3.5f;
    src.noise[5].intensity = 0.3f;
    src.noise[5].shift = -0.1f;
    std::vector<Texture> textures(1);
    textures[0].uri = "tex/albedo.png";
    src.baseColorTexture.texture = 0;

    MaterialPreset p = materialPresetFromMaterial(src, textures, "Clay", dir.string());
    ASSERT_EQ(p.textures.count("albedo"), 1u);
    EXPECT_EQ(p.textures.at("albedo").path, tex.lexically_normal().string());
    const fs::path file = dir / "clay.json"; // the texture is inside the preset's folder
    saveMaterialPreset(p, file.string());
    EXPECT_EQ(nlohmann::json::parse(readFile(file))["textures"]["albedo"], "tex/albedo.png");
    auto r = loadMaterialPreset(file.string());
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
    EXPECT_EQ(*r.preset, p);

    // Applying to a fresh material in another scene reproduces the attributes, noise and the texture.
    Material dst;
    dst.name = "target";
    dst.normalTexture.texture = 0; // not in the preset: kept
    std::vector<Texture> other(1);
    other[0].uri = "normal.png";
    auto w = applyMaterialPreset(*r.preset, dst, other);
    EXPECT_TRUE(w.empty()) << joined(w);
    EXPECT_EQ(dst.name, "target");
    EXPECT_EQ(dst.painterly, src.painterly);
    EXPECT_EQ(dst.noise, src.noise);
    EXPECT_EQ(dst.normalTexture.texture, 0);
    ASSERT_EQ(other.size(), 2u);
    EXPECT_EQ(dst.baseColorTexture.texture, 1);
    EXPECT_EQ(other[1].width, 4);
    EXPECT_EQ(other[1].pixels.size(), 4u * 4u * 3u);
    EXPECT_NEAR(other[1].pixels[0], 64, 1);
    // Applying again reuses the loaded texture.
    applyMaterialPreset(*r.preset, dst, other);
    EXPECT_EQ(other.size(), 2u);
}

TEST_F(PresetFiles, MaterialEmbeddedTextureIsWrittenBesideThePreset) {
    const fs::path png = dir / "cookie-src.png";
    writeTestPng(png, 1.0f);
    std::ifstream in(png, std::ios::binary);
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Material lens;
    lens.kind = MaterialKind::Proxy;
    lens.painterly["feathering"] = 4.0;
    std::vector<Texture> textures(1);
    textures[0].encoded = bytes; // embedded: no uri
    lens.cookieTexture.texture = 0;
    MaterialPreset p = materialPresetFromMaterial(lens, textures, "Lens");
    const fs::path file = dir / "lens.json";
    saveMaterialPreset(p, file.string());
    EXPECT_TRUE(fs::exists(dir / "lens-cookie.png"));
    auto r = loadMaterialPreset(file.string());
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
    EXPECT_EQ(r.preset->textures.at("cookie").path, (dir / "lens-cookie.png").lexically_normal().string());
    EXPECT_EQ(readFile(dir / "lens-cookie.png"), std::string(bytes.begin(), bytes.end()));
    EXPECT_EQ(std::get<double>(r.preset->params.at("feathering")), 4.0);
}

TEST_F(PresetFiles, MaterialSaveIsAtomic) {
    const fs::path file = dir / "m.json";
    MaterialPreset a = materialPresetFromMaterial(Material{}, {}, "M");
    saveMaterialPreset(a, file.string());
    const std::string before = readFile(file);
    Material changed;
    changed.painterly["cangiante"] = 0.9;
    simulateAtomicWriteFailureOnce();
    EXPECT_THROW(saveMaterialPreset(materialPresetFromMaterial(changed, {}, "M"), file.string()),
                 std::runtime_error);
    EXPECT_EQ(readFile(file), before);
}

// ---- library -----------------------------------------------------------------------------------------

TEST(PresetIds, FromNames) {
    EXPECT_EQ(presetIdForName("Wet on wet"), "wet-on-wet");
    EXPECT_EQ(presetIdForName("  Ink & Wash!! "), "ink-wash");
    EXPECT_EQ(presetIdForName("dry_brush 2"), "dry_brush-2");
    EXPECT_EQ(presetIdForName("***"), "");
    EXPECT_EQ(presetThumbnailPath("/a/b/wet-on-wet.json"), "/a/b/wet-on-wet.png");
}

TEST(PresetLibraryShipped, ListsAndFilters) {
    PresetLibrary lib(shippedPresetFolder(PresetType::Style), PresetType::Style);
    ASSERT_GE(lib.entries().size(), 6u);
    for (const auto& e : lib.entries()) {
        EXPECT_TRUE(e.error.empty()) << e.path << ": " << e.error;
        EXPECT_EQ(e.warnings, 0u) << e.path;
        EXPECT_EQ(e.thumbnail, presetThumbnailPath(e.path));
    }
    EXPECT_GE(lib.filter("", "watercolor").size(), 5u);
    EXPECT_EQ(lib.filter("", "framework").size(), 1u);
    auto wet = lib.filter("WET");
    ASSERT_EQ(wet.size(), 1u);
    EXPECT_EQ(wet[0].id, "wet-on-wet");
    EXPECT_EQ(wet[0].name, "Wet on wet");
    EXPECT_TRUE(lib.filter("wet", "framework").empty());
    // Sorted by display name.
    for (size_t i = 1; i < lib.entries().size(); ++i) {
        std::string a = lib.entries()[i - 1].name, b = lib.entries()[i].name;
        std::transform(a.begin(), a.end(), a.begin(), ::tolower);
        std::transform(b.begin(), b.end(), b.begin(), ::tolower);
        EXPECT_LE(a, b);
    }
    PresetLibrary mats(shippedPresetFolder(PresetType::Material), PresetType::Material);
    EXPECT_GE(mats.filter("", "proxy").size(), 1u);
    EXPECT_GE(mats.filter("", "painterly").size(), 4u);
}

TEST_F(PresetFiles, LibrarySaveOverwriteRenameDelete) {
    PresetLibrary lib((dir / "styles").string(), PresetType::Style);
    EXPECT_TRUE(lib.entries().empty());
    StylePreset p = stylePresetFromStylization(Stylization{}, "My Look");
    auto s1 = lib.save(p);
    ASSERT_TRUE(s1.ok()) << s1.message;
    EXPECT_EQ(fs::path(s1.path).filename(), "my-look.json");
    ASSERT_EQ(lib.entries().size(), 1u);
    EXPECT_EQ(lib.entries()[0].name, "My Look");
    EXPECT_FALSE(lib.entries()[0].hasThumbnail);

    // Saving again needs confirmation; the file is untouched until then.
    const std::string original = readFile(s1.path);
    StylePreset changed = stylePresetFromStylization(everythingChanged(), "my look");
    auto s2 = lib.save(changed);
    EXPECT_EQ(s2.status, PresetStatus::Exists);
    EXPECT_EQ(readFile(s1.path), original);
    auto s3 = lib.save(changed, true);
    ASSERT_TRUE(s3.ok()) << s3.message;
    EXPECT_NE(readFile(s1.path), original);
    EXPECT_EQ(lib.loadStyle("my-look").preset->params, changed.params);

    EXPECT_EQ(lib.save(stylePresetFromStylization(Stylization{}, "?!")).status, PresetStatus::InvalidName);
    PresetLibrary mats((dir / "materials").string(), PresetType::Material);
    EXPECT_EQ(lib.save(materialPresetFromMaterial(Material{}, {}, "m")).status, PresetStatus::Failed);

    // Rename moves the JSON and its thumbnail and updates the name; unknown keys survive.
    writeTestPng(lib.entries()[0].thumbnail, 0.5f);
    {
        auto raw = nlohmann::json::parse(readFile(s1.path));
        raw["author"] = "someone";
        writeFile(s1.path, raw.dump());
    }
    lib.refresh();
    EXPECT_TRUE(lib.find("my-look")->hasThumbnail);
    auto rn = lib.rename("my-look", "Evening Light");
    ASSERT_TRUE(rn.ok()) << rn.message;
    EXPECT_FALSE(fs::exists(s1.path));
    EXPECT_FALSE(fs::exists(presetThumbnailPath(s1.path)));
    ASSERT_NE(lib.find("evening-light"), nullptr);
    EXPECT_EQ(lib.find("evening-light")->name, "Evening Light");
    EXPECT_TRUE(lib.find("evening-light")->hasThumbnail);
    EXPECT_EQ(nlohmann::json::parse(readFile(lib.pathFor("evening-light")))["author"], "someone");

    // Renaming onto another preset needs confirmation.
    ASSERT_TRUE(lib.save(stylePresetFromStylization(Stylization{}, "Morning")).ok());
    EXPECT_EQ(lib.rename("morning", "Evening light").status, PresetStatus::Exists);
    EXPECT_EQ(lib.entries().size(), 2u);
    EXPECT_EQ(lib.rename("nothing", "x").status, PresetStatus::NotFound);
    // A case-only rename keeps the id and changes the name.
    ASSERT_TRUE(lib.rename("morning", "MORNING").ok());
    EXPECT_EQ(lib.find("morning")->name, "MORNING");

    // Delete removes the JSON and the thumbnail.
    const std::string thumb = lib.find("evening-light")->thumbnail;
    auto del = lib.remove("evening-light");
    ASSERT_TRUE(del.ok()) << del.message;
    EXPECT_FALSE(fs::exists(lib.pathFor("evening-light")));
    EXPECT_FALSE(fs::exists(thumb));
    EXPECT_EQ(lib.entries().size(), 1u);
    EXPECT_EQ(lib.remove("evening-light").status, PresetStatus::NotFound);
}

TEST_F(PresetFiles, LibraryListsBrokenPresetsWithTheirError) {
    writeFile(dir / "good.json", "{\"kind\": \"proxy\"}");
    writeFile(dir / "bad.json", "{\"kind\": 3}");
    writeFile(dir / ".hidden.json", "{}");
    writeFile(dir / "notes.txt", "x");
    PresetLibrary lib(dir.string(), PresetType::Material);
    ASSERT_EQ(lib.entries().size(), 2u);
    EXPECT_TRUE(lib.find("good")->error.empty());
    EXPECT_EQ(lib.find("good")->style, "proxy");
    EXPECT_NE(lib.find("bad")->error.find("kind"), std::string::npos);
}

// ---- scene-wide controls (format version 2) -----------------------------------------------------------

TEST_F(PresetFiles, StyleControlsRoundTripAndApply) {
    Stylization st;
    st.style = "watercolor";
    const auto bleed = static_cast<size_t>(ControlChannel{ControlMap::Abstraction, 2}.index());
    const auto density = static_cast<size_t>(ControlChannel{ControlMap::Pigment, 2}.index());
    st.controls.offset[bleed] = 0.6f;
    st.controls.noise[density] = NoiseFx{true, NoiseSpace::World, 1.5f, 0.4f, -0.1f};
    StylePreset p = stylePresetFromStylization(st, "Wet");
    EXPECT_EQ(p.controls, st.controls);
    const fs::path file = dir / "wet.json";
    saveStylePreset(p, file.string());
    auto raw = nlohmann::json::parse(readFile(file));
    EXPECT_EQ(raw["version"], 2);
    EXPECT_DOUBLE_EQ(raw["controls"]["offsets"]["abstraction.blending"].get<double>(), 0.6f);
    EXPECT_EQ(raw["controls"]["noise"]["pigment.density"]["space"], "world");
    EXPECT_EQ(raw["controls"]["offsets"].size(), 1u); // only the channels that differ from 0 / off
    auto r = loadStylePreset(file.string());
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
    EXPECT_EQ(r.preset->controls, st.controls);
    Stylization applied;
    applyStylePreset(*r.preset, applied);
    EXPECT_EQ(applied.controls, st.controls);
    // A preset without controls clears them.
    StylePreset plain = stylePresetFromStylization(Stylization{}, "Plain");
    applyStylePreset(plain, applied);
    EXPECT_TRUE(applied.controls.empty());
    EXPECT_EQ(nlohmann::json::parse(stylePresetToJson(plain, dir.string())).count("controls"), 0u);
}

TEST_F(PresetFiles, StyleControlsProblemsNameTheField) {
    const fs::path p = dir / "c.json";
    writeFile(p, "{\"style\": \"watercolor\", \"controls\": {\"offsets\": {\"pigment.density\": \"lots\"}}}");
    auto r = loadStylePreset(p.string());
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error.find("controls.offsets.pigment.density: expected a number"), std::string::npos)
        << r.error;
    writeFile(p, "{\"style\": \"watercolor\", \"controls\": [1]}");
    r = loadStylePreset(p.string());
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error.find("controls: expected an object"), std::string::npos) << r.error;
    // Unknown channels and keys warn; out-of-range offsets are clamped with a warning.
    writeFile(p, "{\"style\": \"watercolor\", \"controls\": {\"offsets\": {\"pigment.sparkle\": 1, "
                 "\"edge.intensity\": 40}, \"colour\": {}}}");
    r = loadStylePreset(p.string());
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(
        anyContains(r.warnings, "unknown keys ignored: controls.offsets.pigment.sparkle, controls.colour"))
        << joined(r.warnings);
    EXPECT_TRUE(anyContains(r.warnings, "controls.offsets.edge.intensity", "clamped")) << joined(r.warnings);
    EXPECT_FLOAT_EQ(
        r.preset->controls.offset[static_cast<size_t>(ControlChannel{ControlMap::Edge, 0}.index())], 10.0f);
}

TEST_F(PresetFiles, SceneControlsSurviveTheGltfExtension) {
    Scene scene = makeDemoScene();
    const auto app = static_cast<size_t>(ControlChannel{ControlMap::Pigment, 1}.index());
    scene.stylization.controls.offset[app] = -0.45f;
    scene.stylization.controls.noise[app] = NoiseFx{true, NoiseSpace::Object, 3.0f, 0.3f, 0.0f};
    const fs::path file = dir / "scene.gltf";
    saveScene(scene, file.string());
    Scene back = loadScene(file.string());
    EXPECT_EQ(back.stylization.controls, scene.stylization.controls);
    // A scene without controls writes none.
    Scene plain = makeDemoScene();
    saveScene(plain, file.string());
    EXPECT_EQ(readFile(file).find("\"controls\""), std::string::npos);
    EXPECT_TRUE(loadScene(file.string()).stylization.controls.empty());
}
