// Watercolor 1/8, pigment variation and density. Variation (pigment.R): hue rotation in YIQ, 35 deg per
// unit (below). Density: rho = density + 1 (density = pigment.B); c' = c^rho, then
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
#if defined(LIVE_PIGMENT_VARIATION) || defined(LIVE_PIGMENT_DENSITY)
    vec4 ctrl = finiteOr0(texelFetch(u_pigmentCtrl, p, 0));
#else
    const vec4 ctrl = vec4(0.0); // nothing in the scene drives variation or density: 0 in every pixel
#endif
    float density = clamp(ctrl.b, -10.0, 10.0);
    float rho = density + 1.0;
    vec3 rgb = clamp(c.rgb, 0.0, 1.0);
    // Pigment variation (pigment.R): the wash drifts toward a second pigment, a hue rotation in YIQ
    // (luma kept) of 35 degrees per unit, +1 one way round the colour wheel, -1 the other (kept within
    // +-1.5 units).
    float variation = clamp(ctrl.r, -1.5, 1.5);
    if (variation != 0.0) {
        const mat3 toYiq = mat3(0.299, 0.596, 0.211, 0.587, -0.274, -0.523, 0.114, -0.322, 0.312);
        const mat3 toRgb = mat3(1.0, 1.0, 1.0, 0.956, -0.272, -1.106, 0.621, -0.647, 1.703);
        vec3 yiq = toYiq * rgb;
        float a = radians(35.0) * variation;
        yiq.yz = mat2(cos(a), sin(a), -sin(a), cos(a)) * yiq.yz;
        rgb = clamp(toRgb * yiq, 0.0, 1.0);
    }
    // pow(0, 0) is undefined: keep the base above 0 (rho >= 0 here).
    vec3 dense = pow(max(rgb, vec3(1e-6)), vec3(max(rho, 0.0)));
    rgb = mix(clamp(u_substrateColor, 0.0, 1.0), dense, clamp(rho, 0.0, 1.0));
    o_stylization = finiteOr0(vec4(rgb, c.a));
}
