#pragma once
// Style declarations: a style is its passes, its extra targets and its global parameters, plus a folder of
// shaders. The renderer, the parameter panel, presets, `--param` and the file format all read these.
#include "scene/control.h"
#include "style/param.h"

#include <string>
#include <vector>

namespace easel {

enum class TargetFormat { RGBA8, RGBA16F, RGBA32F, RG16F, R16F, Depth32F };
enum class TargetSize {
    Scaled, // viewport x render scale (internal targets)
    Output, // viewport size (anti-aliased output and present)
    Fixed,  // TargetDecl::width x height, whatever the viewport (lookup tables, shadow atlases ...)
};

// What a target holds, for delivery (AOVs at the output size, app/aov.h) and colour management:
//   Colour  display-referred colour: resampled by area, converted by the output colour transform
//   Data    other continuous values (lighting, slopes, blurs): resampled by area, written as computed
//   Control control values, masks and flags: nearest sample (a value is never blended with another)
//   Depth   depths: the nearest surface (the minimum) over each delivered pixel
//   Motion  screen-space motion in pixels: nearest sample, rescaled to delivered pixels
enum class TargetKind { Colour, Data, Control, Depth, Motion };
const char* targetKindName(TargetKind k);

struct TargetDecl {
    std::string name; // shown in the debug view and accepted by --target
    TargetFormat format = TargetFormat::RGBA8;
    TargetSize size = TargetSize::Scaled;
    std::string description;
    int width = 0, height = 0; // TargetSize::Fixed only
    // Holds values outside 0..1 (signed controls, depth, velocity, edge magnitudes, light sums): never
    // lowered to 8 bits by a precision setting (style/quality.h).
    bool unbounded = false;
    TargetKind kind = TargetKind::Data;
};

enum class PassKind {
    Scene,      // rasterises the scene into its outputs (the multi-target scene pass)
    Fullscreen, // a full-screen fragment shader: samples its inputs, writes its outputs
};

struct PassDecl {
    std::string name;  // e.g. "edgeDetection"
    std::string label; // e.g. "Edge detection"
    PassKind kind = PassKind::Fullscreen;
    std::string shader;               // fragment shader under shaders/, e.g. "framework/edge_detection.frag"
    std::vector<std::string> defines; // preprocessor defines for this pass's program variant
    std::vector<std::string> inputs;  // targets sampled, bound as `sampler2D u_<name>`
    std::vector<std::string> outputs; // targets written, in location order
    std::string enabledBy;            // optional Bool parameter that switches the pass (e.g. "antiAliasing")
    // A style pass that names a framework pass here runs in that pass's place instead of among the style
    // passes (oil's impasto lighting replaces substrate lighting). See framePasses().
    std::string replaces;
    // Control channels whose effects the pass computes (scene/live_controls.h). Its program variant gets
    // the define LIVE_<stem> (controlDefineStem: LIVE_ABSTRACTION_BLENDING) for each of them that is live in
    // the frame and leaves out the code of the others, whose value is then 0 in every pixel.
    std::vector<ControlChannel> controls;
    // Where none of these channels is live the pass changes nothing: it is then skipped. Such a pass reads
    // and writes its first target in place (framePasses checks it). Empty: the pass always runs.
    std::vector<ControlChannel> skipUnless;
};

// A control channel under the style's own effect name ("Bleeding" -> abstraction.blending).
struct EffectName {
    std::string label;
    ControlChannel channel;
    bool used = true; // false: the style declares the channel but nothing reads it ("not used by this style")
};

struct StyleDecl {
    std::string name;                // "watercolor"
    std::string label;               // "Watercolor"
    std::vector<TargetDecl> targets; // extra targets of the style
    std::vector<PassDecl> passes;    // style passes, run between edge detection and anti-aliasing
    ParamSet params;                 // global parameters of the style
    std::vector<EffectName> effects; // what the style calls each control channel (used or not)
};

// The framework around every style: its targets, the passes before the style (scene, adjust-load, edge
// detection) and after it (anti-aliasing, substrate lighting), and its parameters (colour adjustments,
// substrate, lighting, atmosphere, depth range).
struct FrameworkDecl {
    std::vector<TargetDecl> targets;
    std::vector<PassDecl> before;
    std::vector<PassDecl> after;
    ParamSet params;
};

const FrameworkDecl& frameworkDecl();
// Every pass of a frame with `style`, in order: the framework's passes before the style, the style's own
// passes, the framework's passes after it; a style pass with `replaces` set runs in place of the framework
// pass of that name. Throws std::invalid_argument when `replaces` names no framework pass, two style
// passes replace the same one, or a pass with `skipUnless` does not read and write its first target in
// place.
std::vector<PassDecl> framePasses(const StyleDecl& style);
// Every registered style, in menu order; "framework" (no style passes) is always the first.
const std::vector<StyleDecl>& styleDecls();
const StyleDecl* findStyle(const std::string& name);

// The declaration of a parameter by name, looked up in the framework first, then in `style`.
const ParamDecl* findParam(const StyleDecl& style, const std::string& name);
// The effect label for a channel in this style, or the canonical channel name when the style has none.
std::string effectLabel(const StyleDecl& style, ControlChannel c);
// Whether the style reads the channel (declared and used); the panels mark the others "not used by this
// style".
bool effectUsed(const StyleDecl& style, ControlChannel c);

} // namespace easel
