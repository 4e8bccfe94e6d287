// Oil 10/13, pigment application (pigment.G = a) and the canvas under thin paint. The brush noise is first
// pre-smoothed: a Gaussian of sigma 0.5 px (the centre and its four neighbours; the diagonal weights, e^-4,
// are dropped), so the bristle grain does not alias when the flow smoothing samples it between texels. Dry
// brush (a < 0): the brush only touches the high weave of the canvas and the ridges of its own bristle noise:
// d = (h + n) / 2 + a (h = canvas height, n = the smoothed brush noise, both about 0..1); where d < 0 the
// paint is lowered by t = saturate(-d x (20 - drybrushThreshold)): mask x (1 - t). A heavier load (a > 0)
// lays more paint: mask + 0.5 a. Then the canvas shows through thin paint: rgb = lerp(canvas, rgb,
// saturate(mask)). Writes paint = (rgb, smoothed noise) for the flow smoothing, and the mask.
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_brushNoise;
uniform sampler2D u_substrate;
uniform sampler2D u_pigmentCtrl;
uniform sampler2D u_paintMask;
uniform vec3 u_substrateColor;
uniform float u_drybrushThreshold;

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
    float a = controlAt(u_pigmentCtrl, p).g;
    if (mask > 0.0 && a != 0.0) {
        if (a < 0.0) {
            float h = clamp(finiteOr0(texelFetch(u_substrate, p, 0)).b, 0.0, 1.0);
            float d = 0.5 * (h + clamp(n, 0.0, 1.0)) + a;
            float sharpness = 20.0 - sane(u_drybrushThreshold, 0.0, 20.0);
            mask *= 1.0 - clamp(-d * sharpness, 0.0, 1.0);
        } else {
            mask += 0.5 * a;
        }
    }
    mask = clamp(mask, 0.0, 4.0);
    vec3 rgb = mix(clamp(u_substrateColor, 0.0, 1.0), clamp(c.rgb, 0.0, 1.0), clamp(mask, 0.0, 1.0));
    o_paint = finiteOr0(vec4(rgb, n));
    o_paintMask = vec4(mask, 0.0, 0.0, 1.0);
}
