// Edge detection: Sobel on the stylized RGB and on linear depth x 5; magnitude (unnormalised) in all channels.
#include "../common/common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_linearDepth;

layout(location = 0) out vec4 o_edges;

vec4 sampleRGBD(ivec2 p) {
    return vec4(fetchClamped(u_stylization, p).rgb, fetchClamped(u_linearDepth, p).r * 5.0);
}

void main() {
    ivec2 p = pixelCoord();
    vec4 tl = sampleRGBD(p + ivec2(-1, 1)), t = sampleRGBD(p + ivec2(0, 1)), tr = sampleRGBD(p + ivec2(1, 1));
    vec4 l = sampleRGBD(p + ivec2(-1, 0)), r = sampleRGBD(p + ivec2(1, 0));
    vec4 bl = sampleRGBD(p + ivec2(-1, -1)), b = sampleRGBD(p + ivec2(0, -1)), br = sampleRGBD(p + ivec2(1, -1));
    vec4 gh = (tr + 2.0 * r + br) - (tl + 2.0 * l + bl);
    vec4 gv = (tl + 2.0 * t + tr) - (bl + 2.0 * b + br);
    float e = sqrt(dot(gh, gh) + dot(gv, gv));
    o_edges = finiteOr0(vec4(e));
}
