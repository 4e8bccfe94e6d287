// Watercolor 2/8 and 3/8, the separable passes (HORIZONTAL, then VERTICAL), point sampling with clamp
// addressing. Three blurs in one sweep:
//  * bleeding (-> bleeding.rgba): depth-aware Gaussian, R = bleedingRadius x render scale, sigma = 2R,
//    2R+1 taps (R <= 80: at most 161). A tap at offset a counts only if max(ctrl_src, ctrl_dst) >= |a|/R
//    (the control scales the reach). Roles as in the reference (see bleedTap): a pixel takes a tap's
//    colour/control when the tap bleeds and the pixel is behind it by more than tau, or the pixel bleeds and
//    is not behind; so nothing changes where no one painted, a painted wash gathers the colours around it,
//    and an unpainted near object never takes a far one's colour. The bleed mask (abstraction.B in H, the H
//    result in V) rides in A.
//  * edge-darkening width (-> edgeBlur.G): Gaussian of the Sobel edge with a per-pixel radius
//    r = max(1, K (1 + 3 edge.G)), sigma = r / 2, K = edgeDarkeningWidth x render scale (r <= 80).
//  * gaps/overlaps width (-> edgeBlur.B): normalised tent, weights 1 - |l| / Kgo,
//    Kgo = gapsOverlapsWidth x render scale; after V: b = b^(1/b), then b = b^(2/Kgo).
//  edgeBlur.R passes the raw Sobel edge through; edgeBlur.A = bleed mask.
#include "../common/common.glsl"

#if defined(HORIZONTAL)
uniform sampler2D u_stylization;
uniform sampler2D u_edges;
uniform sampler2D u_abstractionCtrl;
const ivec2 kDir = ivec2(1, 0);
#else
uniform sampler2D u_bleeding;
uniform sampler2D u_edgeBlur;
const ivec2 kDir = ivec2(0, 1);
#endif
uniform sampler2D u_linearDepth;
uniform sampler2D u_edgeCtrl;

uniform float u_bleedingThreshold;
#ifdef BAKED_u_bleedingRadius // a constant when baked (Renderer::setBakePolicy)
const float u_bleedingRadius = float(BAKED_u_bleedingRadius);     // x render scale
#else
uniform float u_bleedingRadius;
#endif
#ifdef BAKED_u_edgeDarkeningWidth // a constant when baked (Renderer::setBakePolicy)
const float u_edgeDarkeningWidth = float(BAKED_u_edgeDarkeningWidth); // x render scale
#else
uniform float u_edgeDarkeningWidth;
#endif
#ifdef BAKED_u_gapsOverlapsWidth // a constant when baked (Renderer::setBakePolicy)
const float u_gapsOverlapsWidth = float(BAKED_u_gapsOverlapsWidth);  // x render scale
#else
uniform float u_gapsOverlapsWidth;
#endif

layout(location = 0) out vec4 o_bleeding;
layout(location = 1) out vec4 o_edgeBlur;

const int kMaxRadius = 80; // 161 taps

ivec2 gMax; // last texel of the inputs (all at the output size), set once in main()
ivec2 clampTexel(ivec2 q) { return clamp(q, ivec2(0), gMax); }

float sane(float v, float lo, float hi) {
    return (isnan(v) || isinf(v)) ? 0.0 : clamp(v, lo, hi);
}

vec3 colourAt(ivec2 q) {
#if defined(HORIZONTAL)
    return finiteOr0(texelFetch(u_stylization, clampTexel(q), 0)).rgb;
#else
    return finiteOr0(texelFetch(u_bleeding, clampTexel(q), 0)).rgb;
#endif
}

// The bleed control, 0..1 (negative or unpainted: no bleeding; 1 already reaches the full radius).
float bleedAt(ivec2 q) {
#if !defined(LIVE_ABSTRACTION_BLENDING)
    return 0.0; // nothing in the scene drives abstraction.blending
#elif defined(HORIZONTAL)
    return sane(texelFetch(u_abstractionCtrl, clampTexel(q), 0).b, 0.0, 1.0);
#else
    return sane(texelFetch(u_bleeding, clampTexel(q), 0).a, 0.0, 1.0);
#endif
}

// (Sobel edge, width-blur input, tent input)
vec3 edgeAt(ivec2 q) {
#if defined(HORIZONTAL)
    float e = sane(texelFetch(u_edges, clampTexel(q), 0).r, 0.0, 1e4);
    return vec3(e);
#else
    vec4 e = texelFetch(u_edgeBlur, clampTexel(q), 0);
    return vec3(sane(e.r, 0.0, 1e4), sane(e.g, 0.0, 1e4), sane(e.b, 0.0, 1e4));
#endif
}

float depthAt(ivec2 q) {
    return sane(texelFetch(u_linearDepth, clampTexel(q), 0).r, -1e4, 1e4);
}

