// Helpers shared by the charcoal passes (after common.glsl).

float sane(float v, float lo, float hi) {
    return (isnan(v) || isinf(v)) ? 0.0 : clamp(v, lo, hi);
}

vec3 saneRgb(vec3 c) {
    return clamp(finiteOr0(vec4(c, 0.0)).rgb, 0.0, 1.0);
}

// The offset spread's reach in pixels (the reference's 81 taps at render scale 1), also the reach of the
// tile grid's B and A flags: 40 px x render scale, at most 80.
int spreadReach() {
    return clamp(int(floor(40.0 * sane(u_renderScale, 0.25, 2.0) + 0.5)), 1, 80);
}

// The tile grid (offsetTiles, a fixed 128 x 128 target): one texel per cell x cell block of the internal
// image, cell = the smallest size that makes 128 x 128 cells cover it (8 px at 960x540, 15 px at 1920x1080).
int tileCell(ivec2 imageSize, ivec2 gridSize) {
    return max(max((imageSize.x + gridSize.x - 1) / gridSize.x, (imageSize.y + gridSize.y - 1) / gridSize.y), 1);
}

// The dilated tile flags under pixel p (offsetTiles after tilesV): B, A: an abstraction / edge control is set
// within the spread reach (a box of +-spreadReach()); R: an abstraction control within the reach of the
// blend blur's first pass (+-(spreadReach() + 2 mixingRadius + 2)). Conservative: a flag may be set a tile
// beyond its reach, never missing within it.
vec4 tileFlags(sampler2D tiles, ivec2 p, ivec2 imageSize) {
    ivec2 grid = textureSize(tiles, 0);
    ivec2 t = clamp(p / tileCell(imageSize, grid), ivec2(0), grid - 1);
    return finiteOr0(texelFetch(tiles, t, 0));
}
