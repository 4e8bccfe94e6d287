// Oil 1/12, gaps and overlaps (edge.B), the paint mask, pigment variation and density (one pass: the density
// reads only the pixel). The mask starts as the painted coverage (colour alpha): 0 bare canvas, 1 a full
// layer of paint. Along the Sobel edges, within the reach w = gapsOverlapsWidth x |edge.B| px (x render
// scale) measured along the edge gradient:
//  * gaps (edge.B < 0): where the strongest edge within the reach exceeds 0.2, the canvas shows through:
//    the colour goes to the canvas and the mask to 0, fully at edge.B <= -0.25;
//  * overlaps (edge.B > 0): the stroke from across the edge (the pixel w px up the edge gradient) lies over
//    this one: the colour moves toward it by up to 0.6, and the mask thickens by as much (a double layer).
// Then variation (pigment.R): the hue turns by 35 deg per unit in YIQ (luma kept, within +-1.5 units). Density
// d = pigment.B: more pigment is denser, darker paint laid thicker: c' = c^(1 + d) and mask += d for d > 0
// (the reference's rho = lerp(1, 2, d), mask += d); less is thinner paint: mask x max(1 + 0.6 d, 0) (0.4 at
// d = -1: a thin layer the canvas shows through, which the pigment application breaks up on the weave;
// bare canvas from d = -5/3). The mask is kept within 0..4.
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_edges;
uniform sampler2D u_edgeCtrl;
uniform sampler2D u_pigmentCtrl;
uniform vec3 u_substrateColor;
uniform float u_gapsOverlapsWidth; // px, x render scale

layout(location = 0) out vec4 o_stylization;
layout(location = 1) out vec4 o_paintMask;

float edgeAt(vec2 q) { return sane(textureLod(u_edges, q / u_targetSize, 0.0).r, 0.0, 1e3); }

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    float mask = clamp(c.a, 0.0, 1.0);
#if defined(LIVE_EDGE_TRANSITION)
    float ctrl = controlAt(u_edgeCtrl, p).b;
#else
    const float ctrl = 0.0; // nothing in the scene drives edge.transition
#endif
    float reach = sane(u_gapsOverlapsWidth, 0.0, 80.0) * min(abs(ctrl), 4.0);
    vec3 rgb = clamp(c.rgb, 0.0, 1.0);
    if (mask > 0.01 && reach >= 0.5) { // most pixels of most frames skip this
        vec2 x = vec2(p) + 0.5;
        float e = edgeAt(x);
        vec2 grad = vec2(edgeAt(x + vec2(1, 0)) - edgeAt(x - vec2(1, 0)),
                         edgeAt(x + vec2(0, 1)) - edgeAt(x - vec2(0, 1)));
        vec2 dir = dot(grad, grad) > 1e-12 ? normalize(grad) : vec2(0.0);
        if (ctrl < 0.0) {
            float strongest = max(e, max(edgeAt(x + dir * reach), edgeAt(x - dir * reach)));
            float t = smoothstep(0.2, 0.35, strongest) * clamp(-ctrl * 4.0, 0.0, 1.0);
            rgb = mix(rgb, clamp(u_substrateColor, 0.0, 1.0), t);
            mask *= 1.0 - t;
        } else if (e > 0.05 && dir != vec2(0.0)) {
            vec4 other = finiteOr0(textureLod(u_stylization, (x + dir * reach) / u_targetSize, 0.0));
            float t = 0.6 * smoothstep(0.05, 0.3, e) * clamp(ctrl * 4.0, 0.0, 1.0) * clamp(other.a, 0.0, 1.0);
            rgb = clamp(mix(rgb, other.rgb, t), 0.0, 1.0);
            mask += t;
        }
    }
#if defined(LIVE_PIGMENT_VARIATION) || defined(LIVE_PIGMENT_DENSITY)
    vec4 pigment = controlAt(u_pigmentCtrl, p);
#else
    const vec4 pigment = vec4(0.0); // nothing drives variation or density
#endif
    float variation = clamp(pigment.r, -1.5, 1.5);
    if (variation != 0.0) {
        const mat3 toYiq = mat3(0.299, 0.596, 0.211, 0.587, -0.274, -0.523, 0.114, -0.322, 0.312);
        const mat3 toRgb = mat3(1.0, 1.0, 1.0, 0.956, -0.272, -1.106, 0.621, -0.647, 1.703);
        vec3 yiq = toYiq * rgb;
        float a = radians(35.0) * variation;
        yiq.yz = mat2(cos(a), sin(a), -sin(a), cos(a)) * yiq.yz;
        rgb = clamp(toRgb * yiq, 0.0, 1.0);
    }
    float d = pigment.b;
    if (mask > 0.0) {
        if (d > 0.0) {
            rgb = pow(max(rgb, vec3(1e-6)), vec3(1.0 + d));
            mask += d;
        } else {
            mask *= max(1.0 + 0.5 * d, 0.0);
        }
    }
    o_stylization = finiteOr0(vec4(rgb, c.a));
    o_paintMask = vec4(clamp(mask, 0.0, 4.0), 0.0, 0.0, 1.0);
}