// One tap of the bleeding blur at offset a (weight w) into sum.
void bleedTap(ivec2 p, int a, float w, vec4 dst, bool dstBleeds, float dstDepth, float reach, float tau,
              inout vec4 sum) {
    ivec2 q = p + kDir * a;
    float srcCtrl = bleedAt(q);
    // Neither side bleeds, or out of reach: the destination's own colour (no depth or colour fetch).
    if ((!dstBleeds && srcCtrl <= 0.0) || max(srcCtrl, dst.a) < abs(float(a)) / reach) {
        sum += w * dst;
        return;
    }
    // The reference's roles (MNPR): the centre pixel p is the "source", the tap q the "destination". The
    // centre is behind when it is farther than the tap by more than tau. The centre takes the tap's
    // colour/control when the tap bleeds and the centre is behind it (a near painted object bleeds over the
    // background), or the centre bleeds and is not behind (a painted wash gathers its neighbours' colours,
    // also on coplanar surfaces); otherwise it keeps its own.
    bool centreBehind = dstDepth - tau > depthAt(q);
    bool bleed = (srcCtrl > 0.0 && centreBehind) || (dstBleeds && !centreBehind);
    sum += w * (bleed ? vec4(colourAt(q), srcCtrl) : dst);
}

vec4 bleedBlur(ivec2 p) {
#if !defined(LIVE_ABSTRACTION_BLENDING)
    // Nothing bleeds anywhere in the frame: the destination itself (what the loops below give there).
    return vec4(colourAt(p), 0.0);
#endif
    float R = sane(u_bleedingRadius, 0.0, float(kMaxRadius));
    int taps = int(floor(R + 0.5));
    float reach = max(R, 0.5);
    float sigma = 2.0 * reach;
    float tau = sane(u_bleedingThreshold, 0.0, 1e4);
    vec4 dst = vec4(colourAt(p), bleedAt(p));
    float dstDepth = depthAt(p);
    bool dstBleeds = dst.a > 0.0;
    // Where neither this pixel nor any tap in reach bleeds, every tap is the destination itself: find out
    // with control fetches only, and run the full loop (depth and colour fetches) only where needed. The
    // second loop's count is 0 there, which a SIMD rasteriser skips as a whole block.
    bool any = dstBleeds;
    for (int a = 1; a <= taps && !any; ++a)
        any = bleedAt(p + kDir * a) >= float(a) / reach || bleedAt(p - kDir * a) >= float(a) / reach;
    if (!any) return dst;
    // Gaussian weights by recurrence (w(a+1) / w(a) = exp(-(2a + 1) / 2 sigma^2)), symmetric taps.
    float w = 1.0, ratio = exp(-0.5 / (sigma * sigma)), ratio2 = ratio * ratio;
    vec4 sum = dst; // a = 0: the destination itself
    float wsum = 1.0;
    for (int a = 1; a <= taps; ++a) {
        w *= ratio;
        ratio *= ratio2;
        bleedTap(p, a, w, dst, dstBleeds, dstDepth, reach, tau, sum);
        bleedTap(p, -a, w, dst, dstBleeds, dstDepth, reach, tau, sum);
        wsum += 2.0 * w;
    }
    return sum / max(wsum, 1e-20);
}

// The edge-darkening width Gaussian (per-pixel radius) and the gaps/overlaps tent in one sweep, one fetch
// per tap: returns (width blur, tent blur).
vec2 edgeBlurs(ivec2 p, float kgo) {
    float K = sane(u_edgeDarkeningWidth, 0.0, float(kMaxRadius));
#if defined(LIVE_EDGE_WIDTH)
    float ctrl = sane(texelFetch(u_edgeCtrl, p, 0).g, -10.0, 10.0);
#else
    const float ctrl = 0.0; // nothing in the scene drives edge.width
#endif
    float r = clamp(K * (1.0 + 3.0 * ctrl), 1.0, float(kMaxRadius));
    float sigma = 0.5 * r;
    int widthTaps = int(ceil(r)), tentTaps = int(ceil(kgo)) - 1; // the tent is 0 at |a| = kgo
    int taps = max(widthTaps, tentTaps);
    vec3 centre = edgeAt(p);
    float gw = 1.0, ratio = exp(-0.5 / (sigma * sigma)), ratio2 = ratio * ratio;
    float wSum = centre.y, wNorm = 1.0, tSum = centre.z, tNorm = 1.0;
    for (int a = 1; a <= taps; ++a) {
        vec3 e0 = edgeAt(p + kDir * a), e1 = edgeAt(p - kDir * a);
        if (a <= widthTaps) {
            gw *= ratio;
            ratio *= ratio2;
            wSum += gw * (e0.y + e1.y);
            wNorm += 2.0 * gw;
        }
        float tw = 1.0 - float(a) / kgo;
        if (tw > 0.0) {
            tSum += tw * (e0.z + e1.z);
            tNorm += 2.0 * tw;
        }
    }
    return vec2(wSum / wNorm, tSum / tNorm);
}

void main() {
    ivec2 p = pixelCoord();
    gMax = textureSize(u_linearDepth, 0) - 1;
    vec4 bleeding = bleedBlur(p);
    float kgo = sane(u_gapsOverlapsWidth, 1e-3, float(kMaxRadius));
    vec2 blurs = edgeBlurs(p, kgo);
    float go = blurs.y;
#if !defined(HORIZONTAL)
    // Shape the tent: b^(1/b) (0 stays 0: the limit of b^(1/b) at 0+), then b^(2/Kgo).
    go = go > 1e-4 ? pow(go, 1.0 / go) : 0.0;
    go = pow(go, min(2.0 / kgo, 64.0));
#endif
    o_bleeding = finiteOr0(bleeding);
    o_edgeBlur = finiteOr0(vec4(edgeAt(p).x, blurs.x, go, bleeding.a));
}
