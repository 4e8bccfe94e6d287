// Shared helpers of the oil passes: sane scalars and controls, Gaussian weights, the tangent of the flow
// field, and an integer hash for the brush noise (the same on every GPU and frame).

float sane(float v, float lo, float hi) { return (isnan(v) || isinf(v)) ? lo : clamp(v, lo, hi); }

// A control value read from a control target, kept within +-10 (the documented extreme).
vec4 controlAt(sampler2D s, ivec2 p) { return clamp(finiteOr0(texelFetch(s, p, 0)), -10.0, 10.0); }

// Unnormalised Gaussian weight of offset x for standard deviation sigma (> 0).
float gaussian(float x, float sigma) { return exp(-0.5 * x * x / (sigma * sigma)); }

// Hash of an integer lattice point and a seed to 0..1.
float hash01(ivec2 c, uint seed) {
    uvec2 q = uvec2(c + 65536);
    uint h = q.x * 0x8da6b343u ^ q.y * 0xd8163841u ^ seed * 0xcb1ab31fu;
    h ^= h >> 13u;
    h *= 0x5bd1e995u;
    h ^= h >> 15u;
    return float(h & 0xffffu) / 65535.0;
}

// Value noise in 0..1, one lattice cell per unit of x, smoothstep interpolation.
float valueNoise01(vec2 x, uint seed) {
    vec2 i = floor(x), f = x - i;
    vec2 s = f * f * (3.0 - 2.0 * f);
    ivec2 c = ivec2(i);
    float a = hash01(c, seed), b = hash01(c + ivec2(1, 0), seed);
    float d = hash01(c + ivec2(0, 1), seed), e = hash01(c + ivec2(1, 1), seed);
    return mix(mix(a, b, s.x), mix(d, e, s.x), s.y);
}

// The paint's colour is opaque: overlay of a base by a blend value (0.5 keeps the base).
vec3 overlayBlend(vec3 base, vec3 blend) {
    vec3 lo = 2.0 * base * blend;
    vec3 hi = 1.0 - 2.0 * (1.0 - base) * (1.0 - blend);
    return mix(lo, hi, step(0.5, base));
}

// Tangent flow of a structure tensor (E, F, G): the eigenvalues l1,2 = (E + G +- sqrt((E - G)^2 + 4 F^2)) / 2;
// the tangent is the minor eigenvector, the larger of (l1 - E, -F) and (-F, l1 - G) normalised ((0, 1) where
// the tensor is isotropic); the anisotropy (l1 - l2) / (l1 + l2) (0 where both are 0). RG tangent, B
// anisotropy.
vec3 tangentFlow(vec3 t) {
    float E = t.x, F = t.y, G = t.z;
    float root = sqrt(max((E - G) * (E - G) + 4.0 * F * F, 0.0));
    float l1 = 0.5 * (E + G + root), l2 = 0.5 * (E + G - root);
    vec2 a = vec2(l1 - E, -F), b = vec2(-F, l1 - G);
    vec2 v = dot(a, a) >= dot(b, b) ? a : b;
    float len = length(v);
    vec2 tangent = len > 1e-12 ? v / len : vec2(0.0, 1.0);
    float sum = l1 + l2;
    float anisotropy = sum > 1e-12 ? clamp((l1 - l2) / sum, 0.0, 1.0) : 0.0;
    return vec3(tangent, anisotropy);
}
