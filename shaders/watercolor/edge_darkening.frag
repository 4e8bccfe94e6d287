// Watercolor 5/8, edge darkening: k = edge.R control (x5 when positive); e = blurredEdge * I * (1 + k);
// e *= saturate(5 |c - paper|) (no darkening on bare paper); e *= saturate(1 - 3 bleed) (none inside
// bleeds); c' = c^(1 + e). I = edgeDarkeningIntensity x render scale (the blurred edge's peak falls with the
// blur width in pixels). The exponent is kept in 0..64 so that controls of +-10 stay finite.
#include "../common/common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_edgeBlur;
uniform sampler2D u_edgeCtrl;
uniform sampler2D u_bleeding;
uniform float u_edgeDarkeningIntensity; // x render scale
uniform vec3 u_substrateColor;

layout(location = 0) out vec4 o_stylization;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = texelFetch(u_stylization, p, 0);
    float edge = max(finiteOr0(texelFetch(u_edgeBlur, p, 0)).g, 0.0);
    float k = clamp(finiteOr0(texelFetch(u_edgeCtrl, p, 0)).r, -10.0, 10.0);
    float bleed = clamp(finiteOr0(texelFetch(u_bleeding, p, 0)).a, 0.0, 1.0);
    float intensity = clamp(u_edgeDarkeningIntensity, 0.0, 1e4);
    if (k > 0.0) k *= 5.0;
    vec3 rgb = clamp(c.rgb, 0.0, 1.0);
    float e = edge * intensity * (1.0 + k);
    e *= clamp(5.0 * length(rgb - clamp(u_substrateColor, 0.0, 1.0)), 0.0, 1.0);
    e *= clamp(1.0 - 3.0 * bleed, 0.0, 1.0);
    rgb = pow(max(rgb, vec3(1e-6)), vec3(clamp(1.0 + e, 0.0, 64.0)));
    o_stylization = finiteOr0(vec4(rgb, c.a));
}
