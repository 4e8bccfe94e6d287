// Charcoal 12/12, pigment density (pigment.B, kept within +-10): c' = c^rho, rho = lerp(1, 2, ctrl) =
// 1 + ctrl (kept >= 0: the reference's pow saw negative exponents below -1), then
// c' = lerp(paper, c', saturate(1 + 0.2 ctrl)) and no channel lighter than the paper: positive darkens,
// negative lightens toward the paper.
#include "../common/common.glsl"
#include "charcoal_common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_pigmentCtrl;
uniform vec3 u_substrateColor;

layout(location = 0) out vec4 o_stylization;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    o_stylization = c;
    float ctrl = sane(texelFetch(u_pigmentCtrl, p, 0).b, -10.0, 10.0);
    if (ctrl == 0.0) return;
    vec3 paper = clamp(u_substrateColor, 0.0, 1.0);
    vec3 dense = pow(max(clamp(c.rgb, 0.0, 1.0), vec3(1e-6)), vec3(max(1.0 + ctrl, 0.0)));
    vec3 rgb = min(mix(paper, dense, clamp(1.0 + 0.2 * ctrl, 0.0, 1.0)), paper);
    o_stylization = finiteOr0(vec4(rgb, c.a));
}
