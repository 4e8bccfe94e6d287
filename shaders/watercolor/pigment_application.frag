// Watercolor 7/8, pigment application: dry brush and granulation. Skipped where alpha < 0.01.
// d = h + a (h = paper height, substrate.B; a = application, pigment.G).
//  * dry brush (d < 0): lerp(c, paper, saturate(|d| T)), T = 20 - drybrushThreshold: paper shows in the
//    valleys the thin paint does not reach.
//  * granulation (d >= 0): a' = |a| + 0.2; a' = lerp(a', 5a', luma(c)); h' = 0.2h + 0.8;
//    c' = c^(1 + D a' (1 - h')), D = pigmentDensity; blended back to c by saturate(5 |c - paper|).
#include "../common/common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_substrate;
uniform sampler2D u_pigmentCtrl;
uniform float u_pigmentDensity;
uniform float u_drybrushThreshold;
uniform vec3 u_substrateColor;

layout(location = 0) out vec4 o_stylization;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    o_stylization = c;
    if (c.a < 0.01) return;
    float h = clamp(finiteOr0(texelFetch(u_substrate, p, 0)).b, 0.0, 1.0);
    float a = clamp(finiteOr0(texelFetch(u_pigmentCtrl, p, 0)).g, -10.0, 10.0);
    vec3 paper = clamp(u_substrateColor, 0.0, 1.0);
    vec3 rgb = clamp(c.rgb, 0.0, 1.0);
    float d = h + a;
    if (d < 0.0) {
        float T = clamp(20.0 - (isnan(u_drybrushThreshold) ? 15.0 : u_drybrushThreshold), 0.0, 1e4);
        rgb = mix(rgb, paper, clamp(abs(d) * T, 0.0, 1.0));
    } else {
        float D = clamp(isnan(u_pigmentDensity) ? 5.0 : u_pigmentDensity, 0.0, 1e4);
        float ap = abs(a) + 0.2;
        ap = mix(ap, 5.0 * ap, luma(rgb));
        float hp = 0.2 * h + 0.8;
        vec3 granulated = pow(max(rgb, vec3(1e-6)), vec3(clamp(1.0 + D * ap * (1.0 - hp), 0.0, 64.0)));
        rgb = mix(rgb, granulated, clamp(5.0 * length(rgb - paper), 0.0, 1.0));
    }
    o_stylization = finiteOr0(vec4(rgb, c.a));
}
