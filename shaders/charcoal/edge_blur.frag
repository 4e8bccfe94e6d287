// Charcoal 7/12 and 8/12, the edge blur (HORIZONTAL, then VERTICAL):
//  * edgeBlur.rgb: a 15-tap Gaussian of the stylized colour (-7..7 px x render scale, sigma = 3.5 px);
//  * edgeBlurControl.r, the softening mask: the normalised Gaussian sum of edgeCtrl.R x t, t =
//    saturate(5 edge^5) (edge = the Sobel magnitude) in H, of the H result in V. (The reference multiplied
//    by the unclamped 5 edge^5, which reaches thousands on depth edges; t <= 1 keeps the mask within the
//    control's own range.) Negative edgeCtrl.R gives a negative mask: the edge filter sharpens there.
//  * edgeBlurControl.g, the contour: a Gaussian-weighted dilation of the line t over radius
//    rc = contourWidth x edgeCtrl.G (x render scale, at most 20 px x render scale), max over |a| <= rc of
//    t(p + a) exp(-a^2 / (2 (rc / 2)^2)); separable (the product of the H and V weights is the isotropic
//    Gaussian), so the line widens with edge.G; x saturate(edgeCtrl.G) after V, so it also darkens with it.
//    Both passes use the destination's edge.G (an approximation where edge.G changes within the radius).
// Runs only where an edge or abstraction control is set within the offset reach (offset.b, offset.a: the
// smudging pass reads edgeBlur where abstraction is painted); elsewhere edgeBlur is the unblurred colour and
// edgeBlurControl is 0, which is what the full computation gives there.
#include "../common/common.glsl"
#include "charcoal_common.glsl"

#if defined(HORIZONTAL)
uniform sampler2D u_stylization;
uniform sampler2D u_edges;
const ivec2 kDir = ivec2(1, 0);
#else
uniform sampler2D u_edgeBlur;
uniform sampler2D u_edgeBlurControl;
const ivec2 kDir = ivec2(0, 1);
#endif
uniform sampler2D u_edgeCtrl;
uniform sampler2D u_offset;
uniform float u_contourWidth; // x render scale

layout(location = 0) out vec4 o_edgeBlur;
layout(location = 1) out vec4 o_edgeBlurControl;

ivec2 gLast;
vec4 fetchAt(sampler2D s, ivec2 q) { return finiteOr0(texelFetch(s, clamp(q, ivec2(0), gLast), 0)); }

#if defined(HORIZONTAL)
float lineAt(ivec2 q) {
    float e = sane(fetchAt(u_edges, q).g, 0.0, 100.0);
    return clamp(5.0 * pow(e, 5.0), 0.0, 1.0);
}
#endif

void main() {
    ivec2 p = pixelCoord();
    gLast = textureSize(u_offset, 0) - 1;
    vec2 flags = finiteOr0(texelFetch(u_offset, p, 0)).ba;
#if defined(HORIZONTAL)
    vec4 c = fetchAt(u_stylization, p);
    if (max(flags.x, flags.y) <= 0.0) {
        o_edgeBlur = c;
        o_edgeBlurControl = vec4(0.0);
        return;
    }
#else
    vec4 c = fetchAt(u_edgeBlur, p);
    if (max(flags.x, flags.y) <= 0.0) {
        o_edgeBlur = c;
        o_edgeBlurControl = fetchAt(u_edgeBlurControl, p);
        return;
    }
#endif
    float scale = sane(u_renderScale, 0.25, 2.0);
    int rb = clamp(int(floor(7.0 * scale + 0.5)), 1, 14);
    float sb = 3.5 * scale;
    float g = sane(texelFetch(u_edgeCtrl, p, 0).g, 0.0, 10.0);
    float rc = min(sane(u_contourWidth, 0.0, 40.0) * g, 20.0 * scale);
    int rcTaps = int(floor(rc));
    float sc = max(0.5 * rc, 1e-3);
    int taps = max(rb, rcTaps);

    vec3 colour = c.rgb;
    float wsum = 1.0;
#if defined(HORIZONTAL)
    float t0 = lineAt(p);
    float mask = sane(texelFetch(u_edgeCtrl, p, 0).r, -10.0, 10.0) * t0;
    float contour = rc > 0.0 ? t0 : 0.0;
#else
    vec4 ctl = fetchAt(u_edgeBlurControl, p);
    float mask = ctl.r;
    float contour = rc > 0.0 ? ctl.g : 0.0;
#endif
    for (int a = 1; a <= taps; ++a) {
        for (int side = -1; side <= 1; side += 2) {
            ivec2 q = p + kDir * (a * side);
#if defined(HORIZONTAL)
            float t = lineAt(q);
            float cg = t;
#else
            vec4 cq = fetchAt(u_edgeBlurControl, q);
            float cg = cq.g;
#endif
            if (a <= rb) {
                float w = exp(-float(a * a) / (2.0 * sb * sb));
#if defined(HORIZONTAL)
                colour += w * fetchAt(u_stylization, q).rgb;
                mask += w * sane(fetchAt(u_edgeCtrl, q).r, -10.0, 10.0) * t;
#else
                colour += w * fetchAt(u_edgeBlur, q).rgb;
                mask += w * cq.r;
#endif
                if (side > 0) wsum += 2.0 * w;
            }
            if (a <= rcTaps) contour = max(contour, cg * exp(-float(a * a) / (2.0 * sc * sc)));
        }
    }
#if defined(VERTICAL)
    contour *= clamp(g, 0.0, 1.0);
#endif
    o_edgeBlur = finiteOr0(vec4(colour / wsum, c.a));
    o_edgeBlurControl = finiteOr0(vec4(mask / wsum, clamp(contour, 0.0, 1.0), 0.0, 0.0));
}
