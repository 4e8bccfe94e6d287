// Oil 5-6/12, Gaussian smoothing of the structure tensor, separable (HORIZONTAL, then VERTICAL), sigma =
// paintStrokeWidth (x render scale) x max(1 + abstraction.R, 0.1), within 0.5..40 px, over 1.5 sigma a side (the
// truncated Gaussian is renormalised; a smoother tensor gains nothing visible from the tails).
// Every tap is a texel fetch (clamp addressing): on llvmpipe a bilinear fetch costs four texel reads, so
// reading pairs of taps with one bilinear fetch (the GPU trick) costs twice as much; the default width costs
// 9 fetches a pass. A (the pixel's Lab L) is passed through unsmoothed.
// The VERTICAL pass also takes the tangent flow of the smoothed tensor (tangentFlow in oil_common.glsl) and
// smooths the Sobel edges along it: a Gaussian of sigma 1 px (x render scale) on the straight line through
// the pixel, 3 bilinear taps at 0 and +-1.5 sigma (weights of a sigma-1 Gaussian there). Edges that follow the
// image structure stay; speckle across it fades. The result (flowEdges) masks the substrate distortion.
#include "../common/common.glsl"
#include "oil_common.glsl"

#ifdef HORIZONTAL
uniform sampler2D u_tensor;
#define SOURCE u_tensor
const ivec2 kAxis = ivec2(1, 0);
layout(location = 0) out vec4 o_tensorTmp;
#else
uniform sampler2D u_tensorTmp;
uniform sampler2D u_edges;
#define SOURCE u_tensorTmp
const ivec2 kAxis = ivec2(0, 1);
layout(location = 0) out vec4 o_tensor;
layout(location = 1) out vec4 o_flowEdges;
#endif
uniform sampler2D u_abstractionCtrl;
#ifdef BAKED_u_paintStrokeWidth // a constant when baked (Renderer::setBakePolicy)
const float u_paintStrokeWidth = float(BAKED_u_paintStrokeWidth); // px, x render scale
#else
uniform float u_paintStrokeWidth;
#endif

void main() {
    ivec2 p = pixelCoord();
#if defined(LIVE_ABSTRACTION_DETAIL)
    float width = controlAt(u_abstractionCtrl, p).r;
#else
    const float width = 0.0; // nothing in the scene drives abstraction.detail
#endif
    float sigma = clamp(sane(u_paintStrokeWidth, 0.0, 1e3) * max(1.0 + width, 0.1), 0.5, 40.0);
    int radius = int(ceil(1.5 * sigma));
    ivec2 last = textureSize(SOURCE, 0) - 1;
    vec4 centre = finiteOr0(texelFetch(SOURCE, p, 0));
    vec4 sum = centre;
    float wsum = 1.0;
    for (int i = 1; i <= radius; ++i) {
        float w = gaussian(float(i), sigma);
        sum += w * (finiteOr0(texelFetch(SOURCE, clamp(p + i * kAxis, ivec2(0), last), 0)) +
                    finiteOr0(texelFetch(SOURCE, clamp(p - i * kAxis, ivec2(0), last), 0)));
        wsum += 2.0 * w;
    }
    vec4 tensor = finiteOr0(vec4(sum.rgb / wsum, centre.a)); // A (the pixel's Lab L) is not smoothed
#ifdef HORIZONTAL
    o_tensorTmp = tensor;
#else
    o_tensor = tensor;
    vec2 x = vec2(p) + 0.5;
    vec2 t = tangentFlow(tensor.rgb).xy;
    vec2 o = t * sane(u_renderScale, 0.25, 2.0) * 1.5;
    float w = gaussian(1.5, 1.0);
    float edges = sane(texelFetch(u_edges, p, 0).r, 0.0, 1e3) +
                  w * (sane(textureLod(u_edges, (x + o) / u_targetSize, 0.0).r, 0.0, 1e3) +
                       sane(textureLod(u_edges, (x - o) / u_targetSize, 0.0).r, 0.0, 1e3));
    o_flowEdges = vec4(edges / (1.0 + 2.0 * w), 0.0, 0.0, 1.0);
#endif
}
