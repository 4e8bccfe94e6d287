// Charcoal 2/12 and 3/12, the depth-aware spread of the offset controls (HORIZONTAL, then VERTICAL), so that
// mixing and smudging fade out around the painted polygons instead of stopping at them. 81 taps at render
// scale 1 (-40..40 px, x render scale, at most 161), Gaussian with sigma = S (1 + c), S = smudgeSpread x
// render scale, c = the larger control of source and destination (at most 2). A tap takes the source's
// controls when the source carries any and is not behind the destination (depth_src - 0.02 <= depth_dst
// in linear depth: a near object's smudge spreads over what lies behind it, a far one's never over a near
// object); otherwise it takes the destination's own, so nothing changes where nobody painted. (The
// reference kept a "blend" flag that was set by one tap and never reset, so every later tap of the pixel
// blended; here each tap decides for itself.) B and A carry the flags of the tile grid (an abstraction /
// edge control is set within the reach box around the pixel, charcoal_common.glsl): where B is 0, every tap
// would be the destination's own zero, so the loop is skipped.
#include "../common/common.glsl"
#include "charcoal_common.glsl"

uniform sampler2D u_offset;
uniform sampler2D u_linearDepth;
#if defined(HORIZONTAL)
uniform sampler2D u_offsetTiles;
#endif
uniform float u_smudgeSpread; // x render scale

layout(location = 0) out vec4 o_offset;

#if defined(HORIZONTAL)
const ivec2 kDir = ivec2(1, 0);
#else
const ivec2 kDir = ivec2(0, 1);
#endif
const float kBehind = 0.02;

void main() {
    ivec2 p = pixelCoord();
    ivec2 last = textureSize(u_offset, 0) - 1;
    int reach = spreadReach();
    vec4 dst = finiteOr0(texelFetch(u_offset, p, 0));
#if defined(HORIZONTAL)
    vec2 flags = tileFlags(u_offsetTiles, p, last + 1).ba;
#else
    vec2 flags = dst.ba; // the H pass's copy of the tile flags
#endif
    if (flags.x <= 0.0) { // no mixing or smudging in reach: every tap is the destination's own (zero)
        o_offset = vec4(0.0, 0.0, flags);
        return;
    }
    vec2 d = clamp(dst.rg, 0.0, 10.0);
    float dstDepth = sane(texelFetch(u_linearDepth, p, 0).r, -1e4, 1e4);
    float S = sane(u_smudgeSpread, 0.1, 80.0);
    float dstC = min(max(d.x, d.y), 2.0);
    vec2 sum = d; // a = 0: weight 1
    float wsum = 1.0;
    for (int a = -reach; a <= reach; ++a) {
        if (a == 0) continue;
        ivec2 q = clamp(p + kDir * a, ivec2(0), last);
        vec2 src = clamp(finiteOr0(texelFetch(u_offset, q, 0)).rg, 0.0, 10.0);
        float c = max(dstC, min(max(src.x, src.y), 2.0));
        float sigma = S * (1.0 + c);
        float w = exp(-float(a * a) / (2.0 * sigma * sigma));
        bool carries = src.x > 0.0 || src.y > 0.0;
        bool behind = sane(texelFetch(u_linearDepth, q, 0).r, -1e4, 1e4) - kBehind > dstDepth;
        sum += w * ((carries && !behind) ? src : d);
        wsum += w;
    }
    o_offset = finiteOr0(vec4(sum / wsum, flags));
}
