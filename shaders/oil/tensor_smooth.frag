// Oil 7-8/21, Gaussian smoothing of the structure tensor, separable (HORIZONTAL, then VERTICAL), sigma =
// paintStrokeWidth (x render scale) x max(1 + abstraction.R, 0.1), within 0.5..40 px, over 1.5 sigma a side (the
// truncated Gaussian is renormalised; a smoother tensor gains nothing visible from the tails).
// Pairs of taps are read with one bilinear fetch at their weighted centre (exact for a linear filter), so
// the default width costs 5 fetches a pass. A (the pixel's Lab L) is passed through unsmoothed.
#include "../common/common.glsl"
#include "oil_common.glsl"

#ifdef HORIZONTAL
uniform sampler2D u_tensor;
#define SOURCE u_tensor
const vec2 kAxis = vec2(1.0, 0.0);
#else
uniform sampler2D u_tensorTmp;
#define SOURCE u_tensorTmp
const vec2 kAxis = vec2(0.0, 1.0);
#endif
uniform sampler2D u_abstractionCtrl;
uniform float u_paintStrokeWidth; // px, x render scale

#ifdef HORIZONTAL
layout(location = 0) out vec4 o_tensorTmp;
#define RESULT o_tensorTmp
#else
layout(location = 0) out vec4 o_tensor;
#define RESULT o_tensor
#endif

void main() {
    ivec2 p = pixelCoord();
    float width = controlAt(u_abstractionCtrl, p).r;
    float sigma = clamp(sane(u_paintStrokeWidth, 0.0, 1e3) * max(1.0 + width, 0.1), 0.5, 40.0);
    int radius = int(ceil(1.5 * sigma));
    vec2 x = vec2(p) + 0.5;
    vec4 sum = finiteOr0(texelFetch(SOURCE, p, 0));
    float wsum = 1.0;
    for (int i = 1; i <= radius; i += 2) {
        float w1 = gaussian(float(i), sigma), w2 = i + 1 <= radius ? gaussian(float(i + 1), sigma) : 0.0;
        float w = w1 + w2;
        float o = float(i) + w2 / w;
        sum += w * (finiteOr0(textureLod(SOURCE, (x + o * kAxis) / u_targetSize, 0.0)) +
                    finiteOr0(textureLod(SOURCE, (x - o * kAxis) / u_targetSize, 0.0)));
        wsum += 2.0 * w;
    }
    vec4 centre = finiteOr0(texelFetch(SOURCE, p, 0));
    RESULT = finiteOr0(vec4(sum.rgb / wsum, centre.a)); // A (the pixel's Lab L) is not smoothed
}
