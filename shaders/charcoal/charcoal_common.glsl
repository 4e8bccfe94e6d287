// Helpers shared by the charcoal passes (after common.glsl).

float sane(float v, float lo, float hi) {
    return (isnan(v) || isinf(v)) ? 0.0 : clamp(v, lo, hi);
}

vec3 saneRgb(vec3 c) {
    return clamp(finiteOr0(vec4(c, 0.0)).rgb, 0.0, 1.0);
}

// The offset spread's reach in pixels (the reference's 81 taps at render scale 1), also the reach of every
// flag scan: 40 px x render scale, at most 80.
int spreadReach() {
    return clamp(int(floor(40.0 * sane(u_renderScale, 0.25, 2.0) + 0.5)), 1, 80);
}

// Whether the offset controls are set anywhere in reach, found with few fetches. offset.b (abstraction) and
// offset.a (edge) hold non-negative flags, so a bilinear fetch sees a flag in any of the texels it averages
// (no value can cancel another):
//  * the offset pass sets them where any control is set in the texels x-1 .. x+2 of the row;
//  * the H scan fetches at the corner of columns (c, c+1) and rows (y, y+1), which sees the controls of
//    columns c-1 .. c+3 in rows y, y+1: fetches 5 px apart cover the row's reach (17 fetches for +-40 px);
//  * the V scan fetches the H flags at the corner of rows (r, r+1), which sees the controls of rows
//    r .. r+2: fetches 3 px apart cover the column's reach (27 fetches for +-40 px).
// Every test is conservative (it may see a little beyond the reach, never less), so the passes that skip
// work where no flag is found give exactly what the full computation gives there.
vec2 scanFlags(sampler2D offsetTex, ivec2 p, bool horizontal, int reach) {
    vec2 size = vec2(textureSize(offsetTex, 0));
    vec2 found = vec2(0.0);
    if (horizontal) {
        for (int c = p.x - reach + 1; c - 1 <= p.x + reach && min(found.x, found.y) <= 0.0; c += 5)
            found = max(found, texture(offsetTex, vec2(float(c) + 1.0, float(p.y) + 1.0) / size).ba);
    } else {
        for (int r = p.y - reach; r <= p.y + reach && min(found.x, found.y) <= 0.0; r += 3)
            found = max(found, texture(offsetTex, vec2(float(p.x) + 0.5, float(r) + 1.0) / size).ba);
    }
    return vec2(found.x > 0.0 ? 1.0 : 0.0, found.y > 0.0 ? 1.0 : 0.0);
}
