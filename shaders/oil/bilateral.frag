// Oil 2-3/12, separable bilateral smoothing of the colour (HORIZONTAL, then VERTICAL): a Gaussian of
// sigma_d = 1 px (x render scale, at most 2 taps a side at scale 1, 4 at scale 2) whose taps are weighted by
// exp(-|delta rgba|^2 / 2 sigma_r^2), sigma_r = paintSmoothing (RGB units; 0 keeps the colour as it is).
// Alpha (coverage) takes part in the range weight, so paint and bare canvas do not blend into each other;
// the centre's alpha is kept. The VERTICAL pass also writes the result in CIE Lab (D65): sRGB decoded to
// linear, to XYZ, to Lab; stored as L/100, 0.5 + a/254, 0.5 + b/254 (the reference's packing), A coverage.
#include "../common/common.glsl"
#include "oil_common.glsl"

#ifdef HORIZONTAL
uniform sampler2D u_stylization;
#define SOURCE u_stylization
const ivec2 kAxis = ivec2(1, 0);
layout(location = 0) out vec4 o_bilateral;
#else
uniform sampler2D u_bilateral;
#define SOURCE u_bilateral
const ivec2 kAxis = ivec2(0, 1);
layout(location = 0) out vec4 o_stylization;
layout(location = 1) out vec4 o_lab;

float toLinear(float c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }

float labF(float t) { return t > 0.008856452 ? pow(t, 1.0 / 3.0) : t / 0.128418549 + 0.137931034; }

vec4 labOf(vec4 c) {
    vec3 s = clamp(c.rgb, 0.0, 1.0);
    vec3 l = vec3(toLinear(s.r), toLinear(s.g), toLinear(s.b));
    vec3 xyz = mat3(0.4124564, 0.2126729, 0.0193339, 0.3575761, 0.7151522, 0.1191920, 0.1804375, 0.0721750,
                    0.9503041) * l;
    xyz /= vec3(0.95047, 1.0, 1.08883);
    vec3 f = vec3(labF(xyz.x), labF(xyz.y), labF(xyz.z));
    float L = 116.0 * f.y - 16.0, a = 500.0 * (f.x - f.y), b = 200.0 * (f.y - f.z);
    return finiteOr0(vec4(L / 100.0, 0.5 + a / 254.0, 0.5 + b / 254.0, c.a));
}
#endif

#ifdef BAKED_u_paintSmoothing // a constant when baked (Renderer::setBakePolicy)
const float u_paintSmoothing = float(BAKED_u_paintSmoothing);
#else
uniform float u_paintSmoothing;
#endif

void writeResult(vec4 c) {
#ifdef HORIZONTAL
    o_bilateral = c;
#else
    o_stylization = c;
    o_lab = labOf(c);
#endif
}

void main() {
    ivec2 p = pixelCoord();
    vec4 centre = finiteOr0(texelFetch(SOURCE, p, 0));
    float sigmaR = sane(u_paintSmoothing, 0.0, 10.0);
    // One writeResult at the end (an early return would compile the Lab conversion twice, and a SIMD
    // rasteriser such as llvmpipe runs both).
    vec4 result = centre;
    if (sigmaR > 1e-4) {
        float sigmaD = sane(u_renderScale, 0.25, 2.0);
        int radius = int(clamp(ceil(2.0 * sigmaD), 1.0, 4.0));
        float inv2r2 = 0.5 / (sigmaR * sigmaR);
        vec3 sum = centre.rgb;
        float wsum = 1.0;
        for (int i = 1; i <= radius; ++i) {
            float wd = gaussian(float(i), sigmaD);
            for (int s = -1; s <= 1; s += 2) {
                vec4 q = finiteOr0(fetchClamped(SOURCE, p + s * i * kAxis));
                vec4 diff = q - centre;
                float w = wd * exp(-dot(diff, diff) * inv2r2);
                sum += w * q.rgb;
                wsum += w;
            }
        }
        result = finiteOr0(vec4(sum / wsum, centre.a));
    }
    writeResult(result);
}
