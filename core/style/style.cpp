#include "style/style.h"

#include "style/substrate.h"

namespace easel {
namespace {

ParamDecl number(std::string name, std::string label, double def, double hardMin, double hardMax,
                 double softMin, double softMax, std::string unit = "", bool scales = false,
                 std::string group = "") {
    ParamDecl d = floatParam(std::move(name), std::move(label), def, hardMin, hardMax, softMin, softMax,
                             std::move(unit), std::move(group));
    d.scalesWithRenderScale = scales;
    return d;
}

ParamDecl integer(std::string name, std::string label, double def, double lo, double hi,
                  std::string unit = "", bool scales = false, std::string group = "") {
    ParamDecl d = number(std::move(name), std::move(label), def, lo, hi, lo, hi, std::move(unit), scales,
                         std::move(group));
    d.type = ParamType::Int;
    return d;
}

PassDecl pass(std::string name, std::string label, std::string shader, std::vector<std::string> inputs,
              std::vector<std::string> outputs, std::vector<std::string> defines = {},
              std::string enabledBy = "") {
    PassDecl p;
    p.name = std::move(name);
    p.label = std::move(label);
    p.kind = PassKind::Fullscreen;
    p.shader = std::move(shader);
    p.inputs = std::move(inputs);
    p.outputs = std::move(outputs);
    p.defines = std::move(defines);
    p.enabledBy = std::move(enabledBy);
    return p;
}

FrameworkDecl makeFramework() {
    FrameworkDecl f;
    using F = TargetFormat;
    f.targets = {
        {"colour", F::RGBA8, TargetSize::Scaled, "painterly albedo; alpha = coverage"},
        {"diffuse", F::RGBA16F, TargetSize::Scaled, "lighting factor (linear)"},
        {"specular", F::RGBA16F, TargetSize::Scaled, "specular rgb; alpha = painterly mask"},
        {"pigmentCtrl", F::RGBA16F, TargetSize::Scaled,
         "signed pigment control: variation, application, density"},
        {"substrateCtrl", F::RGBA16F, TargetSize::Scaled,
         "signed substrate control: distortion, U, V inclination"},
        {"edgeCtrl", F::RGBA16F, TargetSize::Scaled, "signed edge control: intensity, width, transition"},
        {"abstractionCtrl", F::RGBA16F, TargetSize::Scaled,
         "signed abstraction control: detail, shape, blending"},
        {"velocity", F::RG16F, TargetSize::Scaled, "screen-space motion in pixels"},
        {"depth", F::Depth32F, TargetSize::Scaled, "hardware depth"},
        {"linearDepth", F::RG16F, TargetSize::Scaled,
         "R: linear depth (0 near..1 far of the scene); G: previous frame"},
        {"substrate", F::RGBA8, TargetSize::Scaled, "paper: RG slope (0.5 flat), B height"},
        {"stylization", F::RGBA16F, TargetSize::Scaled, "the stylized image (before anti-aliasing)"},
        {"edges", F::RGBA16F, TargetSize::Scaled, "Sobel edges of colour and linear depth"},
        {"output", F::RGBA8, TargetSize::Output, "anti-aliased, substrate-lit image at viewport size"},
    };
    PassDecl scene;
    scene.name = "scene";
    scene.label = "Scene";
    scene.kind = PassKind::Scene;
    scene.shader = "framework/scene";
    scene.outputs = {"colour",   "diffuse",         "specular", "pigmentCtrl", "substrateCtrl",
                     "edgeCtrl", "abstractionCtrl", "velocity", "depth"};
    f.before = {
        scene,
        pass("adjustLoad", "Adjust-load", "framework/adjust_load.frag",
             {"colour", "diffuse", "specular", "depth", "linearDepth"},
             {"stylization", "linearDepth", "substrate"}),
        pass("edgeDetection", "Edge detection", "framework/edge_detection.frag",
             {"stylization", "linearDepth"}, {"edges"}),
    };
    f.after = {
        pass("antiAliasing", "Anti-aliasing (FXAA)", "framework/fxaa.frag", {"stylization"}, {"output"}, {},
             "antiAliasing"),
        pass("substrateLighting", "Substrate lighting", "framework/substrate_lighting.frag",
             {"output", "substrate"}, {"output"}),
    };
    const std::string colourG = "Colour", substrateG = "Substrate", atmosphereG = "Atmosphere",
                      depthG = "Depth", outputG = "Output";
    f.params = ParamSet({
        number("saturation", "Saturation", 1.0, 0.0, 10.0, 0.0, 2.0, "", false, colourG),
        number("contrast", "Contrast", 1.0, 0.0, 10.0, 0.0, 2.0, "", false, colourG),
        number("brightness", "Brightness", 1.0, 0.0, 10.0, 0.0, 2.0, "", false, colourG),
        colorParam("substrateColor", "Paper colour", glm::vec3(1.0f, 1.0f, 1.0f), substrateG),
        enumParam("substrateKind", "Paper kind", paperKindNames(), "coldPress", substrateG),
        stringParam("substrateTexture", "Paper height map", "", substrateG),
        number("substrateScale", "Paper scale", 1.0, 0.01, 100.0, 0.25, 4.0, "", true, substrateG),
        number("substrateRoughness", "Paper roughness", 1.0, 0.0, 10.0, 0.0, 2.0, "", false, substrateG),
        number("substrateLightDir", "Paper light direction", 180.0, 0.0, 360.0, 0.0, 360.0, "deg", false,
               substrateG),
        number("substrateLightTilt", "Paper light tilt", 45.0, 0.0, 89.0, 0.0, 89.0, "deg", false,
               substrateG),
        number("substrateShading", "Paper shading", 0.5, 0.0, 10.0, 0.0, 1.0, "", false, substrateG),
        colorParam("atmosphereTint", "Atmosphere tint", glm::vec3(1.0f, 1.0f, 1.0f), atmosphereG),
        number("atmosphereStart", "Atmosphere start", 25.0, 0.0, 1e6, 0.0, 100.0, "units", false,
               atmosphereG),
        number("atmosphereEnd", "Atmosphere end", 300.0, 0.0, 1e6, 0.0, 1000.0, "units", false, atmosphereG),
        number("atmosphereAmount", "Atmosphere amount", 0.0, 0.0, 1.0, 0.0, 1.0, "", false, atmosphereG),
        number("depthRangeMargin", "Depth range margin", 0.05, 0.0, 10.0, 0.0, 1.0, "", false, depthG),
        boolParam("antiAliasing", "Anti-aliasing", true, outputG),
        number("renderScale", "Render scale", 1.0, 0.25, 2.0, 0.25, 2.0, "x", false, outputG),
    });
    return f;
}

StyleDecl makeFrameworkOnly() {
    StyleDecl s;
    s.name = "framework";
    s.label = "Framework (no style)";
    return s;
}

StyleDecl makeWatercolor() {
    StyleDecl s;
    s.name = "watercolor";
    s.label = "Watercolor";
    using F = TargetFormat;
    s.targets = {
        {"bleeding", F::RGBA16F, TargetSize::Scaled, "bled colour; alpha = bleed mask"},
        {"edgeBlur", F::RGBA16F, TargetSize::Scaled,
         "R: Sobel, G: edge-darkening width blur, B: gaps/overlaps tent, A: bleed mask"},
    };
    const std::vector<std::string> sepIn = {"stylization", "edges", "linearDepth", "edgeCtrl",
                                            "abstractionCtrl"};
    s.passes = {
        pass("pigmentDensity", "Pigment density", "watercolor/pigment_density.frag",
             {"stylization", "pigmentCtrl"}, {"stylization"}),
        pass("separableH", "Separable H", "watercolor/separable.frag", sepIn, {"bleeding", "edgeBlur"},
             {"HORIZONTAL"}),
        pass("separableV", "Separable V", "watercolor/separable.frag",
             {"bleeding", "edgeBlur", "linearDepth", "edgeCtrl"}, {"bleeding", "edgeBlur"}, {"VERTICAL"}),
        pass("bleeding", "Bleeding", "watercolor/bleeding.frag", {"stylization", "bleeding", "substrate"},
             {"stylization"}),
        pass("edgeDarkening", "Edge darkening", "watercolor/edge_darkening.frag",
             {"stylization", "edgeBlur", "edgeCtrl", "bleeding", "linearDepth"}, {"stylization"}),
        pass("gapsOverlaps", "Gaps and overlaps", "watercolor/gaps_overlaps.frag",
             {"stylization", "edgeBlur", "edgeCtrl", "bleeding"}, {"stylization"}),
        pass("pigmentApplication", "Pigment application", "watercolor/pigment_application.frag",
             {"stylization", "substrate", "pigmentCtrl"}, {"stylization"}),
        pass("substrateDistortion", "Substrate distortion and hand tremor",
             "watercolor/substrate_distortion.frag",
             {"stylization", "substrate", "substrateCtrl", "abstractionCtrl", "linearDepth"},
             {"stylization"}),
    };
    const std::string g = "Watercolor";
    s.params = ParamSet({
        number("bleedingThreshold", "Bleeding threshold", 0.0002, 0.0, 1.0, 0.0, 0.003, "", false, g),
        number("bleedingBloom", "Bleeding bloom", 0.6, 0.0, 1.0, 0.0, 1.0, "", false, g),
        integer("bleedingRadius", "Bleeding radius", 10, 1, 40, "px", true, g),
        number("edgeDarkeningIntensity", "Edge darkening intensity", 1.0, 0.0, 25.0, 0.0, 3.0, "", true, g),
        number("edgeDarkeningLimit", "Edge darkening limit", 1.0, 0.0, 8.0, 0.0, 3.0, "", false, g),
        number("edgeDarkeningWidth", "Edge darkening width", 3.0, 1.0, 50.0, 1.0, 50.0, "px", true, g),
        number("gapsOverlapsWidth", "Gaps and overlaps width", 3.0, 1.0, 10.0, 1.0, 10.0, "px", true, g),
        number("pigmentDensity", "Pigment density", 5.0, 0.0, 100.0, 0.0, 10.0, "", false, g),
        number("drybrushThreshold", "Dry-brush threshold", 15.0, 0.0, 20.0, 0.0, 20.0, "", false, g),
        number("substrateDistortion", "Substrate distortion", 1.0, 0.0, 100.0, 0.0, 10.0, "px", true, g),
        number("handTremor", "Hand tremor", 2.5, 0.0, 50.0, 0.0, 10.0, "px", true, g),
        number("handTremorWavelength", "Hand tremor wavelength", 40.0, 4.0, 400.0, 8.0, 120.0, "px", true, g),
    });
    s.effects = {
        {"Pigment variation (hue shift)", {ControlMap::Pigment, 0}},
        {"Dry brush / granulation", {ControlMap::Pigment, 1}},
        {"Pigment density", {ControlMap::Pigment, 2}},
        {"Substrate distortion", {ControlMap::Substrate, 0}},
        {"Substrate U inclination", {ControlMap::Substrate, 1}, false},
        {"Substrate V inclination", {ControlMap::Substrate, 2}, false},
        {"Edge darkening", {ControlMap::Edge, 0}},
        {"Edge width", {ControlMap::Edge, 1}},
        {"Gaps and overlaps", {ControlMap::Edge, 2}},
        {"Abstraction detail", {ControlMap::Abstraction, 0}, false},
        {"Hand tremor", {ControlMap::Abstraction, 1}},
        {"Bleeding", {ControlMap::Abstraction, 2}},
    };
    return s;
}

} // namespace

const FrameworkDecl& frameworkDecl() {
    static const FrameworkDecl f = makeFramework();
    return f;
}

const std::vector<StyleDecl>& styleDecls() {
    static const std::vector<StyleDecl> styles = {makeFrameworkOnly(), makeWatercolor()};
    return styles;
}

const StyleDecl* findStyle(const std::string& name) {
    for (const auto& s : styleDecls())
        if (s.name == name) return &s;
    return nullptr;
}

const ParamDecl* findParam(const StyleDecl& style, const std::string& name) {
    if (const ParamDecl* d = frameworkDecl().params.find(name)) return d;
    return style.params.find(name);
}

std::string effectLabel(const StyleDecl& style, ControlChannel c) {
    for (const auto& e : style.effects)
        if (e.channel == c) return e.used ? e.label : e.label + " (not used by this style)";
    return std::string(controlChannelName(c));
}

bool effectUsed(const StyleDecl& style, ControlChannel c) {
    for (const auto& e : style.effects)
        if (e.channel == c) return e.used;
    return false;
}

} // namespace easel
