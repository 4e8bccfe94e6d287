// Watercolor 1/8, pigment density: rho = density + 1 (density = pigment.B); c' = c^rho, then
// c' = lerp(paper, c', saturate(rho)). Negative density dilutes toward the paper, positive darkens.
// (The reference port had its clamp arguments reversed; here rho is clamped properly, so pow never sees a
// negative exponent and a density of -1 or less is the bare paper.)
#include "../common/common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_pigmentCtrl;
uniform vec3 u_substrateColor;

layout(location = 0) out vec4 o_stylization;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = texelFetch(u_stylization, p, 0);
    float density = clamp(finiteOr0(texelFetch(u_pigmentCtrl, p, 0)).b, -10.0, 10.0);
    float rho = density + 1.0;
    vec3 rgb = clamp(c.rgb, 0.0, 1.0);
    // pow(0, 0) is undefined: keep the base above 0 (rho >= 0 here).
    vec3 dense = pow(max(rgb, vec3(1e-6)), vec3(max(rho, 0.0)));
    rgb = mix(clamp(u_substrateColor, 0.0, 1.0), dense, clamp(rho, 0.0, 1.0));
    o_stylization = finiteOr0(vec4(rgb, c.a));
}
