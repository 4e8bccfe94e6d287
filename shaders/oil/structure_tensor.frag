// Oil 4/12, structure tensor of the Lab image: Sobel derivatives (divided by 4) of the three stored Lab
// channels, gx and gy; E = gx.gx, F = gx.gy, G = gy.gy (RGB), A = the Lab L of the pixel (L/100; the edge-stopped smoothing
// stops on it without a second fetch). Clamp addressing.
#include "../common/common.glsl"

uniform sampler2D u_lab;

layout(location = 0) out vec4 o_tensor;

vec3 at(ivec2 p) { return finiteOr0(fetchClamped(u_lab, p)).rgb; }

void main() {
    ivec2 p = pixelCoord();
    vec3 a = at(p + ivec2(-1, -1)), b = at(p + ivec2(0, -1)), c = at(p + ivec2(1, -1));
    vec3 d = at(p + ivec2(-1, 0)), f = at(p + ivec2(1, 0));
    vec3 g = at(p + ivec2(-1, 1)), h = at(p + ivec2(0, 1)), i = at(p + ivec2(1, 1));
    vec3 gx = (c + 2.0 * f + i - a - 2.0 * d - g) / 4.0;
    vec3 gy = (g + 2.0 * h + i - a - 2.0 * b - c) / 4.0;
    vec3 centre = at(p);
    o_tensor = finiteOr0(vec4(dot(gx, gx), dot(gx, gy), dot(gy, gy), centre.x));
}
