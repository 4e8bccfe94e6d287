// The watercolor style (reference section 3, "Watercolor"): its targets, passes, parameters and effect names.
// Shaders: shaders/watercolor/.
#include "style/builtin_styles.h"
#include "style/decl_builders.h"

namespace easel {

using decl::costKnob;
using decl::integer;
using decl::number;
using decl::pass;
using decl::withControls;

StyleDecl makeWatercolorStyle() {
    StyleDecl s;
    s.name = "watercolor";
    s.label = "Watercolor";
    using F = TargetFormat;
    s.targets = {
        {"bleeding", F::RGBA16F, TargetSize::Scaled, "bled colour; alpha = bleed mask"},
        {"edgeBlur", F::RGBA16F, TargetSize::Scaled,
         "R: Sobel, G: edge-darkening width blur, B: gaps/overlaps tent, A: bleed mask"},
    };
    decl::markUnbounded(s.targets, {"edgeBlur"}); // R: the raw Sobel magnitude
    decl::markKind(s.targets, {"bleeding"}, TargetKind::Colour);
    const std::vector<std::string> sepIn = {"stylization", "edges", "linearDepth", "edgeCtrl",
                                            "abstractionCtrl"};
    // The control channels each pass computes effects for: the code of a channel nothing in the scene
    // drives is left out, and bleeding and gaps/overlaps, which change nothing without theirs, are skipped.
    const ControlChannel variation{ControlMap::Pigment, 0}, application{ControlMap::Pigment, 1},
        density{ControlMap::Pigment, 2}, distortion{ControlMap::Substrate, 0}, darkening{ControlMap::Edge, 0},
        width{ControlMap::Edge, 1}, transition{ControlMap::Edge, 2}, shape{ControlMap::Abstraction, 1},
        blending{ControlMap::Abstraction, 2};
    s.passes = {
        withControls(pass("pigmentDensity", "Pigment density", "watercolor/pigment_density.frag",
                          {"stylization", "pigmentCtrl"}, {"stylization"}),
                     {variation, density}),
        withControls(pass("separableH", "Separable H", "watercolor/separable.frag", sepIn,
                          {"bleeding", "edgeBlur"}, {"HORIZONTAL"}),
                     {blending, width}),
        withControls(pass("separableV", "Separable V", "watercolor/separable.frag",
                          {"bleeding", "edgeBlur", "linearDepth", "edgeCtrl"}, {"bleeding", "edgeBlur"},
                          {"VERTICAL"}),
                     {blending, width}),
        withControls(pass("bleeding", "Bleeding", "watercolor/bleeding.frag",
                          {"stylization", "bleeding", "substrate"}, {"stylization"}),
                     {}, {blending}),
        withControls(pass("edgeDarkening", "Edge darkening", "watercolor/edge_darkening.frag",
                          {"stylization", "edgeBlur", "edgeCtrl", "bleeding", "linearDepth"},
                          {"stylization"}),
                     {darkening, blending}),
        withControls(pass("gapsOverlaps", "Gaps and overlaps", "watercolor/gaps_overlaps.frag",
                          {"stylization", "edgeBlur", "edgeCtrl", "bleeding"}, {"stylization"}),
                     {transition, blending}, {transition}),
        withControls(pass("pigmentApplication", "Pigment application", "watercolor/pigment_application.frag",
                          {"stylization", "substrate", "pigmentCtrl"}, {"stylization"}),
                     {application}),
        withControls(pass("substrateDistortion", "Substrate distortion and hand tremor",
                          "watercolor/substrate_distortion.frag",
                          {"stylization", "substrate", "substrateCtrl", "abstractionCtrl", "linearDepth"},
                          {"stylization"}),
                     {distortion, shape}),
    };
    const std::string g = "Watercolor";
    s.params = ParamSet({
        number("bleedingThreshold", "Bleeding threshold", 0.0002, 0.0, 1.0, 0.0, 0.003, "", false, g),
        number("bleedingBloom", "Bleeding bloom", 0.6, 0.0, 1.0, 0.0, 1.0, "", false, g),
        costKnob(integer("bleedingRadius", "Bleeding radius", 10, 1, 40, "px", true, g), {2, 5, 10, 20, 40}),
        number("edgeDarkeningIntensity", "Edge darkening intensity", 1.0, 0.0, 25.0, 0.0, 3.0, "", true, g),
        number("edgeDarkeningLimit", "Edge darkening limit", 1.0, 0.0, 8.0, 0.0, 3.0, "", false, g),
        costKnob(
            number("edgeDarkeningWidth", "Edge darkening width", 3.0, 1.0, 50.0, 1.0, 50.0, "px", true, g),
            {1, 2, 3, 6, 12, 24}),
        costKnob(
            number("gapsOverlapsWidth", "Gaps and overlaps width", 3.0, 1.0, 10.0, 1.0, 10.0, "px", true, g),
            {1, 2, 3, 6, 10}),
        number("pigmentDensity", "Pigment density", 5.0, 0.0, 100.0, 0.0, 10.0, "", false, g),
        number("drybrushThreshold", "Dry-brush threshold", 15.0, 0.0, 20.0, 0.0, 20.0, "", false, g),
        number("substrateDistortion", "Substrate distortion", 1.0, 0.0, 100.0, 0.0, 10.0, "px", true, g),
        number("handTremor", "Hand tremor", 2.5, 0.0, 50.0, 0.0, 10.0, "px", true, g),
        number("handTremorWavelength", "Hand tremor wavelength", 40.0, 4.0, 400.0, 8.0, 120.0, "px", true, g),
    });
    s.params.describe({
        {"bleedingThreshold", "How much nearer a wet wash must be to bleed over what lies behind it."},
        {"bleedingBloom", "How irregular and dark-rimmed a bleed's edge is, as wet paint blooms on paper."},
        {"bleedingRadius", "How far colours run into each other where bleeding is painted."},
        {"edgeDarkeningIntensity", "How much pigment pools and darkens at the edges of a wash."},
        {"edgeDarkeningLimit", "Caps edge darkening so that pooled edges never turn into ink lines."},
        {"edgeDarkeningWidth", "How wide the darkened rim of a wash is."},
        {"gapsOverlapsWidth", "How far washes pull apart (gaps of paper) or overlap at their edges."},
        {"pigmentDensity", "How strongly granulating pigment settles into the paper's valleys."},
        {"drybrushThreshold", "How readily a dry brush skips over the paper's tooth, leaving it white."},
        {"substrateDistortion", "How much the paper's grain breaks up the outlines of the paint."},
        {"handTremor", "How much a shaky hand wobbles the outlines of each shape."},
        {"handTremorWavelength", "The length of the hand tremor's wobbles: short is jittery, long is wavy."},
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

} // namespace easel
