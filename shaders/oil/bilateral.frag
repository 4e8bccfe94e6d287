// Oil 3-4/21, separable bilateral smoothing of the colour (HORIZONTAL, then VERTICAL): a Gaussian of
// sigma_d = 1 px (x render scale, at most 2 taps a side at scale 1, 4 at scale 2) whose taps are weighted by
// exp(-|delta rgba|^2 / 2 sigma_r^2), sigma_r = paintSmoothing (RGB units; 0 keeps the colour as it is).
// Alpha (coverage) takes part in the range weight, so paint and bare canvas do not blend into each other;
// the centre's alpha is kept.
#include "../common/common.glsl"
#include "oil_common.glsl"

#ifdef HORIZONTAL
uniform sampler2D u_stylization;
#define SOURCE u_stylization
const ivec2 kAxis = ivec2(1, 0);
layout(location = 0) out vec4 o_bilateral;
#define RESULT o_bilateral
#else
uniform sampler2D u_bilateral;
#define SOURCE u_bilateral
const ivec2 kAxis = ivec2(0, 1);
layout(location = 0) out vec4 o_stylization;
#define RESULT o_stylization
#endif

uniform float u_paintSmoothing;

void main() {
    ivec2 p = pixelCoord();
    vec4 centre = finiteOr0(texelFetch(SOURCE, p, 0));
    float sigmaR = sane(u_paintSmoothing, 0.0, 10.0);
    if (sigmaR <= 1e-4) {
        RESULT = centre;
        return;
    }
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
    RESULT = finiteOr0(vec4(sum / wsum, centre.a));
}
