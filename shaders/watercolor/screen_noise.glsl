// Smooth screen-space value noise for the watercolor passes (hand tremor, bloom edges). Integer hash, so it
// is the same on every GPU and frame: the wobble of an outline does not crawl while the camera is still.

uint hashU(uvec3 v) {
    v = v * 1664525u + 1013904223u;
    v.x += v.y * v.z;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    v ^= v >> 16u;
    v.x += v.y * v.z;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    return v.x ^ v.y ^ v.z;
}

// Lattice value in -1..1.
float latticeValue(ivec2 c, uint seed) {
    return float(hashU(uvec3(uvec2(c + 32768), seed)) & 0xffffu) / 32767.5 - 1.0;
}

// Value noise in -1..1 with smoothstep interpolation, one lattice cell per unit of x.
float valueNoise(vec2 x, uint seed) {
    vec2 i = floor(x), f = x - i;
    vec2 s = f * f * (3.0 - 2.0 * f);
    ivec2 c = ivec2(i);
    float a = latticeValue(c, seed), b = latticeValue(c + ivec2(1, 0), seed);
    float d = latticeValue(c + ivec2(0, 1), seed), e = latticeValue(c + ivec2(1, 1), seed);
    return mix(mix(a, b, s.x), mix(d, e, s.x), s.y);
}

// Two octaves (1 and 1/2.1 of the wavelength, weights 0.7 and 0.3): about -1..1, smooth over `x` units.
float tremorNoise(vec2 x, uint seed) {
    return 0.7 * valueNoise(x, seed) + 0.3 * valueNoise(x * 2.1 + 17.3, seed + 101u);
}
