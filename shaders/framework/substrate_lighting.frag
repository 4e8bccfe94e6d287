// Substrate lighting: the paper's relief lit by a directional light; s = 1 - (1 - N.L)^2 * shading.
#include "../common/common.glsl"

uniform sampler2D u_output;    // same size as this pass's output
uniform sampler2D u_substrate; // internal size: sampled by uv

uniform float u_substrateLightDir;  // degrees
uniform float u_substrateLightTilt; // degrees, 0..89
uniform float u_substrateShading;

layout(location = 0) out vec4 o_output;

void main() {
    vec4 c = texelFetch(u_output, pixelCoord(), 0);
    vec2 slope = texture(u_substrate, v_uv).rg;
    float th = radians(u_substrateLightDir);
    vec3 L = vec3(sin(th), cos(th), u_substrateLightTilt / 89.0);
    vec3 N = vec3(-(slope - 0.5), 1.0);
    float s = 1.0 - pow(1.0 - clamp(dot(N, L), -1.0, 2.0), 2.0) * u_substrateShading;
    // Normalised so that flat paper keeps its colour: only the relief is shaded, not the whole image.
    float flatShade = 1.0 - pow(1.0 - L.z, 2.0) * u_substrateShading;
    s = abs(flatShade) > 1e-3 ? clamp(s / flatShade, 0.0, 2.0) : 1.0;
    // The finished image is opaque: the paper is part of the painting.
    o_output = finiteOr0(vec4(clamp(c.rgb * s, 0.0, 1.0), 1.0));
}
