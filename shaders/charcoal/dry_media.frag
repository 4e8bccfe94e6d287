// Charcoal 10/12, dry media: charcoal catches on the tooth of the paper and skips its valleys.
// h = paper height (substrate.B, roughness already applied once by adjust-load: the reference applied it a
// second time here, squaring the roughness); app = saturate(luma(c) - pigment.G): the lightness of the
// stylized colour (albedo x light after the colour adjustments; the reference used the diffuse target alone,
// which is near 1 on every object unless each material's diffuse factor is raised, so the whole demo turned
// to paper) -- light parts get less charcoal, pigment.G (the pressure) adds it; d = h - app + (T - 0.5),
// T = dryMediaThreshold (0.5 gives the reference's d; lower T shows more paper).
//  * d >= 0 (the tooth holds charcoal): c' = c^(1 + 2d), denser where the tooth stands higher;
//  * d < 0 (the stick skipped the valley): c' = lerp(c, paper, saturate(-2.5 d)).
// (The reference used c^((1 - T) + 2d) above, which is lighter than c just above d = 0 while the paper side is
// c just below it: a visible step at every grain; here both sides meet at c.) Skipped where the colour is the
// paper (nothing drawn).
#include "../common/common.glsl"
#include "charcoal_common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_substrate;
uniform sampler2D u_pigmentCtrl;
uniform float u_dryMediaThreshold;
uniform vec3 u_substrateColor;

layout(location = 0) out vec4 o_stylization;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    o_stylization = c;
    vec3 paper = clamp(u_substrateColor, 0.0, 1.0);
    vec3 rgb = clamp(c.rgb, 0.0, 1.0);
    if (all(lessThan(abs(rgb - paper), vec3(1e-3)))) return;
    float h = clamp(finiteOr0(texelFetch(u_substrate, p, 0)).b, 0.0, 1.0);
    float pressure = sane(texelFetch(u_pigmentCtrl, p, 0).g, -10.0, 10.0);
    float light = luma(rgb);
    float app = clamp(light - pressure, 0.0, 1.0);
    float T = sane(u_dryMediaThreshold, 0.0, 1.0);
    float d = h - app + (T - 0.5);
    if (d >= 0.0)
        rgb = pow(max(rgb, vec3(1e-6)), vec3(min(1.0 + 2.0 * d, 64.0)));
    else
        rgb = mix(rgb, paper, clamp(-2.5 * d, 0.0, 1.0));
    o_stylization = finiteOr0(vec4(rgb, c.a));
}
