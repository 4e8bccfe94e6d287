// Oil 11/12, flow-aligned smoothing of colour and brush noise (a line integral convolution), the dry brush,
// and the compose of the result. LIC: a Gaussian of sigma = paintStrokeLength (x render scale) x max(1 + abstraction.B, 0)
// (0..80 px) along the streamline of the adaptive tangent flow through the pixel, out to 1.5 sigma each way
// in steps of at most 2.5 px (bilinear taps; longer steps would skip over the brush noise's cells and break
// the strokes into beads), at most 12 a side. The streamline is two straight segments a side: along the
// pixel's tangent, then, from half-way, along the tangent of the flow texel reached there (its sign kept
// continuous), so strokes bend with the image structure at 3 flow fetches a pixel. sigma < 0.3 px leaves
// the paint as is. Dry brush (pigment.G = a < 0): the brush only touches the high weave of the canvas and
// the ridges of its bristle noise: with s = (h + n) / 2 (h = canvas height substrate.B, crisp: the weave
// does not move with the strokes; n = the flow-smoothed brush noise, streaks along them), the paint is kept
// by k = 1 - saturate(-(s + 0.52 a) x (20 - drybrushThreshold)): the colour goes to the canvas by 1 - k and
// the mask (the relief) scales by k. At a = -1 paint stays where s > 0.52 (a broken layer on the peaks)
// and the valleys are bare canvas; far beyond -1 none. Compose: the smoothed paint over the painted coverage (colour alpha); the bare background
// keeps the canvas colour of the stylization, so no paint is smeared over it. Alpha stays the coverage.
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_paint;
uniform sampler2D u_flow;
uniform sampler2D u_abstractionCtrl;
uniform sampler2D u_stylization;
uniform sampler2D u_substrate;
uniform sampler2D u_pigmentCtrl;
uniform sampler2D u_paintMask;
uniform vec3 u_substrateColor;
#ifdef BAKED_u_paintStrokeLength // a constant when baked (Renderer::setBakePolicy)
const float u_paintStrokeLength = float(BAKED_u_paintStrokeLength); // px, x render scale
#else
uniform float u_paintStrokeLength;
#endif
uniform float u_drybrushThreshold;

layout(location = 0) out vec4 o_paint;
layout(location = 1) out vec4 o_stylization;
layout(location = 2) out vec4 o_paintMask;

vec4 smoothAlongFlow(ivec2 p) {
    vec4 centre = finiteOr0(texelFetch(u_paint, p, 0));
#if defined(LIVE_ABSTRACTION_BLENDING)
    float len = controlAt(u_abstractionCtrl, p).b;
#else
    const float len = 0.0; // nothing in the scene drives abstraction.blending
#endif
    float sigma = clamp(sane(u_paintStrokeLength, 0.0, 1e3) * max(1.0 + len, 0.0), 0.0, 80.0);
    if (sigma < 0.3) return centre;
    float reach = 1.5 * sigma;
    int steps = int(clamp(ceil(reach / 2.5), 1.0, 12.0));
    float h = reach / float(steps);
    vec2 t0 = finiteOr0(texelFetch(u_flow, p, 0)).xy;
    ivec2 size = textureSize(u_flow, 0);
    vec4 sum = centre;
    float wsum = 1.0;
    // Each direction: the first half of the steps along the pixel's own flow, then the flow where the
    // first half ended (sign kept) for the rest. Two loops rather than one with a test inside: a SIMD
    // rasteriser such as llvmpipe runs a loop body's branches for every step, fetch included.
    const int halfSteps = steps / 2;
    for (int s = -1; s <= 1; s += 2) {
        vec2 x = vec2(p) + 0.5;
        vec2 t = float(s) * t0;
        for (int i = 1; i <= halfSteps; ++i) {
            x += t * h;
            float w = gaussian(float(i) * h, sigma);
            sum += w * finiteOr0(textureLod(u_paint, x / u_targetSize, 0.0));
            wsum += w;
        }
        if (halfSteps >= 1) {
            vec2 tn = finiteOr0(texelFetch(u_flow, clamp(ivec2(floor(x)), ivec2(0), size - 1), 0)).xy;
            t = dot(tn, t) < 0.0 ? -tn : tn;
        }
        for (int i = halfSteps + 1; i <= steps; ++i) {
            x += t * h;
            float w = gaussian(float(i) * h, sigma);
            sum += w * finiteOr0(textureLod(u_paint, x / u_targetSize, 0.0));
            wsum += w;
        }
    }
    return finiteOr0(sum / wsum);
}

void main() {
    ivec2 p = pixelCoord();
    vec4 paint = smoothAlongFlow(p);
    o_paint = paint;
    float mask = sane(texelFetch(u_paintMask, p, 0).r, 0.0, 4.0);
#if defined(LIVE_PIGMENT_APPLICATION)
    float a = controlAt(u_pigmentCtrl, p).g;
#else
    const float a = 0.0; // nothing in the scene drives pigment.application
#endif
    vec3 rgb = clamp(paint.rgb, 0.0, 1.0);
    if (a < 0.0 && mask > 0.0) {
        float h = clamp(finiteOr0(texelFetch(u_substrate, p, 0)).b, 0.0, 1.0);
        float s = 0.5 * (h + clamp(paint.a, 0.0, 1.0));
        float sharpness = 20.0 - sane(u_drybrushThreshold, 0.0, 20.0);
        float keep = 1.0 - clamp(-(s + 0.52 * a) * sharpness, 0.0, 1.0);
        rgb = mix(clamp(u_substrateColor, 0.0, 1.0), rgb, keep);
        mask *= keep;
    }
    o_paintMask = vec4(mask, 0.0, 0.0, 1.0);
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    o_stylization = vec4(mix(clamp(c.rgb, 0.0, 1.0), rgb, clamp(c.a, 0.0, 1.0)), c.a);
}
