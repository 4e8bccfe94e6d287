#include "scene/scene.h"
#include "style/material_decl.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <set>

using namespace easel;

namespace {
bool has(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}

Scene sceneWithTexture() {
    Scene s;
    s.textures.resize(1);
    return s;
}
} // namespace

TEST(MaterialDecl, EveryReferenceAttributeIsDeclared) {
    const ParamSet& p = painterlyParams();
    for (const char* name : {"reflectanceModel", "cangiante",         "cangianteArea",
                             "diluteColor",      "dilutePaint",       "diluteArea",
                             "shadeColor",       "shadeOverride",     "shadeWrap",
                             "diffuseFactor",    "highlightRollOff",  "highlightTransparency",
                             "specularModel",    "specularRollOff",   "specularRollOffU",
                             "specularRollOffV", "specularDiffusion", "specularTransparency",
                             "specularMap",      "transparent",       "transparency",
                             "transparentTint",  "colorTint",         "albedoTexture",
                             "normalMap",        "bumpDepth",         "invertU",
                             "invertV",          "alphaMask",         "alphaMaskCutoff",
                             "flipBackFaces",    "castShadows",       "receiveShadows"})
        EXPECT_NE(p.find(name), nullptr) << name;
    EXPECT_NE(proxyParams().find("feathering"), nullptr);
    EXPECT_NE(proxyParams().find("cookieInvert"), nullptr);
}

TEST(MaterialDecl, ReferenceDefaultsAndRanges) {
    const ParamSet& p = painterlyParams();
    EXPECT_EQ(std::get<double>(p.find("cangiante")->defaultValue), 0.2);
    EXPECT_EQ(std::get<double>(p.find("dilutePaint")->defaultValue), 0.8);
    EXPECT_EQ(std::get<double>(p.find("diffuseFactor")->defaultValue), 0.2);
    EXPECT_EQ(std::get<double>(p.find("cangianteArea")->defaultValue), 1.0);
    EXPECT_EQ(std::get<double>(p.find("diluteArea")->defaultValue), 1.0);
    EXPECT_EQ(std::get<double>(p.find("alphaMaskCutoff")->defaultValue), 0.5);
    EXPECT_EQ(std::get<glm::vec3>(p.find("diluteColor")->defaultValue), glm::vec3(1.0f));
    EXPECT_EQ(p.find("bumpDepth")->hardMin, -5.0);
    EXPECT_EQ(p.find("bumpDepth")->hardMax, 5.0);
    EXPECT_EQ(p.find("reflectanceModel")->options.size(), 4u);
    EXPECT_EQ(p.find("specularModel")->options, (std::vector<std::string>{"none", "blinn", "ward"}));
}

TEST(MaterialDecl, DeclarationsAreConsistent) {
    for (const ParamSet* set : {&painterlyParams(), &proxyParams(), &noiseParams()}) {
        std::set<std::string> names;
        for (const ParamDecl& d : set->decls()) {
            EXPECT_TRUE(names.insert(d.name).second) << "duplicate " << d.name;
            EXPECT_FALSE(d.label.empty()) << d.name;
            EXPECT_FALSE(d.group.empty()) << d.name;
            ParamValue def = d.defaultValue;
            bool clamped = true;
            EXPECT_FALSE(validateParam(d, def, clamped).has_value()) << d.name;
            EXPECT_FALSE(clamped) << "default of " << d.name << " is outside its hard range";
            if (d.type == ParamType::Float || d.type == ParamType::Int) {
                EXPECT_LE(d.hardMin, d.softMin) << d.name;
                EXPECT_LE(d.softMax, d.hardMax) << d.name;
                EXPECT_LT(d.softMin, d.softMax) << d.name;
            }
        }
    }
}

TEST(MaterialDefines, DefaultPainterly) {
    Material m;
    Scene s;
    auto d = materialDefines(m, s);
    EXPECT_EQ(d, (std::vector<std::string>{"MATERIAL_PAINTERLY", "REFLECTANCE_LAMBERT"}));
    EXPECT_TRUE(std::is_sorted(d.begin(), d.end()));
}

