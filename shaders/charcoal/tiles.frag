// Charcoal, the tile grid of the offset flags (bookkeeping on a fixed 128 x 128 target, no image work):
//  REDUCE: each tile = the largest flags (offset.b, offset.a) in its cell x cell block of the internal image,
//          read with bilinear fetches at texel corners (each sees a 2 x 2 block; the flags are >= 0, so no
//          value can cancel another); R = B.
//  DILATE_H, then DILATE_V: the largest flags within k tiles along the row / column, k = floor(reach / cell)
//          + 1, so a tile's flags cover every pixel of it out to `reach`: B and A to the spread reach
//          (spreadReach()), R to the blend blur's (spreadReach() + 2 mixingRadius + 2).
// The passes that read the grid (tileFlags) skip their work where it says nothing is in reach.
#include "../common/common.glsl"
#include "charcoal_common.glsl"

uniform sampler2D u_offset; // DILATE_*: bound for its size only (the internal size sets the cell)
#if !defined(REDUCE)
uniform sampler2D u_offsetTiles;
#endif
uniform float u_mixingRadius; // x render scale

layout(location = 0) out vec4 o_offsetTiles;

void main() {
    ivec2 t = pixelCoord();
#if defined(REDUCE)
    ivec2 image = textureSize(u_offset, 0);
    int cell = tileCell(image, ivec2(u_targetSize));
    vec2 size = vec2(image);
    ivec2 origin = t * cell;
    vec2 found = vec2(0.0);
    if (all(lessThan(origin, image)))
        for (int j = 0; j < cell; j += 2)
            for (int i = 0; i < cell; i += 2)
                found = max(found, texture(u_offset, (vec2(origin + ivec2(i, j)) + 1.0) / size).ba);
    found = vec2(found.x > 0.0 ? 1.0 : 0.0, found.y > 0.0 ? 1.0 : 0.0);
    o_offsetTiles = vec4(found.x, 0.0, found);
#else
    ivec2 grid = textureSize(u_offsetTiles, 0);
    int cell = tileCell(textureSize(u_offset, 0), grid);
    int reach = spreadReach();
    int wide = reach + int(ceil(2.0 * sane(u_mixingRadius, 0.0, 120.0))) + 2;
    int k = reach / cell + 1, kWide = wide / cell + 1;
#if defined(DILATE_H)
    const ivec2 dir = ivec2(1, 0);
#else
    const ivec2 dir = ivec2(0, 1);
#endif
    vec4 f = texelFetch(u_offsetTiles, t, 0);
    for (int a = 1; a <= kWide; ++a) {
        vec4 plus = texelFetch(u_offsetTiles, clamp(t + dir * a, ivec2(0), grid - 1), 0);
        vec4 minus = texelFetch(u_offsetTiles, clamp(t - dir * a, ivec2(0), grid - 1), 0);
        f.r = max(f.r, max(plus.r, minus.r));
        if (a <= k) f.ba = max(f.ba, max(plus.ba, minus.ba));
    }
    o_offsetTiles = f;
#endif
}
