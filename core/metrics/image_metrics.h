#pragma once
// Error of an image against a reference, for the speed/accuracy ladder (issue 16). Both compare the
// displayed values: RGB clamped to 0..1 (non-finite values count as 0); alpha is ignored.
#include "scene/image.h"

namespace easel {

// Peak signal-to-noise ratio over R, G and B, in dB: 10 log10(1 / MSE). Identical images give
// kPsnrIdentical (not infinity, so that the value stays finite in JSON and plots). Throws
// std::invalid_argument when the sizes differ or an image has fewer than 3 channels.
constexpr double kPsnrIdentical = 100.0;
double psnr(const Image& a, const Image& b);
double meanSquaredError(const Image& a, const Image& b);

// Structural similarity (Wang et al. 2004) of the luma (Rec. 709 weights), with a `window` x `window`
// box window at every position, C1 = 0.01^2, C2 = 0.03^2, averaged over all window positions. An image
// smaller than the window is one window. 1 = identical. Throws as psnr() does.
double ssim(const Image& a, const Image& b, int window = 8);

} // namespace easel
