// The charcoal style (reference section 3, "Charcoal"): its targets, passes, parameters and effect names.
// Shaders: shaders/charcoal/. docs/charcoal.md describes every pass and the reference's quirks fixed here.
#include "style/builtin_styles.h"
#include "style/decl_builders.h"

namespace easel {

using decl::number;
using decl::pass;

StyleDecl makeCharcoalStyle() {
    StyleDecl s;
    s.name = "charcoal";
    s.label = "Charcoal";
    using F = TargetFormat;
    s.targets = {
        {"offset", F::RGBA16F, TargetSize::Scaled,
         "R: mixing, G: smudging (depth-aware spread); B, A: abstraction / edge controls in reach (flags)"},
        {"offsetTiles", F::RGBA8, TargetSize::Fixed,
         "tile grid (one texel per block) of the offset flags, dilated to the passes' reach", 128, 128},
        {"blend", F::RGBA16F, TargetSize::Scaled, "wide Gaussian of the stylized image (mixing, smudging)"},
        {"edgeBlur", F::RGBA16F, TargetSize::Scaled, "15-tap Gaussian of the stylized image"},
        {"edgeBlurControl", F::RG16F, TargetSize::Scaled, "R: edge softening mask, G: contour"},
    };
    // Mixing and smudging are read as 0..10 and widen the spread past 1: never stored in 8 bits by the Low
    // precision setting, which every charcoal quality level uses.
    decl::markUnbounded(s.targets, {"offset"});
    decl::markKind(s.targets, {"blend", "edgeBlur"}, TargetKind::Colour);
    decl::markKind(s.targets, {"offsetTiles"}, TargetKind::Control);
    s.passes = {
        pass("offset", "Offset controls", "charcoal/offset.frag", {"abstractionCtrl", "edgeCtrl"},
             {"offset"}),
        pass("offsetTiles", "Offset tiles", "charcoal/tiles.frag", {"offset"}, {"offsetTiles"}, {"REDUCE"}),
        pass("tilesH", "Offset tiles dilate H", "charcoal/tiles.frag", {"offsetTiles", "offset"},
             {"offsetTiles"}, {"DILATE_H"}),
        pass("tilesV", "Offset tiles dilate V", "charcoal/tiles.frag", {"offsetTiles", "offset"},
             {"offsetTiles"}, {"DILATE_V"}),
        pass("offsetH", "Offset spread H", "charcoal/offset_spread.frag",
             {"offset", "linearDepth", "offsetTiles"}, {"offset"}, {"HORIZONTAL"}),
        pass("offsetV", "Offset spread V", "charcoal/offset_spread.frag", {"offset", "linearDepth"},
             {"offset"}, {"VERTICAL"}),
        pass("blurH", "Blend blur H", "charcoal/blur.frag", {"stylization", "offset", "offsetTiles"},
             {"blend"}, {"HORIZONTAL"}),
        pass("blurV", "Blend blur V", "charcoal/blur.frag", {"blend", "stylization", "offset"}, {"blend"},
             {"VERTICAL"}),
        pass("mixing", "Mixing", "charcoal/mixing.frag", {"stylization", "blend", "offset"}, {"stylization"}),
        pass("edgeBlurH", "Edge blur H", "charcoal/edge_blur.frag",
             {"stylization", "edges", "edgeCtrl", "offset"}, {"edgeBlur", "edgeBlurControl"}, {"HORIZONTAL"}),
        pass("edgeBlurV", "Edge blur V", "charcoal/edge_blur.frag",
             {"edgeBlur", "edgeBlurControl", "edgeCtrl", "offset"}, {"edgeBlur", "edgeBlurControl"},
             {"VERTICAL"}),
        pass("edgeFilter", "Edge filter", "charcoal/edge_filter.frag",
             {"stylization", "edgeBlur", "edgeBlurControl"}, {"stylization"}),
        pass("dryMedia", "Dry media", "charcoal/dry_media.frag", {"stylization", "substrate", "pigmentCtrl"},
             {"stylization"}),
        pass("smudging", "Smudging", "charcoal/smudging.frag",
             {"stylization", "blend", "edgeBlur", "offset", "abstractionCtrl"}, {"stylization"}),
        pass("pigmentDensity", "Pigment density", "charcoal/pigment_density.frag",
             {"stylization", "pigmentCtrl"}, {"stylization"}),
    };
    const std::string g = "Charcoal";
    s.params = ParamSet({
        number("dryMediaThreshold", "Dry-media threshold", 0.5, 0.0, 1.0, 0.0, 1.0, "", false, g),
        decl::costKnob(
            number("mixingRadius", "Mixing blur radius", 30.0, 2.0, 60.0, 5.0, 60.0, "px", true, g),
            {5.0, 10.0, 20.0, 30.0, 60.0}),
        number("smudgeSpread", "Smudge spread", 15.0, 1.0, 40.0, 2.0, 30.0, "px", true, g),
        number("contourWidth", "Contour width", 10.0, 0.0, 20.0, 0.0, 20.0, "px", true, g),
        number("contourDarkness", "Contour darkness", 0.85, 0.0, 1.0, 0.0, 1.0, "", false, g),
    });
    s.params.describe({
        {"dryMediaThreshold",
         "How much paper shows through the charcoal: lower values leave more of the tooth white."},
        {"mixingRadius", "How far dark tones are rubbed into their surroundings where mixing is painted."},
        {"smudgeSpread", "How far a smudge reaches from where it is painted."},
        {"contourWidth", "How wide the drawn contour lines along edges are."},
        {"contourDarkness", "How dark the contour lines are."},
    });
    s.effects = {
        {"Pigment variation", {ControlMap::Pigment, 0}, false},
        {"Pressure (dry media)", {ControlMap::Pigment, 1}},
        {"Pigment density", {ControlMap::Pigment, 2}},
        {"Substrate distortion", {ControlMap::Substrate, 0}, false},
        {"Substrate U inclination", {ControlMap::Substrate, 1}, false},
        {"Substrate V inclination", {ControlMap::Substrate, 2}, false},
        {"Edge softening", {ControlMap::Edge, 0}},
        {"Contour", {ControlMap::Edge, 1}},
        {"Edge transition", {ControlMap::Edge, 2}, false},
        {"Smudging", {ControlMap::Abstraction, 0}},
        {"Abstraction shape", {ControlMap::Abstraction, 1}, false},
        {"Mixing", {ControlMap::Abstraction, 2}},
    };
    return s;
}

} // namespace easel
