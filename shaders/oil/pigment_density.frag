// Oil 2/21, pigment variation and density. Variation (pigment.R): the hue turns by 35 deg per unit in YIQ
// (luma kept, within +-1.5 units). Density d = pigment.B: more pigment is denser, darker paint laid thicker:
// c' = c^(1 + d) and mask += d for d > 0 (the reference's rho = lerp(1, 2, d), mask += d); less is thinner
// paint: the mask (the amount of paint) scales by 1 + d, so the canvas shows through (compose) and the relief
// flattens; d <= -1 leaves bare canvas. The mask is kept within 0..4.
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_pigmentCtrl;
uniform sampler2D u_paintMask;

layout(location = 0) out vec4 o_stylization;
layout(location = 1) out vec4 o_paintMask;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    vec4 ctrl = controlAt(u_pigmentCtrl, p);
    float mask = sane(texelFetch(u_paintMask, p, 0).r, 0.0, 4.0);
    vec3 rgb = clamp(c.rgb, 0.0, 1.0);
    float variation = clamp(ctrl.r, -1.5, 1.5);
    if (variation != 0.0) {
        const mat3 toYiq = mat3(0.299, 0.596, 0.211, 0.587, -0.274, -0.523, 0.114, -0.322, 0.312);
        const mat3 toRgb = mat3(1.0, 1.0, 1.0, 0.956, -0.272, -1.106, 0.621, -0.647, 1.703);
        vec3 yiq = toYiq * rgb;
        float a = radians(35.0) * variation;
        yiq.yz = mat2(cos(a), sin(a), -sin(a), cos(a)) * yiq.yz;
        rgb = clamp(toRgb * yiq, 0.0, 1.0);
    }
    float d = ctrl.b;
    if (mask > 0.0) {
        if (d > 0.0) {
            rgb = pow(max(rgb, vec3(1e-6)), vec3(1.0 + d));
            mask += d;
        } else {
            mask *= max(1.0 + d, 0.0);
        }
    }
    o_stylization = finiteOr0(vec4(rgb, c.a));
    o_paintMask = vec4(clamp(mask, 0.0, 4.0), 0.0, 0.0, 1.0);
}
