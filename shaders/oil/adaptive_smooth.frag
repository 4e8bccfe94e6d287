// Oil 7-8/12, structure-tensor smoothing adapted to the image, edge-stopped, separable (HORIZONTAL, then
// VERTICAL): a Gaussian of sigma = 2 x paintStrokeWidth x max(1 + abstraction.R, 0.1) (x render scale,
// 0.5..40 px) over the smoothed tensor, read at 3 taps a side out to 2 sigma: at the texels nearest to
// 2 sigma k / 3 (k = 1..3; at least k px), weighted by the Gaussian at their offsets (one texel each: on
// llvmpipe a fetch costs more than the arithmetic, and interpolating between two texels per tap cost
// 7 ms a pass at 960x540; the image moved by 51 dB on the demo, 41 dB on the 294k-triangle scene, where
// strokes turned a little differently, not less cleanly). Walking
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
    ivec2 last = textureSize(SOURCE, 0) - 1;
    float step = 2.0 * sigma / float(kTaps);
    for (int s = -1; s <= 1; s += 2) {
        for (int i = 1; i <= kTaps; ++i) {
            float o = max(floor(float(i) * step + 0.5), float(i));
            vec4 t = finiteOr0(texelFetch(SOURCE, clamp(p + s * int(o) * kAxis, ivec2(0), last), 0));
            if (abs(t.a - centre.a) > tau) break;
            float w = gaussian(o, sigma);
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
