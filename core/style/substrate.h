#pragma once
// Paper (substrate) textures: RG = slope (0.5 flat), B = height (valleys low). GL-free.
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

} // namespace easel
