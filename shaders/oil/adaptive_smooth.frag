// Oil 7-8/12, structure-tensor smoothing adapted to the image, edge-stopped, separable (HORIZONTAL, then
// VERTICAL): a Gaussian of sigma = 2 x paintStrokeWidth x max(1 + abstraction.R, 0.1) (x render scale,
// 0.5..40 px) over the smoothed tensor, read at 3 evenly spaced taps a side out to 2 sigma
// (each linearly interpolated between two texels). Walking
// out from the pixel, a side stops at the first tap whose lightness (Lab L/100, carried in the tensor's A)
// differs from the pixel's by more than tau = 0.1 / f, f = paintStrokeFidelity x (1 - abstraction.G)
// (0..2.4): at high fidelity the flow of one region does not leak into its neighbour, so strokes stop at
// edges; at 0 nothing stops (loose strokes that cross edges). Positive abstraction.G loosens, negative
// tightens. The HORIZONTAL pass passes A through; the VERTICAL one writes the adaptive tangent flow of the
// result (tangentFlow in oil_common.glsl: RG tangent, B anisotropy, A 1), the flow the strokes follow.
#include "../common/common.glsl"
#include "oil_common.glsl"

#ifdef HORIZONTAL
uniform sampler2D u_tensor;
#define SOURCE u_tensor
const ivec2 kAxis = ivec2(1, 0);
layout(location = 0) out vec4 o_tensorTmp;
#else
uniform sampler2D u_tensorTmp;
#define SOURCE u_tensorTmp
const ivec2 kAxis = ivec2(0, 1);
layout(location = 0) out vec4 o_flow;
#endif
uniform sampler2D u_abstractionCtrl;
uniform float u_paintStrokeWidth; // px, x render scale
uniform float u_paintStrokeFidelity;

// The source linearly interpolated at offset o px along the axis from the pixel's centre: two texel fetches
// (clamp addressing; on llvmpipe a bilinear fetch reads four texels, and its weights have 1/256 steps).
vec4 alongAxis(ivec2 p, float o) {
    float i0 = floor(o);
    float f = o - i0;
    ivec2 q = p + int(i0) * kAxis, last = textureSize(SOURCE, 0) - 1;
    return mix(finiteOr0(texelFetch(SOURCE, clamp(q, ivec2(0), last), 0)),
               finiteOr0(texelFetch(SOURCE, clamp(q + kAxis, ivec2(0), last), 0)), f);
}

void main() {
    ivec2 p = pixelCoord();
#if defined(LIVE_ABSTRACTION_DETAIL) || defined(LIVE_ABSTRACTION_SHAPE)
    vec4 ctrl = controlAt(u_abstractionCtrl, p);
#else
    const vec4 ctrl = vec4(0.0); // nothing drives detail or shape
#endif
    float sigma = clamp(2.0 * sane(u_paintStrokeWidth, 0.0, 1e3) * max(1.0 + ctrl.r, 0.1), 0.5, 40.0);
    float fidelity = clamp(sane(u_paintStrokeFidelity, 0.0, 1.2) * (1.0 - clamp(ctrl.g, -1.0, 1.0)), 0.0, 2.4);
    float tau = fidelity > 1e-3 ? 0.1 / fidelity : 1e9;
    vec4 centre = finiteOr0(texelFetch(SOURCE, p, 0));
    vec3 sum = centre.rgb;
    float wsum = 1.0;
    const int kTaps = 3;
    float step = 2.0 * sigma / float(kTaps);
    for (int s = -1; s <= 1; s += 2) {
        for (int i = 1; i <= kTaps; ++i) {
            vec4 t = alongAxis(p, float(s) * float(i) * step);
            if (abs(t.a - centre.a) > tau) break;
            float w = gaussian(float(i) * step, sigma);
            sum += w * t.rgb;
            wsum += w;
        }
    }
#ifdef HORIZONTAL
    o_tensorTmp = finiteOr0(vec4(sum / wsum, centre.a));
#else
    o_flow = finiteOr0(vec4(tangentFlow(finiteOr0(vec4(sum / wsum, 0.0)).rgb), 1.0));
#endif
}
