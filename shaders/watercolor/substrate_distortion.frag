// Watercolor 8/8, substrate distortion and hand tremor.
//  * Hand tremor: the whole image is warped by a smooth screen-space noise field (wavelength
//    handTremorWavelength px, amplitude t = handTremor x max(1 + shape, 0) px, shape = abstraction.G: 0 gives
//    the global amount, -1 none, +1 twice as much). Smooth, so flat washes do not change; outlines and
//    edges wobble, in and out, as a hand-drawn line does. No depth test: it moves outlines, not paint.
//  * Substrate distortion (the reference's): n = substrate.rg * 2 - 1; amount = distortion x 5
//    saturate(ctrl + 0.2) (ctrl = substrate.R: 0 gives the global amount, -0.2 and below none); offset
//    = n x amount px from the tremor-warped position; cancelled where the fetched pixel is *nearer* than the
//    destination by > 0.01 linear depth (as the reference: a near object's paint is not dragged over what
//    lies behind it, while the paper and far paint do fray a near object's outline).
// Distances are x render scale; mirror addressing, point filtering.
#include "../common/common.glsl"
#include "screen_noise.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_substrate;
uniform sampler2D u_substrateCtrl;
uniform sampler2D u_abstractionCtrl;
uniform sampler2D u_linearDepth;
uniform float u_substrateDistortion;  // px, x render scale
uniform float u_handTremor;           // px, x render scale
uniform float u_handTremorWavelength; // px, x render scale

layout(location = 0) out vec4 o_stylization;

int mirrorCoord(int x, int n) {
    // GLSL leaves % undefined for negative operands: reflect first (-1 -> 0, -2 -> 1, ...).
    int period = 2 * n;
    int m = (x < 0 ? -x - 1 : x) % period;
    return m < n ? m : period - 1 - m;
}

ivec2 mirrored(ivec2 q, ivec2 size) {
    return ivec2(mirrorCoord(q.x, size.x), mirrorCoord(q.y, size.y));
}

float sane(float v, float lo, float hi) {
    return (isnan(v) || isinf(v)) ? lo : clamp(v, lo, hi);
}

void main() {
    ivec2 p = pixelCoord();
    ivec2 size = textureSize(u_stylization, 0);

    // Hand tremor: a smooth warp.
#if defined(LIVE_ABSTRACTION_SHAPE)
    float shape = clamp(finiteOr0(texelFetch(u_abstractionCtrl, p, 0)).g, -10.0, 10.0);
#else
    const float shape = 0.0; // nothing in the scene drives abstraction.shape
#endif
    float tremor = sane(u_handTremor, 0.0, 200.0) * max(1.0 + shape, 0.0);
    float wavelength = sane(u_handTremorWavelength, 1.0, 1e4);
    vec2 warp = vec2(0.0);
    if (tremor > 0.0) {
        vec2 x = (vec2(p) + 0.5) / wavelength;
        warp = tremor * vec2(tremorNoise(x, 11u), tremorNoise(x, 23u));
    }
    ivec2 w = mirrored(p + ivec2(floor(warp + 0.5)), size);

    // Substrate distortion from the warped position.
    vec2 n = clamp(finiteOr0(texelFetch(u_substrate, w, 0)).rg, 0.0, 1.0) * 2.0 - 1.0;
#if defined(LIVE_SUBSTRATE_DISTORTION)
    float ctrl = clamp(finiteOr0(texelFetch(u_substrateCtrl, w, 0)).r, -10.0, 10.0);
#else
    const float ctrl = 0.0; // nothing in the scene drives substrate.distortion
#endif
    float distortion = sane(u_substrateDistortion, 0.0, 1e4);
    float amount = distortion * 5.0 * clamp(ctrl + 0.2, 0.0, 1.0);
    ivec2 q = mirrored(w + ivec2(floor(n * amount + 0.5)), size);
    float dDst = finiteOr0(texelFetch(u_linearDepth, w, 0)).r;
    float dSrc = finiteOr0(texelFetch(u_linearDepth, q, 0)).r;
    if (dDst - dSrc > 0.01) q = w;
    o_stylization = finiteOr0(texelFetch(u_stylization, q, 0));
}
