// Oil 5-6/13, Gaussian smoothing of the structure tensor, separable (HORIZONTAL, then VERTICAL), sigma =
// paintStrokeWidth (x render scale) x max(1 + abstraction.R, 0.1), within 0.5..40 px, over 1.5 sigma a side (the
// truncated Gaussian is renormalised; a smoother tensor gains nothing visible from the tails).
// Pairs of taps are read with one bilinear fetch at their weighted centre (exact for a linear filter), so
// the default width costs 5 fetches a pass. A (the pixel's Lab L) is passed through unsmoothed.
// The VERTICAL pass also takes the tangent flow of the smoothed tensor (tangentFlow in oil_common.glsl) and
// smooths the Sobel edges along it: a Gaussian of sigma 1 px (x render scale) on the straight line through
// the pixel, 3 bilinear taps at 0 and +-1.5 sigma (weights of a sigma-1 Gaussian there). Edges that follow the
// image structure stay; speckle across it fades. The result (flowEdges) masks the substrate distortion.
#include "../common/common.glsl"
#include "oil_common.glsl"

#ifdef HORIZONTAL
uniform sampler2D u_tensor;
#define SOURCE u_tensor
const vec2 kAxis = vec2(1.0, 0.0);
layout(location = 0) out vec4 o_tensorTmp;
#else
uniform sampler2D u_tensorTmp;
uniform sampler2D u_edges;
#define SOURCE u_tensorTmp
const vec2 kAxis = vec2(0.0, 1.0);
layout(location = 0) out vec4 o_tensor;
layout(location = 1) out vec4 o_flowEdges;
#endif
uniform sampler2D u_abstractionCtrl;
uniform float u_paintStrokeWidth; // px, x render scale

void main() {
    ivec2 p = pixelCoord();
    float width = controlAt(u_abstractionCtrl, p).r;
    float sigma = clamp(sane(u_paintStrokeWidth, 0.0, 1e3) * max(1.0 + width, 0.1), 0.5, 40.0);
    int radius = int(ceil(1.5 * sigma));
    vec2 x = vec2(p) + 0.5;
    vec4 centre = finiteOr0(texelFetch(SOURCE, p, 0));
    vec4 sum = centre;
    float wsum = 1.0;
    for (int i = 1; i <= radius; i += 2) {
        float w1 = gaussian(float(i), sigma), w2 = i + 1 <= radius ? gaussian(float(i + 1), sigma) : 0.0;
        float w = w1 + w2;
        float o = float(i) + w2 / w;
        sum += w * (finiteOr0(textureLod(SOURCE, (x + o * kAxis) / u_targetSize, 0.0)) +
                    finiteOr0(textureLod(SOURCE, (x - o * kAxis) / u_targetSize, 0.0)));
        wsum += 2.0 * w;
    }
    vec4 tensor = finiteOr0(vec4(sum.rgb / wsum, centre.a)); // A (the pixel's Lab L) is not smoothed
#ifdef HORIZONTAL
    o_tensorTmp = tensor;
#else
    o_tensor = tensor;
    vec2 t = tangentFlow(tensor.rgb).xy;
    vec2 o = t * sane(u_renderScale, 0.25, 2.0) * 1.5;
    float w = gaussian(1.5, 1.0);
    float edges = sane(texelFetch(u_edges, p, 0).r, 0.0, 1e3) +
                  w * (sane(textureLod(u_edges, (x + o) / u_targetSize, 0.0).r, 0.0, 1e3) +
                       sane(textureLod(u_edges, (x - o) / u_targetSize, 0.0).r, 0.0, 1e3));
    o_flowEdges = vec4(edges / (1.0 + 2.0 * w), 0.0, 0.0, 1.0);
#endif
}
