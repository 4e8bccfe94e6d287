// Watercolor 6/8, gaps and overlaps. Only where alpha > 0.1, bleed < 0.01 and the shaped tent edge
// (edgeBlur.B) > 0.1. g = edge.B control x Rgo (Rgo = gapsOverlapsWidth x render scale); the march follows the
// normalised 3x3 Sobel gradient of edgeBlur.B (toward the edge).
//  * overlap (g > 0.1): march o = 1..Rgo-1 while o <= g; at the first sample whose rgba differs by > 0.33:
//    near the paper (< 0.1) -> stop unchanged; else mix both colours in RYB and stop. Stopped early by
//    o > g: unchanged. Only a march that runs its full length mixes with the pixel one step against the
//    gradient.
//  * gap (g < -0.1): edge.B > 2/Rgo -> paper; else march o = 1..Rgo-1 while |g| >= o/Rgo and output paper if
//    a sample's edge.B > 1/Rgo (the reference's loop went one step past the radius).
// RYB mix: average in RYB, back to RGB, scaled to 0.9 x the inputs' mean luma (overlapping washes darken).
#include "../common/common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_edgeBlur;
uniform sampler2D u_edgeCtrl;
uniform sampler2D u_bleeding;
#ifdef BAKED_u_gapsOverlapsWidth // a constant when baked (Renderer::setBakePolicy)
const float u_gapsOverlapsWidth = float(BAKED_u_gapsOverlapsWidth); // x render scale
#else
uniform float u_gapsOverlapsWidth;
#endif
uniform vec3 u_substrateColor;

layout(location = 0) out vec4 o_stylization;

const int kMaxSteps = 20; // gapsOverlapsWidth <= 10 at render scale 2

// RGB <-> RYB (Sugita & Takahashi's piecewise mapping: it removes the white, moves green into yellow and
// blue, renormalises the maximum; the inverse undoes each step).
vec3 rgbToRyb(vec3 c) {
    float w = min(c.r, min(c.g, c.b));
    c -= w;
    float mg = max(c.r, max(c.g, c.b));
    float y = min(c.r, c.g);
    float r = c.r - y, g = c.g - y, b = c.b;
    if (b > 0.0 && g > 0.0) {
        b *= 0.5;
        g *= 0.5;
    }
    y += g;
    b += g;
    float my = max(r, max(y, b));
    vec3 ryb = vec3(r, y, b);
    if (my > 1e-6) ryb *= mg / my;
    return ryb + w;
}

vec3 rybToRgb(vec3 c) {
    float w = min(c.r, min(c.g, c.b));
    c -= w;
    float my = max(c.r, max(c.g, c.b));
    float g = min(c.g, c.b);
    float r = c.r, y = c.g - g, b = c.b - g;
    if (b > 0.0 && g > 0.0) {
        b *= 2.0;
        g *= 2.0;
    }
    r += y;
    g += y;
    float mg = max(r, max(g, b));
    vec3 rgb = vec3(r, g, b);
    if (mg > 1e-6) rgb *= my / mg;
    return rgb + w;
}

vec3 mixRyb(vec3 a, vec3 b) {
    a = clamp(a, 0.0, 1.0);
    b = clamp(b, 0.0, 1.0);
    vec3 m = rybToRgb(0.5 * (rgbToRyb(a) + rgbToRyb(b)));
    float target = 0.9 * 0.5 * (luma(a) + luma(b));
    float l = luma(m);
    m = l > 1e-4 ? m * (target / l) : vec3(target);
    return clamp(m, 0.0, 1.0);
}

float tentEdge(ivec2 q) {
    return max(finiteOr0(fetchClamped(u_edgeBlur, q)).b, 0.0);
}

ivec2 stepAlong(ivec2 p, vec2 dir, float o) {
    return p + ivec2(floor(dir * o + 0.5));
}

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    o_stylization = c;
    float edge = tentEdge(p);
#if defined(LIVE_ABSTRACTION_BLENDING)
    float bleed = finiteOr0(texelFetch(u_bleeding, p, 0)).a;
#else
    const float bleed = 0.0; // nothing bleeds in this scene
#endif
    if (c.a <= 0.1 || bleed >= 0.01 || edge <= 0.1) return;

    float rgo = clamp(isnan(u_gapsOverlapsWidth) ? 1.0 : u_gapsOverlapsWidth, 1e-3, float(kMaxSteps));
#if defined(LIVE_EDGE_TRANSITION)
    float ctrl = clamp(finiteOr0(texelFetch(u_edgeCtrl, p, 0)).b, -10.0, 10.0);
#else
    const float ctrl = 0.0; // the pass is skipped then (PassDecl::skipUnless); kept for a forced run
#endif
    float g = ctrl * rgo;
    if (abs(g) <= 0.1) return;

    // Normalised Sobel gradient of the tent edge.
    float tl = tentEdge(p + ivec2(-1, 1)), t = tentEdge(p + ivec2(0, 1)), tr = tentEdge(p + ivec2(1, 1));
    float l = tentEdge(p + ivec2(-1, 0)), r = tentEdge(p + ivec2(1, 0));
    float bl = tentEdge(p + ivec2(-1, -1)), b = tentEdge(p + ivec2(0, -1)), br = tentEdge(p + ivec2(1, -1));
    vec2 grad = vec2((tr + 2.0 * r + br) - (tl + 2.0 * l + bl), (tl + 2.0 * t + tr) - (bl + 2.0 * b + br));
    float len = length(grad);
    vec3 paper = clamp(u_substrateColor, 0.0, 1.0);
    int steps = min(int(ceil(rgo)), kMaxSteps);

    if (g > 0.1) {
        if (len < 1e-6) return;
        vec2 dir = grad / len;
        for (int o = 1; o < steps; ++o) {
            // Stopped early by the control (o > g): no overlap reaches this pixel.
            if (float(o) > g) return;
            vec4 s = finiteOr0(fetchClamped(u_stylization, stepAlong(p, dir, float(o))));
            if (length(s - c) > 0.33) {
                if (length(s.rgb - paper) >= 0.1) o_stylization = vec4(mixRyb(c.rgb, s.rgb), c.a);
                return;
            }
        }
        // The march ran its full length (Rgo - 1 steps) without finding the other wash: mix with the pixel
        // one step against the gradient.
        vec4 s = finiteOr0(fetchClamped(u_stylization, stepAlong(p, -dir, 1.0)));
        o_stylization = vec4(mixRyb(c.rgb, s.rgb), c.a);
        return;
    }

    // Gap.
    if (edge > 2.0 / rgo) {
        o_stylization = vec4(paper, c.a);
        return;
    }
    if (len < 1e-6) return;
    vec2 dir = grad / len;
    for (int o = 1; o < steps; ++o) { // within the radius: o <= Rgo - 1, as the overlap march
        if (abs(g) < float(o) / rgo) break;
        if (tentEdge(stepAlong(p, dir, float(o))) > 1.0 / rgo) {
            o_stylization = vec4(paper, c.a);
            return;
        }
    }
}
