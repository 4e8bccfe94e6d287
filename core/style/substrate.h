#pragma once
// Paper (substrate) textures: RG = slope (0.5 flat), B = height (valleys low). GL-free.
#include "scene/camera_view.h"
#include "scene/image.h"

#include <cstdint>
#include <string>
#include <vector>

namespace easel {

// The procedural papers. Their fibres run along the texture's x axis (as in a machine-made sheet).
enum class PaperKind { ColdPress, HotPress, Rough, Canvas };

// The option names of the framework's `substrateKind` parameter, in PaperKind order:
// "coldPress", "hotPress", "rough", "canvas".
const std::vector<std::string>& paperKindNames();
// PaperKind for an option name; ColdPress for an unknown one.
PaperKind paperKindFromName(const std::string& name);

// A seamless procedural paper, `size` x `size` (rounded up to a multiple of 8), 3 channels. Height is
// white noise through anisotropic Gaussian blurs (periodic over the tile, so it tiles exactly), three
// octaves per kind; canvas is a plain weave with an 8-texel thread period. Cold press is fitted to a
// real cold-press scan: height std 0.106, slope std 0.050 (x) / 0.085 (y), mean |dSlope| along x 0.031.
Image makeProceduralPaper(PaperKind kind = PaperKind::ColdPress, int size = 512, uint32_t seed = 7);

// Any grey height map (channel 0, or luminance of RGB) to a substrate: slopes from central differences with
// wrap-around so that tiling stays seamless.
Image paperFromHeight(const Image& height);

// Statistics of a substrate (as the tests and docs state them): standard deviations of height (B) and of
// the slopes (R = x, G = y), and the mean |R(x+1, y) - R(x, y)| (horizontal mean |dSlope|).
struct PaperStats {
    double heightStd = 0.0, slopeStdX = 0.0, slopeStdY = 0.0, meanDSlopeX = 0.0;
};
PaperStats measurePaper(const Image& substrate);

// Camera-following paper (the framework's substrateMotion = camera): the paper lies on the plane through a
// world anchor facing the camera, so a pan moves it with the scene at the anchor's depth and a dolly or zoom
// scales it. `anchorPx` is the anchor's position in a target of `targetSize` pixels (origin bottom left,
// as the passes' pixel coordinates), `pixelsPerUnit` the target pixels one world unit covers at the
// anchor's depth. Invalid (the passes fall back to screen-fixed paper) when the anchor is not in front of
// the camera or the numbers are not finite.
struct PaperPlacement {
    glm::vec2 anchorPx{0.0f};
    float pixelsPerUnit = 0.0f;
    bool valid = false;
};
PaperPlacement cameraPaperPlacement(const ViewCamera& camera, glm::vec2 targetSize,
                                    glm::vec3 anchor = glm::vec3(0.0f));
// Paper texels per world unit at the anchor, before the octave blend: the zoom z = pixelsPerUnit /
// (kPaperTexelsPerUnit x pixels per texel); the passes blend the paper at z / 2^floor(log2 z) and half
// that, so the grain on screen stays between 0.5x and 2x the screen-fixed paper's at every zoom.
inline constexpr float kPaperTexelsPerUnit = 256.0f;

} // namespace easel
