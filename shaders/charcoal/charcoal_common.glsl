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

// Whether the offset controls are set anywhere in reach: offset.b (abstraction) and offset.a (edge) hold
// non-negative flags after the offset pass, so one bilinear fetch halfway between two texels sees both
// (no value can cancel another). Returns the largest flags found in +-reach along `dir` (and at p).
vec2 scanFlags(sampler2D offsetTex, ivec2 p, ivec2 dir, int reach) {
    vec2 size = vec2(textureSize(offsetTex, 0));
    vec2 centre = vec2(p) + 0.5;
    vec2 found = max(texelFetch(offsetTex, p, 0).ba, vec2(0.0));
    for (int a = 1; a <= reach && min(found.x, found.y) <= 0.0; a += 2) {
        float o = float(a) + (a == reach ? 0.0 : 0.5); // texels a and a + 1 (the last alone when reach is odd)
        vec4 plus = texture(offsetTex, (centre + vec2(dir) * o) / size);
        vec4 minus = texture(offsetTex, (centre - vec2(dir) * o) / size);
        found = max(found, max(plus.ba, minus.ba));
    }
    return vec2(found.x > 0.0 ? 1.0 : 0.0, found.y > 0.0 ? 1.0 : 0.0);
}
