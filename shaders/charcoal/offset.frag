// Charcoal 1/12, offset controls: offset = (mixing, smudging, abstraction flag, edge flag).
// Mixing = abstraction.B, smudging = abstraction.R, read as 0..10: neither has an opposite, so a negative
// value means none (it cancels a positive scene-wide offset rather than inverting the effect). The flags
// (1 where mixing or smudging is set; 1 where edge softening or contour is) are reduced to the tile grid
// (tiles.frag), which tells the later passes cheaply whether anything is set in their reach.
#include "../common/common.glsl"
#include "charcoal_common.glsl"

uniform sampler2D u_abstractionCtrl;
uniform sampler2D u_edgeCtrl;

layout(location = 0) out vec4 o_offset;

void main() {
    ivec2 p = pixelCoord();
    vec4 a = texelFetch(u_abstractionCtrl, p, 0);
    vec4 e = texelFetch(u_edgeCtrl, p, 0);
    float mixing = sane(a.b, 0.0, 10.0), smudging = sane(a.r, 0.0, 10.0);
    bool edge = sane(e.r, -10.0, 10.0) != 0.0 || sane(e.g, 0.0, 10.0) > 0.0;
    o_offset = vec4(mixing, smudging, (mixing > 0.0 || smudging > 0.0) ? 1.0 : 0.0, edge ? 1.0 : 0.0);
}
