// Oil 12/13, impasto: the paint's relief. Height = the flow-smoothed brush noise (paint.A); its slope by
// central differences, scaled by the bump scale impasto / 10 x render scale (so the relief keeps its look
// at any render scale) and by the paint's thickness min(mask, 2): no paint, no relief. RG slope (within
// +-64), B height, A saturate(mask) (where the impasto lighting applies).
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_paint;
uniform sampler2D u_paintMask;
uniform float u_impasto;

layout(location = 0) out vec4 o_paintRelief;

float heightAt(ivec2 q) { return clamp(finiteOr0(fetchClamped(u_paint, q)).a, -4.0, 5.0); }

void main() {
    ivec2 p = pixelCoord();
    float mask = sane(texelFetch(u_paintMask, p, 0).r, 0.0, 4.0);
    float h = heightAt(p);
    vec2 slope = vec2(0.0);
    float bump = sane(u_impasto, 0.0, 1e4) / 10.0 * sane(u_renderScale, 0.25, 2.0) * min(mask, 2.0);
    if (bump > 0.0) {
        vec2 g = 0.5 * vec2(heightAt(p + ivec2(1, 0)) - heightAt(p - ivec2(1, 0)),
                            heightAt(p + ivec2(0, 1)) - heightAt(p - ivec2(0, 1)));
        slope = clamp(bump * g, vec2(-64.0), vec2(64.0));
    }
    o_paintRelief = finiteOr0(vec4(slope, h, clamp(mask, 0.0, 1.0)));
}
