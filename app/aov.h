#pragma once
// Render targets as delivered files. Every target is delivered at the output size (--size), whatever the
// render scale, resampled as its declaration says (style/style.h, TargetKind): Colour and Data by area
// average, Control by nearest sample, Depth by the minimum (the nearest surface), Motion by nearest sample
// rescaled to delivered pixels. Fixed-size targets (lookup tiles) are not images of the frame: they are
// written as they are with --target and are not AOVs.
//
// AOVs are the parts of one multi-part OpenEXR, in compositing convention: the first part, "rgba", holds
// the render's own target as R, G, B, A plus Z (camera-space depth: the distance along the view axis in
// scene units, 1e10 where nothing was drawn, 32-bit float); every further part is named after its target
// with channels "<target>.R", ".G", ".B", ".A" (as many as it has), half float where the target has 16
// bits or fewer, 32-bit float otherwise. Colour targets are converted by the output colour transform;
// the others are written as computed (negative values kept).
#include "io/colour.h"
#include "io/exr_file.h"
#include "render/renderer.h"

#include <string>
#include <vector>

namespace easel::app {

// The graph's target `name`, or null.
const render::TargetInfo* targetInfo(const render::PassGraph& graph, const std::string& name);

// Z where no surface was drawn (as Blender writes it): far beyond any scene, and finite.
inline constexpr float kBackgroundZ = 1e10f;

// The targets to write: `requested` ("all" = every target of the graph that is an image of the frame)
// after `first` (the render's own target), without repeats. Throws naming an unknown target and listing
// the available ones, or naming a fixed-size target.
std::vector<std::string> aovTargets(const render::PassGraph& graph, const std::string& first,
                                    const std::vector<std::string>& requested);

// `src` (RGBA floats) at w x h, filtered for `kind` (above). Motion's first two channels are scaled by the
// size ratio per axis. The same size returns `src` unchanged. No GL.
Image resampleTarget(const Image& src, int w, int h, TargetKind kind);
// Camera-space depth (positive, scene units) from hardware depth (channel 0, 0..1) under `projection`:
// one channel, kBackgroundZ where the depth is 1 (cleared) or the result is not a finite positive distance.
Image cameraDepth(const Image& hardwareDepth, const glm::mat4& projection);

// Target `name` read back at the delivery size (the graph's output extent), resampled by its kind.
Image deliveredTarget(const render::Renderer& renderer, const std::string& name);

struct AovLayer {
    std::string name;
    TargetFormat format = TargetFormat::RGBA8;
    TargetKind kind = TargetKind::Data;
    Image image; // at the delivery size, float RGBA
};
// Reads the targets back at the delivery size (on the thread that owns the GL context), and Z from the
// depth target (empty image when the graph has none).
struct AovFrame {
    std::vector<AovLayer> layers;
    Image z;
};
AovFrame readAovFrame(const render::Renderer& renderer, const std::vector<std::string>& targets);

// Writes the frame atomically to `path` (.exr) in the convention above, `colour` applied to the Colour
// layers; no GL. Throws std::runtime_error naming the file and problem.
void writeAovExr(const std::string& path, const AovFrame& frame, const ColourTransform& colour,
                 const FileMetadata& meta);

} // namespace easel::app
