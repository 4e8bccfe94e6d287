// Charcoal 6/12, mixing: k = saturate(m 3^(m + 1)), m = offset.r (the spread mixing control);
// b = lerp(c, blend, k); the darker (lower luma) of b and c is kept, so mixing only ever drags dark
// charcoal into the light, never lightens a stroke.
#include "../common/common.glsl"
#include "charcoal_common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_blend;
uniform sampler2D u_offset;

layout(location = 0) out vec4 o_stylization;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    o_stylization = c;
    float m = sane(texelFetch(u_offset, p, 0).r, 0.0, 10.0);
    if (m <= 0.0) return;
    float k = clamp(m * pow(3.0, m + 1.0), 0.0, 1.0);
    vec3 b = mix(c.rgb, finiteOr0(texelFetch(u_blend, p, 0)).rgb, k);
    o_stylization = finiteOr0(vec4(luma(b) < luma(c.rgb) ? b : c.rgb, c.a));
}