TEST(MaterialDefines, ChangeExactlyWhenASwitchChanges) {
    Scene s = sceneWithTexture();
    s.lights.push_back(Light{});
    Material base;
    const auto d0 = materialDefines(base, s);

    // Uniform-only edits keep the define set.
    Material u = base;
    u.painterly["cangiante"] = 0.7;
    u.painterly["shadeColor"] = glm::vec3(0.2f, 0.1f, 0.3f);
    u.painterly["bumpDepth"] = -3.0;
    u.painterly["shadeOverride"] = true;
    u.noise[4].scale = 7.0f; // disabled channel's values are uniforms
    EXPECT_EQ(materialDefines(u, s), d0);

    struct Case {
        const char* what;
        std::function<void(Material&)> edit;
        const char* define;
    };
    std::vector<Case> cases = {
        {"half lambert", [](Material& m) { m.painterly["reflectanceModel"] = std::string("halfLambert"); },
         "REFLECTANCE_HALF_LAMBERT"},
        {"blinn", [](Material& m) { m.painterly["specularModel"] = std::string("blinn"); }, "SPECULAR_BLINN"},
        {"ward", [](Material& m) { m.painterly["specularModel"] = std::string("ward"); }, "SPECULAR_WARD"},
        {"transparent", [](Material& m) { m.painterly["transparent"] = true; }, "USE_TRANSPARENCY"},
        {"flip", [](Material& m) { m.painterly["flipBackFaces"] = true; }, "FLIP_BACK_FACES"},
        {"alpha mask", [](Material& m) { m.painterly["alphaMask"] = true; }, "USE_ALPHA_MASK"},
        {"albedo", [](Material& m) { m.baseColorTexture.texture = 0; }, "USE_ALBEDO_TEXTURE"},
        {"normal", [](Material& m) { m.normalTexture.texture = 0; }, "USE_NORMAL_MAP"},
        // The default space is object (seamless on any mesh; UV space shows the UV seams).
        {"noise", [](Material& m) { m.noise[2].enabled = true; }, "NOISE_PIGMENT_DENSITY_OBJECT"},
        {"uv noise", [](Material& m) { m.noise[2].enabled = true, m.noise[2].space = NoiseSpace::UV; },
         "NOISE_PIGMENT_DENSITY_UV"},
    };
    for (const auto& c : cases) {
        Material m = base;
        c.edit(m);
        auto d = materialDefines(m, s);
        EXPECT_NE(d, d0) << c.what;
        EXPECT_TRUE(has(d, c.define)) << c.what;
        EXPECT_FALSE(has(d0, c.define)) << c.what;
    }
    // Shadows on by default with a shadow-casting directional light; off when the material opts out.
    EXPECT_TRUE(has(d0, "USE_SHADOWS"));
    Material noShadow = base;
    noShadow.painterly["receiveShadows"] = false;
    EXPECT_FALSE(has(materialDefines(noShadow, s), "USE_SHADOWS"));
    Scene pointOnly;
    Light pl;
    pl.type = LightType::Point;
    pointOnly.lights.push_back(pl);
    EXPECT_FALSE(has(materialDefines(base, pointOnly), "USE_SHADOWS"));
}

TEST(MaterialDefines, TexturesNeedToggleAndValidIndex) {
    Scene s = sceneWithTexture();
    Material m;
    m.baseColorTexture.texture = 3; // out of range
    EXPECT_FALSE(has(materialDefines(m, s), "USE_ALBEDO_TEXTURE"));
    m.baseColorTexture.texture = 0;
    EXPECT_TRUE(has(materialDefines(m, s), "USE_ALBEDO_TEXTURE"));
    m.painterly["albedoTexture"] = false;
    EXPECT_FALSE(has(materialDefines(m, s), "USE_ALBEDO_TEXTURE"));

    Material spec;
    spec.specularTexture.texture = 0;
    EXPECT_FALSE(has(materialDefines(spec, s), "USE_SPECULAR_MAP")) << "no specular model, no map";
    spec.painterly["specularModel"] = std::string("ward");
    EXPECT_TRUE(has(materialDefines(spec, s), "USE_SPECULAR_MAP"));
}

TEST(MaterialDefines, NoiseSpacesAndNames) {
    Scene s;
    Material m;
    m.noise[4].enabled = true; // substrate.uInclination
    m.noise[4].space = NoiseSpace::World;
    m.noise[11].enabled = true; // abstraction.blending
    m.noise[11].space = NoiseSpace::Object;
    auto d = materialDefines(m, s);
    EXPECT_TRUE(has(d, "NOISE_SUBSTRATE_U_INCLINATION_WORLD"));
    EXPECT_TRUE(has(d, "NOISE_ABSTRACTION_BLENDING_OBJECT"));
    EXPECT_TRUE(has(d, "USE_NOISE"));
    m.noise[4].space = NoiseSpace::UV;
    auto d2 = materialDefines(m, s);
    EXPECT_TRUE(has(d2, "NOISE_SUBSTRATE_U_INCLINATION_UV"));
    EXPECT_FALSE(has(d2, "NOISE_SUBSTRATE_U_INCLINATION_WORLD"));
    // Noise uniforms do not change the set.
    m.noise[11].intensity = 0.1f;
    m.noise[11].shift = -0.5f;
    EXPECT_EQ(materialDefines(m, s), d2);
}

