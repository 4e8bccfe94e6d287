// Watercolor 4/8, bleeding composite: t = saturate(5 * bleed.a); rgb = lerp(c, bleed.rgb, t);
// alpha += saturate(bleed.a) (kept in 0..1: bled colour over the paper counts as painted).
#include "../common/common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_bleeding;

layout(location = 0) out vec4 o_stylization;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = texelFetch(u_stylization, p, 0);
    vec4 b = finiteOr0(texelFetch(u_bleeding, p, 0));
    float mask = clamp(b.a, 0.0, 1.0);
    float t = clamp(5.0 * mask, 0.0, 1.0);
    vec3 rgb = mix(c.rgb, b.rgb, t);
    o_stylization = finiteOr0(vec4(rgb, clamp(c.a + mask, 0.0, 1.0)));
}
