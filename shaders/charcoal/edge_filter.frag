// Charcoal 9/12, edge filter: softening where the mask is positive, c' = lerp(c, edgeBlur, saturate(3 mask));
// where it is negative (edgeCtrl.R < 0, the opposite of softening) the edge is sharpened instead,
// c' = c + (c - edgeBlur) saturate(3 |mask|), kept within 0..paper. Then the contour line:
// c' = c' (1 - contourDarkness x contour).
#include "../common/common.glsl"
#include "charcoal_common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_edgeBlur;
uniform sampler2D u_edgeBlurControl;
uniform float u_contourDarkness;
uniform vec3 u_substrateColor;

layout(location = 0) out vec4 o_stylization;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    vec4 ctl = finiteOr0(texelFetch(u_edgeBlurControl, p, 0));
    o_stylization = c;
    if (ctl.r == 0.0 && ctl.g <= 0.0) return;
    vec3 blurred = finiteOr0(texelFetch(u_edgeBlur, p, 0)).rgb;
    float k = clamp(3.0 * abs(ctl.r), 0.0, 1.0);
    vec3 rgb = c.rgb;
    if (ctl.r > 0.0)
        rgb = mix(rgb, blurred, k);
    else if (ctl.r < 0.0)
        rgb = clamp(rgb + (rgb - blurred) * k, vec3(0.0), clamp(u_substrateColor, 0.0, 1.0));
    rgb *= 1.0 - sane(u_contourDarkness, 0.0, 1.0) * clamp(ctl.g, 0.0, 1.0);
    o_stylization = finiteOr0(vec4(rgb, c.a));
}
