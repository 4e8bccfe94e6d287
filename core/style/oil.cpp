// The oil paint style (reference section 3, "Oil paint", after Semmo et al. 2016): its targets, passes,
// parameters and effect names. Shaders: shaders/oil/. docs/oil.md describes every pass.
#include "style/builtin_styles.h"
#include "style/decl_builders.h"

namespace easel {

using decl::number;
using decl::pass;

StyleDecl makeOilStyle() {
    StyleDecl s;
    s.name = "oil";
    s.label = "Oil paint";
    using F = TargetFormat;
    const auto S = TargetSize::Scaled;
    s.targets = {
        {"paintMask", F::R16F, S, "amount of paint: 0 bare canvas, 1 a full layer, more is thicker"},
        {"bilateral", F::RGBA16F, S, "horizontal bilateral smoothing of the colour"},
        {"lab", F::RGBA32F, S, "CIE Lab of the smoothed colour: L/100, 0.5 + a/254, 0.5 + b/254"},
        {"tensor", F::RGBA32F, S, "structure tensor (E, F, G) of Lab, A = Lab L; then smoothed"},
        {"tensorTmp", F::RGBA32F, S, "horizontal halves of the separable tensor smoothings"},
        {"flow", F::RGBA16F, S, "adaptive tangent flow: RG unit tangent, B anisotropy"},
        {"flowEdges", F::R16F, S, "Sobel edges smoothed along the tangent flow (sigma 1)"},
        {"noiseCoords", F::RGBA32F, S,
         "noise-space position of each pixel's surface point, advected from the previous frame: RG px, B 1"},
        {"brushNoise", F::RG16F, S, "brush noise at the advected coordinates: R noise, G 1"},
        {"paint", F::RGBA16F, S,
         "paint over the canvas, then smoothed along the flow: RGB colour, A brush noise"},
    };
    // Signed: never stored in 8 bits by the Low precision setting (the flow's tangent components are -1..1).
    decl::markUnbounded(s.targets, {"flow"});
    decl::markKind(s.targets, {"bilateral", "paint"}, TargetKind::Colour);
    const std::string o = "oil/";
    // The control channels each pass computes effects for: the code of a channel nothing in the scene
    // drives is left out (see PassDecl::controls).
    const ControlChannel variation{ControlMap::Pigment, 0}, application{ControlMap::Pigment, 1},
        density{ControlMap::Pigment, 2}, distortion{ControlMap::Substrate, 0},
        transition{ControlMap::Edge, 2}, detail{ControlMap::Abstraction, 0},
        shape{ControlMap::Abstraction, 1}, blending{ControlMap::Abstraction, 2};
    using decl::withControls;
    s.passes = {
        withControls(pass("gapsOverlaps", "Gaps and overlaps, pigment density (paint mask)",
                          o + "gaps_overlaps.frag", {"stylization", "edges", "edgeCtrl", "pigmentCtrl"},
                          {"stylization", "paintMask"}),
                     {transition, variation, density}),
        pass("bilateralH", "Bilateral smoothing H", o + "bilateral.frag", {"stylization"}, {"bilateral"},
             {"HORIZONTAL"}),
        pass("bilateralV", "Bilateral smoothing V, RGB to Lab", o + "bilateral.frag", {"bilateral"},
             {"stylization", "lab"}, {"VERTICAL"}),
        pass("structureTensor", "Structure tensor", o + "structure_tensor.frag", {"lab"}, {"tensor"}),
        withControls(pass("tensorSmoothH", "Tensor smoothing H", o + "tensor_smooth.frag",
                          {"tensor", "abstractionCtrl"}, {"tensorTmp"}, {"HORIZONTAL"}),
                     {detail}),
        withControls(pass("tensorSmoothV", "Tensor smoothing V, flow-aligned smoothing of edges",
                          o + "tensor_smooth.frag", {"tensorTmp", "abstractionCtrl", "edges"},
                          {"tensor", "flowEdges"}, {"VERTICAL"}),
                     {detail}),
        withControls(pass("adaptiveSmoothH", "Edge-stopped tensor smoothing H", o + "adaptive_smooth.frag",
                          {"tensor", "abstractionCtrl"}, {"tensorTmp"}, {"HORIZONTAL"}),
                     {detail, shape}),
        withControls(pass("adaptiveSmoothV", "Edge-stopped tensor smoothing V, adaptive tangent flow",
                          o + "adaptive_smooth.frag", {"tensorTmp", "abstractionCtrl"}, {"flow"},
                          {"VERTICAL"}),
                     {detail, shape}),
        withControls(pass("noiseAdvection", "Coherent noise advection, brush noise",
                          o + "noise_advection.frag",
                          {"noiseCoords", "velocity", "linearDepth", "pigmentCtrl", "abstractionCtrl"},
                          {"noiseCoords", "brushNoise"}),
                     {detail, density}),
        withControls(pass("pigmentApplication", "Pigment application (paint load, thin paint)",
                          o + "pigment_application.frag",
                          {"stylization", "brushNoise", "substrate", "pigmentCtrl", "paintMask"},
                          {"paint", "paintMask"}),
                     {application, density}),
        withControls(
            pass("flowSmoothing", "Flow-aligned smoothing of colour and noise, dry brush, compose",
                 o + "flow_smoothing.frag",
                 {"paint", "flow", "abstractionCtrl", "stylization", "substrate", "pigmentCtrl", "paintMask"},
                 {"paint", "stylization", "paintMask"}),
            {blending, application}),
        withControls(
            pass("substrateDistortion", "Substrate distortion at edges", o + "substrate_distortion.frag",
                 {"stylization", "substrate", "substrateCtrl", "flowEdges", "linearDepth"}, {"stylization"}),
            {distortion}),
    };
    PassDecl lighting = pass("impastoLighting", "Impasto and impasto lighting", o + "impasto_lighting.frag",
                             {"output", "substrate", "paint", "paintMask"}, {"output"});
    lighting.replaces = "substrateLighting";
    s.passes.push_back(lighting);

    const std::string g = "Oil paint";
    s.params = ParamSet({
        decl::costKnob(number("paintStrokeLength", "Stroke length", 8.0, 0.1, 20.0, 0.1, 20.0, "px", true, g),
                       {2.0, 4.0, 8.0, 14.0, 20.0}),
        decl::costKnob(number("paintStrokeWidth", "Stroke width", 2.5, 1.2, 20.0, 1.2, 20.0, "px", true, g),
                       {1.2, 2.5, 5.0, 10.0, 20.0}),
        number("paintStrokeFidelity", "Stroke fidelity", 1.2, 0.0, 1.2, 0.0, 1.2, "", false, g),
        number("impasto", "Impasto (bump scale)", 60.0, 0.0, 200.0, 0.0, 200.0, "", false, g),
        number("brushScale", "Brush scale", 0.75, 0.1, 4.0, 0.25, 2.0, "", false, g),
        number("brushMicro", "Brush bristles", 2.0, 0.0, 8.0, 0.0, 4.0, "", false, g),
        number("paintSmoothing", "Colour smoothing", 0.1, 0.0, 1.0, 0.0, 0.3, "", false, g),
        number("gapsOverlapsWidth", "Gaps and overlaps width", 3.0, 1.0, 10.0, 1.0, 10.0, "px", true, g),
        number("drybrushThreshold", "Dry-brush threshold", 12.0, 0.0, 20.0, 0.0, 20.0, "", false, g),
        number("substrateDistortion", "Substrate distortion", 1.5, 0.0, 100.0, 0.0, 10.0, "px", true, g),
    });
    s.params.describe({
        {"paintStrokeLength", "How long each brush stroke is, drawn along the forms of the picture."},
        {"paintStrokeWidth", "How wide the strokes are: wider strokes lose more detail across the forms."},
        {"paintStrokeFidelity",
         "How closely the strokes keep to edges: high keeps outlines, low paints over them."},
        {"impasto",
         "How thick the paint stands off the canvas: the height of the strokes' ridges and highlights."},
        {"brushScale", "The size of the brush marks inside each stroke."},
        {"brushMicro", "How strongly the bristle texture shows inside the strokes."},
        {"paintSmoothing", "Smooths the colour before the strokes are laid, merging small colour changes."},
        {"gapsOverlapsWidth", "How far strokes leave canvas gaps or overlap at the edges of shapes."},
        {"drybrushThreshold", "How readily a dry brush skips over the canvas weave, leaving it bare."},
        {"substrateDistortion", "How much the canvas weave breaks up the outlines of the paint."},
    });
    s.effects = {
        {"Pigment variation (hue shift)", {ControlMap::Pigment, 0}},
        {"Dry brush / paint load (application)", {ControlMap::Pigment, 1}},
        {"Paint density (thick / thin paint)", {ControlMap::Pigment, 2}},
        {"Canvas distortion at stroke edges", {ControlMap::Substrate, 0}},
        {"Substrate U inclination", {ControlMap::Substrate, 1}, false},
        {"Substrate V inclination", {ControlMap::Substrate, 2}, false},
        {"Edge intensity", {ControlMap::Edge, 0}, false},
        {"Edge width", {ControlMap::Edge, 1}, false},
        {"Gaps and overlaps", {ControlMap::Edge, 2}},
        {"Stroke width", {ControlMap::Abstraction, 0}},
        {"Stroke fidelity (looser where positive)", {ControlMap::Abstraction, 1}},
        {"Stroke length", {ControlMap::Abstraction, 2}},
    };
    return s;
}

} // namespace easel
