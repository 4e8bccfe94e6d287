// Charcoal 11/12, smudging: a finger or stump drags dark charcoal into the light. p = smudging + mixing
// (abstraction.R + abstraction.B, each read as 0..10). Where painted (p > 0.01):
// c' = lerp(c, darker(blend, edgeBlur), saturate(0.8 p)). Around it, where the spread smudging reaches
// (offset.g > 0.01): c' = lerp(c, darker(blend, c), saturate((0.5 + offset.r) 5 offset.g)).
// darker(a, b) is the one with the lower luma. (The reference keyed the second case on the mixing spread
// offset.r, so smudging alone never spread past its polygon, and let 0.8 p exceed 1, extrapolating past the
// smudge colour; both fixed.)
#include "../common/common.glsl"
#include "charcoal_common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_blend;
uniform sampler2D u_edgeBlur;
uniform sampler2D u_offset;
uniform sampler2D u_abstractionCtrl;

layout(location = 0) out vec4 o_stylization;

vec3 darker(vec3 a, vec3 b) { return luma(a) < luma(b) ? a : b; }

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    o_stylization = c;
    vec4 off = finiteOr0(texelFetch(u_offset, p, 0));
    if (off.b <= 0.0) return; // no abstraction control in reach
    vec4 a = texelFetch(u_abstractionCtrl, p, 0);
    float painted = sane(a.r, 0.0, 10.0) + sane(a.b, 0.0, 10.0);
    float smudge = sane(off.g, 0.0, 10.0), mixing = sane(off.r, 0.0, 10.0);
    vec3 blend = finiteOr0(texelFetch(u_blend, p, 0)).rgb;
    vec3 rgb = c.rgb;
    if (painted > 0.01)
        rgb = mix(rgb, darker(blend, finiteOr0(texelFetch(u_edgeBlur, p, 0)).rgb), clamp(0.8 * painted, 0.0, 1.0));
    else if (smudge > 0.01)
        rgb = mix(rgb, darker(blend, rgb), clamp((0.5 + mixing) * 5.0 * smudge, 0.0, 1.0));
    o_stylization = finiteOr0(vec4(rgb, c.a));
}
