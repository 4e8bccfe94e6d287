// Charcoal 1/12, offset controls: offset = (mixing, smudging, abstraction flag, edge flag).
// Mixing = abstraction.B, smudging = abstraction.R, read as 0..10: neither has an opposite, so a negative
// value means none (it cancels a positive scene-wide offset rather than inverting the effect). The flags
// (1 where mixing or smudging is set at x-1 .. x+2 of the row; 1 where edge softening or contour is) let the
// later passes find out cheaply whether anything is set in their reach (charcoal_common.glsl, scanFlags).
#include "../common/common.glsl"
#include "charcoal_common.glsl"

uniform sampler2D u_abstractionCtrl;
uniform sampler2D u_edgeCtrl;

layout(location = 0) out vec4 o_offset;

void main() {
    ivec2 p = pixelCoord();
    vec4 a = texelFetch(u_abstractionCtrl, p, 0);
    float mixing = sane(a.b, 0.0, 10.0), smudging = sane(a.r, 0.0, 10.0);
    // The flags cover the texels x-1 .. x+2 of the row (the scans fetch 5 px apart, charcoal_common.glsl).
    ivec2 last = textureSize(u_abstractionCtrl, 0) - 1;
    bool abstraction = false, edge = false;
    for (int dx = -1; dx <= 2; ++dx) {
        ivec2 q = clamp(p + ivec2(dx, 0), ivec2(0), last);
        vec4 aq = dx == 0 ? a : texelFetch(u_abstractionCtrl, q, 0);
        vec4 eq = texelFetch(u_edgeCtrl, q, 0);
        abstraction = abstraction || sane(aq.b, 0.0, 10.0) > 0.0 || sane(aq.r, 0.0, 10.0) > 0.0;
        edge = edge || sane(eq.r, -10.0, 10.0) != 0.0 || sane(eq.g, 0.0, 10.0) > 0.0;
    }
    o_offset = vec4(mixing, smudging, abstraction ? 1.0 : 0.0, edge ? 1.0 : 0.0);
}
