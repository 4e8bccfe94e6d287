// Watercolor 7/8, pigment application: dry brush and granulation. Skipped where alpha < 0.01.
// h = paper height (substrate.B), a = application (pigment.G).
//  * granulation (the reference's, with d = h + a >= 0): a' = |a| + 0.2; a' = lerp(a', 5a', luma(c));
//    h' = 0.2h + 0.8; c' = c^(1 + D a' (1 - h')), D = pigmentDensity; blended back to c by
//    saturate(5 |c - paper|).
//  * dry brush (a < 0): a dry brush skims the peaks of the paper and skips its valleys. The height is first
//    averaged along the paper's fibre direction (texture x; 5 taps 3 px apart, x render scale), so the skips
//    are dragged streaks rather than salt, and joined by brush marks (screen noise stretched 10:1 along x,
//    24 x 2.4 px x render scale): tooth = 0.65 (drag - 0.5) + 0.1 streak. Paper shows where the tooth lies
//    below the water line w = 0.76 (-0.23 + 0.36 (-a)): none at a = 0, a few % of paper at a ~ -0.3,
//    most at -1 (cold press, roughness 1: the paint stays on the highest peaks even at -1); the transition
//    is smoothstep(saturate((w - tooth) T)), T = 8 (20 - drybrushThreshold) (crisp skips), so a threshold
//    of 20 turns dry brush off. (The reference's lerp(c, paper, saturate(|h + a| T)) went from 1 % to 99 % paper
//    between -0.4 and -0.8 and erased the object at -1.)
#include "../common/common.glsl"
#include "screen_noise.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_substrate;
uniform sampler2D u_pigmentCtrl;
uniform float u_pigmentDensity;
uniform float u_drybrushThreshold;
uniform vec3 u_substrateColor;

layout(location = 0) out vec4 o_stylization;

float heightAt(ivec2 q) {
    return clamp(finiteOr0(fetchClamped(u_substrate, q)).b, 0.0, 1.0);
}

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    o_stylization = c;
    if (c.a < 0.01) return;
    float h = heightAt(p);
#if defined(LIVE_PIGMENT_APPLICATION)
    float a = clamp(finiteOr0(texelFetch(u_pigmentCtrl, p, 0)).g, -10.0, 10.0);
#else
    const float a = 0.0; // nothing in the scene drives pigment.application: no dry brush
#endif
    vec3 paper = clamp(u_substrateColor, 0.0, 1.0);
    vec3 rgb = clamp(c.rgb, 0.0, 1.0);
    if (h + a >= 0.0) {
        float D = clamp(isnan(u_pigmentDensity) ? 5.0 : u_pigmentDensity, 0.0, 1e4);
        float ap = abs(a) + 0.2;
        ap = mix(ap, 5.0 * ap, luma(rgb));
        float hp = 0.2 * h + 0.8;
        vec3 granulated = pow(max(rgb, vec3(1e-6)), vec3(clamp(1.0 + D * ap * (1.0 - hp), 0.0, 64.0)));
        rgb = mix(rgb, granulated, clamp(5.0 * length(rgb - paper), 0.0, 1.0));
    }
    if (a < 0.0) {
        float T = 8.0 * clamp(20.0 - (isnan(u_drybrushThreshold) ? 15.0 : u_drybrushThreshold), 0.0, 1e4);
        int s = max(int(3.0 * u_renderScale + 0.5), 1);
        float drag = (h + heightAt(p + ivec2(s, 0)) + heightAt(p - ivec2(s, 0)) + heightAt(p + ivec2(2 * s, 0)) +
                      heightAt(p - ivec2(2 * s, 0))) / 5.0;
        // Brush marks: a screen-space noise stretched 10:1 along the stroke (the fibre direction) joins the
        // paper's tooth, so the skips come in dragged streaks.
        float streak = tremorNoise(vec2((float(p.x) + 0.5) / (24.0 * u_renderScale),
                                        (float(p.y) + 0.5) / (2.4 * u_renderScale)), 41u);
        float tooth = 0.65 * (drag - 0.5) + 0.1 * streak;
        float waterLine = 0.76 * (-0.23 + 0.36 * min(-a, 10.0));
        float skip = smoothstep(0.0, 1.0, clamp((waterLine - tooth) * T, 0.0, 1.0));
        rgb = mix(rgb, paper, skip);
    }
    o_stylization = finiteOr0(vec4(rgb, c.a));
}
