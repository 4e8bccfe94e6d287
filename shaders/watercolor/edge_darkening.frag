// Watercolor 5/8, edge darkening: pigment pools at the rim of a wash and deepens its own hue there.
//   k = edge.R control (x5 when positive); e0 = max(blurredEdge - 0.1, 0) x I x (1 + k)
//   (I = edgeDarkeningIntensity x render scale; the 0.1 floor keeps the soft Sobel response of shading
//   gradients, the terminator and curved interiors, from drawing lines);
//   e0 *= saturate(5 |c - paper|) (none on bare paper); e0 *= saturate(1 - 3 bleed) (none inside bleeds);
//   depth weighting, inner side only: for the 4 axes through the pixel (neighbours at the darkening width
//   on both sides, linear depth d), J = d - d(nearer side), K = d(other side) - d; the pixel is outside a
//   silhouette by smoothstep(0.005, 0.02, J) x (1 - smoothstep(0.25, 0.75, K / J)): a nearer surface on
//   one side and no further recession on the other (a step down, not a curved surface turning away);
//   e0 *= 1 - that (largest over the axes). So the darkening is not symmetric across silhouettes: it stays
//   inside the near wash and leaves the object behind alone;
//   soft cap: e = L (1 - exp(-e0 / L)), L = edgeDarkeningLimit (the exponent approaches 1 + L, never
//   beyond: at the default L = 1 the rim is at most a second layer of the same pigment, c^2);
//   c' = c^(1 + e).
#include "../common/common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_edgeBlur;
uniform sampler2D u_edgeCtrl;
uniform sampler2D u_bleeding;
uniform sampler2D u_linearDepth;
uniform float u_edgeDarkeningIntensity; // x render scale
uniform float u_edgeDarkeningWidth;     // x render scale
uniform float u_edgeDarkeningLimit;
uniform vec3 u_substrateColor;

layout(location = 0) out vec4 o_stylization;

float depthAt(ivec2 q) {
    return finiteOr0(fetchClamped(u_linearDepth, q)).r;
}

void main() {
    ivec2 p = pixelCoord();
    vec4 c = texelFetch(u_stylization, p, 0);
    float edge = max(finiteOr0(texelFetch(u_edgeBlur, p, 0)).g, 0.0);
#if defined(LIVE_EDGE_INTENSITY)
    float k = clamp(finiteOr0(texelFetch(u_edgeCtrl, p, 0)).r, -10.0, 10.0);
#else
    float k = 0.0; // nothing in the scene drives edge.intensity
#endif
#if defined(LIVE_ABSTRACTION_BLENDING)
    float bleed = clamp(finiteOr0(texelFetch(u_bleeding, p, 0)).a, 0.0, 1.0);
#else
    const float bleed = 0.0; // nothing bleeds in this scene
#endif
    float intensity = clamp(isnan(u_edgeDarkeningIntensity) ? 0.0 : u_edgeDarkeningIntensity, 0.0, 1e4);
    float limit = clamp(isnan(u_edgeDarkeningLimit) ? 1.0 : u_edgeDarkeningLimit, 0.0, 63.0);
    if (k > 0.0) k *= 5.0;
    vec3 rgb = clamp(c.rgb, 0.0, 1.0);
    float e = max(edge - 0.1, 0.0) * intensity * (1.0 + k);
    e *= clamp(5.0 * length(rgb - clamp(u_substrateColor, 0.0, 1.0)), 0.0, 1.0);
    e *= clamp(1.0 - 3.0 * bleed, 0.0, 1.0);
    if (e > 0.0) {
        int r = int(clamp(isnan(u_edgeDarkeningWidth) ? 1.0 : u_edgeDarkeningWidth, 1.0, 80.0) + 0.5);
        float d = depthAt(p), outer = 0.0;
        const ivec2 dirs[4] = ivec2[4](ivec2(1, 0), ivec2(0, 1), ivec2(1, 1), ivec2(1, -1));
        for (int i = 0; i < 4; ++i) {
            float a = depthAt(p + dirs[i] * r), b = depthAt(p - dirs[i] * r);
            // Nearer on one side by J, and the other side recedes by less than J / 2: a step down from a
            // nearer surface (this pixel is outside its silhouette), not a surface turning away.
            float ja = d - a, jb = d - b;
            outer = max(outer, smoothstep(0.005, 0.02, ja) * (1.0 - smoothstep(0.25, 0.75, -jb / max(ja, 1e-6))));
            outer = max(outer, smoothstep(0.005, 0.02, jb) * (1.0 - smoothstep(0.25, 0.75, -ja / max(jb, 1e-6))));
        }
        e *= 1.0 - outer;
    }
    e = limit > 1e-6 ? limit * (1.0 - exp(-max(e, 0.0) / limit)) : 0.0;
    rgb = pow(max(rgb, vec3(1e-6)), vec3(1.0 + e));
    o_stylization = finiteOr0(vec4(rgb, c.a));
}
