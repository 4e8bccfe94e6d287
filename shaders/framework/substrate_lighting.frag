// Substrate lighting: the paper's relief lit by a directional light, the reference's formula
// s = 1 - (1 - N.L)^2 * shading with L = (sin th, cos th, tilt / 89) and N = (-(rg - 0.5), 1) (not
// normalised). N.L is kept at or below 1 (the reference's parabola would brighten again past it), so s <= 1:
// the relief only darkens, paint and paper alike, and the paint stays as dark as or darker than the paper.
#include "../common/common.glsl"

uniform sampler2D u_output;    // same size as this pass's output
uniform sampler2D u_substrate; // internal size: sampled by uv

uniform float u_substrateLightDir;  // degrees
uniform float u_substrateLightTilt; // degrees, 0..89
uniform float u_substrateShading;
uniform vec3 u_substrateColor;

layout(location = 0) out vec4 o_output;

void main() {
    vec4 c = texelFetch(u_output, pixelCoord(), 0);
    // The style passes keep paint at or below the paper (they darken, dilute toward it, or mix); FXAA and
    // the RYB mix can overshoot by a little, so the rule is enforced once more here.
    c.rgb = min(c.rgb, clamp(u_substrateColor, 0.0, 1.0));
    vec2 slope = texture(u_substrate, v_uv).rg;
    float th = radians(u_substrateLightDir);
    vec3 L = vec3(sin(th), cos(th), u_substrateLightTilt / 89.0);
    vec3 N = vec3(-(slope - 0.5), 1.0);
    float shading = clamp(isnan(u_substrateShading) ? 0.0 : u_substrateShading, 0.0, 1e4);
    float s = 1.0 - pow(1.0 - clamp(dot(N, L), -1.0, 1.0), 2.0) * shading;
    s = clamp(s, 0.0, 1.0);
    // The finished image is opaque: the paper is part of the painting.
    o_output = finiteOr0(vec4(clamp(c.rgb * s, 0.0, 1.0), 1.0));
}
