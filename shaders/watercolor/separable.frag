// Watercolor 2/8 and 3/8, the separable passes (HORIZONTAL, then VERTICAL), point sampling with clamp
// addressing. Three blurs in one sweep:
//  * bleeding (-> bleeding.rgba): depth-aware Gaussian, R = bleedingRadius x render scale, sigma = 2R,
//    2R+1 taps (R <= 80: at most 161). A tap at offset a counts only if max(ctrl_src, ctrl_dst) >= |a|/R
//    (the control scales the reach). The source is behind when depth_src - tau > depth_dst. The tap takes the
//    source colour/control when the destination bleeds and the source is behind it, or the source bleeds and
//    is not behind; otherwise it takes the destination's, so nothing bleeds where no one painted and a far
//    object never bleeds over a near one. The bleed mask (abstraction.B in H, the H result in V) rides in A.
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
uniform float u_bleedingRadius;     // x render scale
uniform float u_edgeDarkeningWidth; // x render scale
uniform float u_gapsOverlapsWidth;  // x render scale

layout(location = 0) out vec4 o_bleeding;
layout(location = 1) out vec4 o_edgeBlur;

const int kMaxRadius = 80; // 161 taps

float sane(float v, float lo, float hi) {
    return (isnan(v) || isinf(v)) ? 0.0 : clamp(v, lo, hi);
}

vec3 colourAt(ivec2 q) {
#if defined(HORIZONTAL)
    return finiteOr0(fetchClamped(u_stylization, q)).rgb;
#else
    return finiteOr0(fetchClamped(u_bleeding, q)).rgb;
#endif
}

// The bleed control, 0..1 (negative or unpainted: no bleeding; 1 already reaches the full radius).
float bleedAt(ivec2 q) {
#if defined(HORIZONTAL)
    return sane(fetchClamped(u_abstractionCtrl, q).b, 0.0, 1.0);
#else
    return sane(fetchClamped(u_bleeding, q).a, 0.0, 1.0);
#endif
}

// (Sobel edge, width-blur input, tent input)
vec3 edgeAt(ivec2 q) {
#if defined(HORIZONTAL)
    float e = sane(fetchClamped(u_edges, q).r, 0.0, 1e4);
    return vec3(e);
#else
    vec4 e = fetchClamped(u_edgeBlur, q);
    return vec3(sane(e.r, 0.0, 1e4), sane(e.g, 0.0, 1e4), sane(e.b, 0.0, 1e4));
#endif
}

float depthAt(ivec2 q) {
    return sane(fetchClamped(u_linearDepth, q).r, -1e4, 1e4);
}

vec4 bleedBlur(ivec2 p) {
    float R = sane(u_bleedingRadius, 0.0, float(kMaxRadius));
    int taps = int(floor(R + 0.5));
    float reach = max(R, 0.5);
    float sigma = 2.0 * reach;
    float tau = sane(u_bleedingThreshold, 0.0, 1e4);
    vec4 dst = vec4(colourAt(p), bleedAt(p));
    float dstDepth = depthAt(p);
    bool dstBleeds = dst.a > 0.0;
    vec4 sum = vec4(0.0);
    float wsum = 0.0;
    for (int a = -taps; a <= taps; ++a) {
        ivec2 q = p + kDir * a;
        float w = exp(-float(a * a) / (2.0 * sigma * sigma));
        float srcCtrl = bleedAt(q);
        bool bleed = false;
        if (max(srcCtrl, dst.a) >= abs(float(a)) / reach) {
            bool behind = depthAt(q) - tau > dstDepth;
            bleed = (dstBleeds && behind) || (srcCtrl > 0.0 && !behind);
        }
        sum += w * (bleed ? vec4(colourAt(q), srcCtrl) : dst);
        wsum += w;
    }
    return sum / max(wsum, 1e-20);
}

float widthBlur(ivec2 p) {
    float K = sane(u_edgeDarkeningWidth, 0.0, float(kMaxRadius));
    float ctrl = sane(texelFetch(u_edgeCtrl, p, 0).g, -10.0, 10.0);
    float r = clamp(K * (1.0 + 3.0 * ctrl), 1.0, float(kMaxRadius));
    float sigma = 0.5 * r;
    int taps = int(ceil(r));
    float sum = 0.0, wsum = 0.0;
    for (int a = -taps; a <= taps; ++a) {
        float w = exp(-float(a * a) / (2.0 * sigma * sigma));
        sum += w * edgeAt(p + kDir * a).y;
        wsum += w;
    }
    return sum / max(wsum, 1e-20);
}

float tentBlur(ivec2 p, float kgo) {
    int taps = int(ceil(kgo));
    float sum = 0.0, wsum = 0.0;
    for (int a = -taps; a <= taps; ++a) {
        float w = 1.0 - abs(float(a)) / kgo;
        if (w <= 0.0) continue;
        sum += w * edgeAt(p + kDir * a).z;
        wsum += w;
    }
    return sum / max(wsum, 1e-20);
}

void main() {
    ivec2 p = pixelCoord();
    vec4 bleeding = bleedBlur(p);
    float kgo = sane(u_gapsOverlapsWidth, 1e-3, float(kMaxRadius));
    float go = tentBlur(p, kgo);
#if !defined(HORIZONTAL)
    // Shape the tent: b^(1/b) (0 stays 0: the limit of b^(1/b) at 0+), then b^(2/Kgo).
    go = go > 1e-4 ? pow(go, 1.0 / go) : 0.0;
    go = pow(go, min(2.0 / kgo, 64.0));
#endif
    o_bleeding = finiteOr0(bleeding);
    o_edgeBlur = finiteOr0(vec4(edgeAt(p).x, widthBlur(p), go, bleeding.a));
}
