#pragma once
// Paper (substrate) textures: RG = slope (0.5 flat), B = height (valleys low). GL-free.
#include "scene/image.h"

#include <cstdint>
#include <string>

namespace easel {

// A seamless procedural paper: fibrous fBm value noise, `size` x `size`, 3 channels.
Image makeProceduralPaper(int size = 512, uint32_t seed = 7);

// Any grey height map (channel 0, or luminance of RGB) to a substrate: slopes from central differences with
// wrap-around so that tiling stays seamless.
Image paperFromHeight(const Image& height);

} // namespace easel