TEST(MaterialDefines, SameSwitchesSameSet) {
    Scene s = sceneWithTexture();
    Material a, b;
    a.name = "a";
    b.name = "b";
    a.painterly["specularModel"] = std::string("blinn");
    b.painterly["specularModel"] = std::string("blinn");
    a.painterly["specularRollOff"] = 0.1;
    b.painterly["specularRollOff"] = 0.9;
    a.baseColorFactor = glm::vec4(1, 0, 0, 1);
    a.baseColorTexture.texture = 0;
    b.baseColorTexture.texture = 0;
    b.baseColorTexture.offset = glm::vec2(0.5f);
    a.noise[0].enabled = b.noise[0].enabled = true;
    a.noise[0].scale = 3.0f;
    EXPECT_EQ(materialDefines(a, s), materialDefines(b, s));
}

TEST(MaterialDefines, Proxy) {
    Scene s = sceneWithTexture();
    Material m;
    m.kind = MaterialKind::Proxy;
    m.painterly["transparent"] = true; // painterly switches mean nothing to a proxy
    EXPECT_EQ(materialDefines(m, s), (std::vector<std::string>{"MATERIAL_PROXY"}));
    m.cookieTexture.texture = 0;
    EXPECT_TRUE(has(materialDefines(m, s), "USE_COOKIE"));
    m.painterly["cookie"] = false;
    EXPECT_FALSE(has(materialDefines(m, s), "USE_COOKIE"));
    m.painterly["cookieInvert"] = true; // a uniform
    EXPECT_EQ(materialDefines(m, s), (std::vector<std::string>{"MATERIAL_PROXY"}));
}

TEST(MaterialParams, ValidateClampsWarnsAndRefusesWrongTypes) {
    Material m;
    m.name = "clay";
    m.painterly["bumpDepth"] = 9.0;
    m.painterly["bogus"] = 1.0;
    m.painterly["specularModel"] = std::string("phong");
    std::vector<std::string> w;
    ASSERT_FALSE(validateMaterialParams(m, w).has_value());
    EXPECT_EQ(std::get<double>(m.painterly.at("bumpDepth")), 5.0);
    EXPECT_EQ(m.painterly.count("bogus"), 0u);
    EXPECT_EQ(m.painterly.count("specularModel"), 0u);
    ASSERT_EQ(w.size(), 3u);
    auto mentions = [&](const std::string& s) {
        return std::any_of(w.begin(), w.end(),
                           [&](const std::string& x) { return x.find(s) != std::string::npos; });
    };
    EXPECT_TRUE(mentions("bumpDepth"));
    EXPECT_TRUE(mentions("bogus"));
    EXPECT_TRUE(mentions("phong"));

    Material bad;
    bad.name = "bad";
    bad.painterly["cangiante"] = std::string("lots");
    bad.painterly["bumpDepth"] = 9.0;
    const ParamValues before = bad.painterly;
    auto err = validateMaterialParams(bad, w);
    ASSERT_TRUE(err.has_value());
    EXPECT_NE(err->find("cangiante"), std::string::npos);
    EXPECT_EQ(bad.painterly, before);
}

TEST(MaterialParams, GltfMapping) {
    Material m;
    m.alphaMode = AlphaMode::Mask;
    m.alphaCutoff = 0.25f;
    m.doubleSided = true;
    painterlyFromGltf(m);
    EXPECT_TRUE(std::get<bool>(m.painterly.at("alphaMask")));
    EXPECT_EQ(std::get<double>(m.painterly.at("alphaMaskCutoff")), 0.25);
    EXPECT_TRUE(std::get<bool>(m.painterly.at("flipBackFaces")));
    Material blend;
    blend.alphaMode = AlphaMode::Blend;
    painterlyFromGltf(blend);
    EXPECT_TRUE(std::get<bool>(blend.painterly.at("transparent")));
    Material opaque;
    painterlyFromGltf(opaque);
    EXPECT_TRUE(opaque.painterly.empty());
}

TEST(MaterialDecl, DocumentedInMaterialsMd) {
    std::ifstream in(std::string(EASEL_SOURCE_DIR) + "/docs/materials.md");
    ASSERT_TRUE(in) << "docs/materials.md missing";
    std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const ParamSet* set : {&painterlyParams(), &proxyParams(), &noiseParams()})
        for (const ParamDecl& d : set->decls())
            EXPECT_NE(doc.find("| `" + d.name + "` |"), std::string::npos)
                << d.name << " has no row in docs/materials.md";
}
