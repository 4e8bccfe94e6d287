// Charcoal 4/12 and 5/12, the wide Gaussian of the stylized image into `blend` (HORIZONTAL, then VERTICAL):
// radius r = (2 - saturate(offset.r)) x mixingRadius (x render scale; the reference's 30 px), sigma = r / 2,
// so more mixing blends over a shorter distance. At most 25 taps per direction: taps lie `step` pixels apart
// (step = max(1, ceil(r / 12))) and, when step > 1, each one is a bilinear fetch halfway between two texels
// (the average of a pair), weighted by the Gaussian at its centre; the error against the full Gaussian is
// measured in tests/gpu/test_charcoal.cpp. The V pass runs only where mixing or smudging is set within the
// offset reach (offset.b after the spread; the only places that read `blend`), the H pass only where it is
// within that reach plus the V pass's radius (the tile grid's R); elsewhere `blend` is the unblurred image.
#include "../common/common.glsl"
#include "charcoal_common.glsl"

#if defined(HORIZONTAL)
uniform sampler2D u_stylization;
uniform sampler2D u_offsetTiles;
#define SOURCE u_stylization
const vec2 kDir = vec2(1.0, 0.0);
#else
uniform sampler2D u_blend;
uniform sampler2D u_stylization;
#define SOURCE u_blend
const vec2 kDir = vec2(0.0, 1.0);
#endif
uniform sampler2D u_offset;
uniform float u_mixingRadius; // x render scale

layout(location = 0) out vec4 o_blend;

void main() {
    ivec2 p = pixelCoord();
    vec4 off = finiteOr0(texelFetch(u_offset, p, 0));
#if defined(HORIZONTAL)
    if (tileFlags(u_offsetTiles, p, textureSize(u_stylization, 0)).r <= 0.0) {
#else
    if (off.b <= 0.0) {
#endif
        o_blend = finiteOr0(texelFetch(u_stylization, p, 0));
        return;
    }
    float r = (2.0 - clamp(off.r, 0.0, 1.0)) * sane(u_mixingRadius, 0.5, 120.0);
    float sigma = 0.5 * r;
    int step = max(1, int(ceil(r / 12.0)));
    int n = int(floor(r / float(step)));
    vec2 size = vec2(textureSize(SOURCE, 0));
    vec2 centre = vec2(p) + 0.5;
    vec4 c0 = finiteOr0(texelFetch(SOURCE, p, 0));
    vec3 sum = c0.rgb;
    float wsum = 1.0;
    float pairOffset = step > 1 ? 0.5 : 0.0;
    for (int k = 1; k <= n; ++k) {
        float o = float(k * step) + pairOffset;
        float w = exp(-o * o / (2.0 * sigma * sigma));
        vec3 plus = finiteOr0(texture(SOURCE, (centre + kDir * o) / size)).rgb;
        vec3 minus = finiteOr0(texture(SOURCE, (centre - kDir * o) / size)).rgb;
        sum += w * (plus + minus);
        wsum += 2.0 * w;
    }
    o_blend = finiteOr0(vec4(sum / wsum, c0.a));
}
