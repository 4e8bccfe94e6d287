// Oil 10/12, pigment application: a heavier load (pigment.G = a > 0), thin paint (pigment.B < 0) scumbled
// on the canvas, and the canvas under thin paint. The brush noise is first pre-smoothed: a Gaussian of sigma
// 0.5 px (the centre and its four neighbours; the diagonal weights, e^-4, are dropped), so the bristle grain
// does not alias when the flow smoothing samples it between texels.
//  * A heavier load (a > 0) lays more paint: mask + 0.5 a. (A dry brush, a < 0, skips the canvas weave's
//    valleys: that is applied after the flow smoothing, flow_smoothing.frag, so the bare weave stays crisp.)
//  * Thin paint (density pigment.B = d < 0, the mask thinned in gaps_overlaps.frag) is scumbled: a thin,
//    dry layer catches on the high weave and bristle ridges and leaves the low ones: with s = (h + n) / 2
//    (h = canvas height substrate.B, n = the smoothed noise, both about 0..1),
//    mask x lerp(1, 2 smoothstep(0.25, 0.65, s), saturate(-d)) (about as much paint, redistributed).
// Then the canvas shows through thin paint: rgb = lerp(canvas, rgb, saturate(mask)). Writes paint = (rgb,
// smoothed noise) for the flow smoothing, and the mask.
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_brushNoise;
uniform sampler2D u_substrate;
uniform sampler2D u_pigmentCtrl;
uniform sampler2D u_paintMask;
uniform vec3 u_substrateColor;

layout(location = 0) out vec4 o_paint;
layout(location = 1) out vec4 o_paintMask;

float noiseAt(ivec2 q) { return finiteOr0(fetchClamped(u_brushNoise, q)).r; }

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    const float w = 0.135335283; // exp(-1 / (2 * 0.5^2))
    float n = (finiteOr0(texelFetch(u_brushNoise, p, 0)).r +
               w * (noiseAt(p + ivec2(1, 0)) + noiseAt(p + ivec2(-1, 0)) + noiseAt(p + ivec2(0, 1)) +
                    noiseAt(p + ivec2(0, -1)))) /
              (1.0 + 4.0 * w);
    n = clamp(n, -4.0, 5.0);
    float mask = sane(texelFetch(u_paintMask, p, 0).r, 0.0, 4.0);
#if defined(LIVE_PIGMENT_APPLICATION) || defined(LIVE_PIGMENT_DENSITY)
    vec4 pigment = controlAt(u_pigmentCtrl, p);
#else
    const vec4 pigment = vec4(0.0); // nothing drives application or density
#endif
    float thin = clamp(-pigment.b, 0.0, 1.0);
    if (mask > 0.0) {
        mask += 0.5 * max(pigment.g, 0.0);
        if (thin > 0.0) {
            float h = clamp(finiteOr0(texelFetch(u_substrate, p, 0)).b, 0.0, 1.0);
            float s = 0.5 * (h + clamp(n, 0.0, 1.0));
            mask *= mix(1.0, 2.0 * smoothstep(0.25, 0.65, s), thin);
        }
    }
    mask = clamp(mask, 0.0, 4.0);
    vec3 rgb = mix(clamp(u_substrateColor, 0.0, 1.0), clamp(c.rgb, 0.0, 1.0), clamp(mask, 0.0, 1.0));
    o_paint = finiteOr0(vec4(rgb, n));
    o_paintMask = vec4(mask, 0.0, 0.0, 1.0);
}
