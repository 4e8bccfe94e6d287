// Oil 5/21, RGB to CIE Lab (D65): sRGB decoded to linear, to XYZ, to Lab; stored as L/100, 0.5 + a/254,
// 0.5 + b/254 (the reference's packing), alpha = coverage.
#include "../common/common.glsl"

uniform sampler2D u_stylization;

layout(location = 0) out vec4 o_lab;

float toLinear(float c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }

float labF(float t) { return t > 0.008856452 ? pow(t, 1.0 / 3.0) : t / 0.128418549 + 0.137931034; }

void main() {
    vec4 c = finiteOr0(texelFetch(u_stylization, pixelCoord(), 0));
    vec3 s = clamp(c.rgb, 0.0, 1.0);
    vec3 l = vec3(toLinear(s.r), toLinear(s.g), toLinear(s.b));
    vec3 xyz = mat3(0.4124564, 0.2126729, 0.0193339, 0.3575761, 0.7151522, 0.1191920, 0.1804375, 0.0721750,
                    0.9503041) * l;
    xyz /= vec3(0.95047, 1.0, 1.08883);
    vec3 f = vec3(labF(xyz.x), labF(xyz.y), labF(xyz.z));
    float L = 116.0 * f.y - 16.0, a = 500.0 * (f.x - f.y), b = 200.0 * (f.y - f.z);
    o_lab = finiteOr0(vec4(L / 100.0, 0.5 + a / 254.0, 0.5 + b / 254.0, c.a));
}
