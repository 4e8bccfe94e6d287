// Impasto lighting (oil; replaces the framework's substrate lighting). Over paint, Phong on the paint's
// relief: N = normalize(-slope, 1), L = normalize(sin th, cos th, tilt / 89) (the paper light's direction
// and tilt); diffuse k = N.L, relative to flat paint (0.5 = flat), overlaid on the colour; specular
// 0.6 (N.L)^16 added (linear dodge). Elsewhere (bare canvas) the substrate shading of the framework:
// s = 1 - (1 - N'.L')^2 x shading on the canvas relief. Thin paint (mask < 1) blends the two.
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_output;
uniform sampler2D u_substrate; // internal size: sampled by uv
uniform sampler2D u_paintRelief; // internal size: sampled by uv

uniform float u_substrateLightDir;  // degrees
uniform float u_substrateLightTilt; // degrees, 0..89
uniform float u_substrateShading;

layout(location = 0) out vec4 o_output;

void main() {
    vec3 c = clamp(finiteOr0(texelFetch(u_output, pixelCoord(), 0)).rgb, 0.0, 1.0);
    float th = radians(sane(u_substrateLightDir, 0.0, 360.0));
    float tilt = sane(u_substrateLightTilt, 0.0, 89.0) / 89.0;

    // The canvas: the framework's substrate shading.
    vec2 slope = textureLod(u_substrate, v_uv, 0.0).rg;
    vec3 Lc = vec3(sin(th), cos(th), tilt);
    vec3 Nc = vec3(-(slope - 0.5), 1.0);
    float shading = sane(u_substrateShading, 0.0, 1e4);
    float s = clamp(1.0 - pow(1.0 - clamp(dot(Nc, Lc), -1.0, 1.0), 2.0) * shading, 0.0, 1.0);
    vec3 canvas = c * s;

    vec4 imp = finiteOr0(textureLod(u_paintRelief, v_uv, 0.0));
    float paint = clamp(imp.a, 0.0, 1.0);
    vec3 rgb = canvas;
    if (paint > 0.0) {
        vec3 L = normalize(vec3(sin(th), cos(th), max(tilt, 0.02)));
        vec3 N = normalize(vec3(-clamp(imp.rg, vec2(-64.0), vec2(64.0)), 1.0));
        float ndl = max(dot(N, L), 0.0);
        float diffuse = clamp(0.5 * ndl / L.z, 0.0, 1.0);
        vec3 lit = overlayBlend(c, vec3(diffuse)) + vec3(0.6 * pow(ndl, 16.0));
        rgb = mix(canvas, clamp(lit, 0.0, 1.0), paint);
    }
    o_output = finiteOr0(vec4(clamp(rgb, 0.0, 1.0), 1.0));
}
