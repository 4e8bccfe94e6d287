#include "style/style.h"

#include "style/builtin_styles.h"
#include "style/decl_builders.h"
#include "style/substrate.h"

#include <map>
#include <stdexcept>

namespace easel {
namespace {

using decl::number;
using decl::pass;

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
    decl::markUnbounded(f.targets, {"diffuse", "specular", "pigmentCtrl", "substrateCtrl", "edgeCtrl",
                                    "abstractionCtrl", "velocity", "depth", "linearDepth", "edges"});
    decl::markKind(f.targets, {"colour", "stylization", "output"}, TargetKind::Colour);
    decl::markKind(f.targets, {"pigmentCtrl", "substrateCtrl", "edgeCtrl", "abstractionCtrl"},
                   TargetKind::Control);
    decl::markKind(f.targets, {"depth", "linearDepth"}, TargetKind::Depth);
    decl::markKind(f.targets, {"velocity"}, TargetKind::Motion);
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
        enumParam("substrateMotion", "Paper motion", {"screen", "camera"}, "screen", substrateG),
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
    f.params.describe({
        {"saturation",
         "Colour saturation of the whole picture: 0 is grey, 1 as modelled, above 1 more vivid."},
        {"contrast", "Spreads or flattens the tones around mid grey; below 1 the picture gets hazier."},
        {"brightness", "Lightens or darkens every colour before the paint is laid on the paper."},
        {"substrateColor", "The colour of the paper or canvas, seen wherever there is no paint."},
        {"substrateKind",
         "The kind of sheet: cold press (medium tooth), hot press (smooth), rough, or canvas."},
        {"substrateTexture", "A grey height map of your own (PNG, JPEG, EXR) to use as the paper instead."},
        {"substrateScale", "Size of the paper's grain on screen; larger is coarser."},
        {"substrateMotion",
         "Screen: the paper stays fixed on screen (the picture slides over it when the camera moves). "
         "Camera: the paper follows the camera, moving with pans and growing with a dolly or zoom while its "
         "grain keeps its size (two octaves of paper blended)."},
        {"substrateRoughness",
         "How deep the paper's tooth is: more catches more pigment and shows more relief."},
        {"substrateLightDir", "The direction the paper is lit from, as a compass angle on screen."},
        {"substrateLightTilt", "How low the light grazes the paper: low angles show the relief more."},
        {"substrateShading", "How strongly the paper's relief shades the picture (0: flat paper)."},
        {"atmosphereTint", "The colour distant objects fade toward (aerial perspective)."},
        {"atmosphereStart", "Distance from the camera where the atmosphere begins to show."},
        {"atmosphereEnd", "Distance where the atmosphere reaches its full amount."},
        {"atmosphereAmount", "How much far objects fade into the atmosphere tint."},
        {"depthRangeMargin",
         "Extra room around the scene's depth range so the depth-based effects do not clip."},
        {"antiAliasing", "Smooths jagged edges (FXAA). Charcoal and crisp looks may want it off."},
        {"renderScale", "Renders internally smaller (faster) or larger (sharper) than the viewport."},
    });
    return f;
}

StyleDecl makeFrameworkOnly() {
    StyleDecl s;
    s.name = "framework";
    s.label = "Framework (no style)";
    return s;
}

} // namespace

const FrameworkDecl& frameworkDecl() {
    static const FrameworkDecl f = makeFramework();
    return f;
}

std::vector<PassDecl> framePasses(const StyleDecl& style) {
    const FrameworkDecl& fw = frameworkDecl();
    std::map<std::string, const PassDecl*> replacement;
    for (const auto& p : style.passes) {
        if (p.replaces.empty()) continue;
        bool known = false;
        for (const auto* list : {&fw.before, &fw.after})
            for (const auto& f : *list) known = known || f.name == p.replaces;
        if (!known)
            throw std::invalid_argument("style '" + style.name + "': pass '" + p.name + "' replaces '" +
                                        p.replaces + "', which is no framework pass");
        if (!replacement.emplace(p.replaces, &p).second)
            throw std::invalid_argument("style '" + style.name + "': two passes replace '" + p.replaces +
                                        "'");
    }
    for (const auto& p : style.passes)
        if (!p.skipUnless.empty() &&
            (p.inputs.empty() || p.outputs.empty() || p.inputs.front() != p.outputs.front()))
            throw std::invalid_argument("style '" + style.name + "': pass '" + p.name +
                                        "' is skipped without live controls, so it must read and write its "
                                        "first target in place");
    std::vector<PassDecl> out;
    auto addFramework = [&](const std::vector<PassDecl>& list) {
        for (const auto& f : list) {
            auto it = replacement.find(f.name);
            out.push_back(it == replacement.end() ? f : *it->second);
        }
    };
    addFramework(fw.before);
    for (const auto& p : style.passes)
        if (p.replaces.empty()) out.push_back(p);
    addFramework(fw.after);
    return out;
}

const std::vector<StyleDecl>& styleDecls() {
    static const std::vector<StyleDecl> styles = {makeFrameworkOnly(), makeWatercolorStyle(), makeOilStyle(),
                                                  makeCharcoalStyle()};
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

const char* targetKindName(TargetKind k) {
    switch (k) {
    case TargetKind::Colour:
        return "colour";
    case TargetKind::Data:
        return "data";
    case TargetKind::Control:
        return "control";
    case TargetKind::Depth:
        return "depth";
    case TargetKind::Motion:
        return "motion";
    }
    return "data";
}

} // namespace easel
