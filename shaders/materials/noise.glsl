// Simplex noise (2D, 3D) and NoiseFX: per enabled control channel n = simplex(P * scale) * intensity +
// shift, P = uv (NOISE_<CHANNEL>_UV) or position * 0.25 (NOISE_<CHANNEL>_OBJECT / _WORLD), added to the
// painted values. The same algorithm, step for step, as core/scene/simplex.cpp (CPU reference).

uint simplexHash(ivec3 p) {
    uint h = uint(p.x) * 0x8da6b343u ^ uint(p.y) * 0xd8163841u ^ uint(p.z) * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

vec2 simplexGrad2(uint h) {
    uint k = h & 7u;
    if (k == 0u) return vec2(1.0, 1.0);
    if (k == 1u) return vec2(-1.0, 1.0);
    if (k == 2u) return vec2(1.0, -1.0);
    if (k == 3u) return vec2(-1.0, -1.0);
    if (k == 4u) return vec2(1.0, 0.0);
    if (k == 5u) return vec2(-1.0, 0.0);
    if (k == 6u) return vec2(0.0, 1.0);
    return vec2(0.0, -1.0);
}

vec3 simplexGrad3(uint h) {
    uint k = h % 12u;
    if (k < 4u) return vec3((k & 1u) == 0u ? 1.0 : -1.0, (k & 2u) == 0u ? 1.0 : -1.0, 0.0);
    if (k < 8u) return vec3((k & 1u) == 0u ? 1.0 : -1.0, 0.0, (k & 2u) == 0u ? 1.0 : -1.0);
    return vec3(0.0, (k & 1u) == 0u ? 1.0 : -1.0, (k & 2u) == 0u ? 1.0 : -1.0);
}

float simplexCorner2(vec2 x, uint h) {
    float t = 0.5 - dot(x, x);
    if (t <= 0.0) return 0.0;
    t *= t;
    return t * t * dot(simplexGrad2(h), x);
}

float simplexCorner3(vec3 x, uint h) {
    float t = 0.6 - dot(x, x);
    if (t <= 0.0) return 0.0;
    t *= t;
    return t * t * dot(simplexGrad3(h), x);
}

float simplex2(vec2 p) {
    const float F2 = 0.366025403784;
    const float G2 = 0.211324865405;
    float s = (p.x + p.y) * F2;
    vec2 i = floor(p + s);
    float t = (i.x + i.y) * G2;
    vec2 x0 = p - (i - t);
    ivec2 i1 = x0.x > x0.y ? ivec2(1, 0) : ivec2(0, 1);
    vec2 x1 = x0 - vec2(i1) + G2;
    vec2 x2 = x0 - 1.0 + 2.0 * G2;
    ivec2 ii = ivec2(i);
    float n = simplexCorner2(x0, simplexHash(ivec3(ii, 0))) + simplexCorner2(x1, simplexHash(ivec3(ii + i1, 0))) +
              simplexCorner2(x2, simplexHash(ivec3(ii + 1, 0)));
    return 70.0 * n;
}

float simplex3(vec3 p) {
    const float F3 = 1.0 / 3.0;
    const float G3 = 1.0 / 6.0;
    float s = (p.x + p.y + p.z) * F3;
    vec3 i = floor(p + s);
    float t = (i.x + i.y + i.z) * G3;
    vec3 x0 = p - (i - t);
    ivec3 i1, i2;
    if (x0.x >= x0.y) {
        if (x0.y >= x0.z) {
            i1 = ivec3(1, 0, 0);
            i2 = ivec3(1, 1, 0);
        } else if (x0.x >= x0.z) {
            i1 = ivec3(1, 0, 0);
            i2 = ivec3(1, 0, 1);
        } else {
            i1 = ivec3(0, 0, 1);
            i2 = ivec3(1, 0, 1);
        }
    } else {
        if (x0.y < x0.z) {
            i1 = ivec3(0, 0, 1);
            i2 = ivec3(0, 1, 1);
        } else if (x0.x < x0.z) {
            i1 = ivec3(0, 1, 0);
            i2 = ivec3(0, 1, 1);
        } else {
            i1 = ivec3(0, 1, 0);
            i2 = ivec3(1, 1, 0);
        }
    }
    vec3 x1 = x0 - vec3(i1) + G3;
    vec3 x2 = x0 - vec3(i2) + 2.0 * G3;
    vec3 x3 = x0 - 1.0 + 3.0 * G3;
    ivec3 ii = ivec3(i);
    float n = simplexCorner3(x0, simplexHash(ii)) + simplexCorner3(x1, simplexHash(ii + i1)) +
              simplexCorner3(x2, simplexHash(ii + i2)) + simplexCorner3(x3, simplexHash(ii + 1));
    return 32.0 * n;
}

#ifdef USE_NOISE
uniform vec3 u_noise[12]; // per channel: scale, intensity, shift

float noiseFx2(vec2 uv, int channel) {
    vec3 s = u_noise[channel];
    return simplex2(uv * s.x) * s.y + s.z;
}

float noiseFx3(vec3 position, int channel) {
    vec3 s = u_noise[channel];
    return simplex3(position * 0.25 * s.x) * s.y + s.z;
}
#endif

// Adds the enabled NoiseFX channels to the four control values (pigment, substrate, edge, abstraction).
void applyNoiseFx(inout vec3 c[4], vec2 uv, vec3 objectPos, vec3 worldPos) {
#ifdef USE_NOISE
#if defined(NOISE_PIGMENT_VARIATION_UV)
    c[0].x += noiseFx2(uv, 0);
#elif defined(NOISE_PIGMENT_VARIATION_OBJECT)
    c[0].x += noiseFx3(objectPos, 0);
#elif defined(NOISE_PIGMENT_VARIATION_WORLD)
    c[0].x += noiseFx3(worldPos, 0);
#endif
#if defined(NOISE_PIGMENT_APPLICATION_UV)
    c[0].y += noiseFx2(uv, 1);
#elif defined(NOISE_PIGMENT_APPLICATION_OBJECT)
    c[0].y += noiseFx3(objectPos, 1);
#elif defined(NOISE_PIGMENT_APPLICATION_WORLD)
    c[0].y += noiseFx3(worldPos, 1);
#endif
#if defined(NOISE_PIGMENT_DENSITY_UV)
    c[0].z += noiseFx2(uv, 2);
#elif defined(NOISE_PIGMENT_DENSITY_OBJECT)
    c[0].z += noiseFx3(objectPos, 2);
#elif defined(NOISE_PIGMENT_DENSITY_WORLD)
    c[0].z += noiseFx3(worldPos, 2);
#endif
#if defined(NOISE_SUBSTRATE_DISTORTION_UV)
    c[1].x += noiseFx2(uv, 3);
#elif defined(NOISE_SUBSTRATE_DISTORTION_OBJECT)
    c[1].x += noiseFx3(objectPos, 3);
#elif defined(NOISE_SUBSTRATE_DISTORTION_WORLD)
    c[1].x += noiseFx3(worldPos, 3);
#endif
#if defined(NOISE_SUBSTRATE_U_INCLINATION_UV)
    c[1].y += noiseFx2(uv, 4);
#elif defined(NOISE_SUBSTRATE_U_INCLINATION_OBJECT)
    c[1].y += noiseFx3(objectPos, 4);
#elif defined(NOISE_SUBSTRATE_U_INCLINATION_WORLD)
    c[1].y += noiseFx3(worldPos, 4);
#endif
#if defined(NOISE_SUBSTRATE_V_INCLINATION_UV)
    c[1].z += noiseFx2(uv, 5);
#elif defined(NOISE_SUBSTRATE_V_INCLINATION_OBJECT)
    c[1].z += noiseFx3(objectPos, 5);
#elif defined(NOISE_SUBSTRATE_V_INCLINATION_WORLD)
    c[1].z += noiseFx3(worldPos, 5);
#endif
#if defined(NOISE_EDGE_INTENSITY_UV)
    c[2].x += noiseFx2(uv, 6);
#elif defined(NOISE_EDGE_INTENSITY_OBJECT)
    c[2].x += noiseFx3(objectPos, 6);
#elif defined(NOISE_EDGE_INTENSITY_WORLD)
    c[2].x += noiseFx3(worldPos, 6);
#endif
#if defined(NOISE_EDGE_WIDTH_UV)
    c[2].y += noiseFx2(uv, 7);
#elif defined(NOISE_EDGE_WIDTH_OBJECT)
    c[2].y += noiseFx3(objectPos, 7);
#elif defined(NOISE_EDGE_WIDTH_WORLD)
    c[2].y += noiseFx3(worldPos, 7);
#endif
#if defined(NOISE_EDGE_TRANSITION_UV)
    c[2].z += noiseFx2(uv, 8);
#elif defined(NOISE_EDGE_TRANSITION_OBJECT)
    c[2].z += noiseFx3(objectPos, 8);
#elif defined(NOISE_EDGE_TRANSITION_WORLD)
    c[2].z += noiseFx3(worldPos, 8);
#endif
#if defined(NOISE_ABSTRACTION_DETAIL_UV)
    c[3].x += noiseFx2(uv, 9);
#elif defined(NOISE_ABSTRACTION_DETAIL_OBJECT)
    c[3].x += noiseFx3(objectPos, 9);
#elif defined(NOISE_ABSTRACTION_DETAIL_WORLD)
    c[3].x += noiseFx3(worldPos, 9);
#endif
#if defined(NOISE_ABSTRACTION_SHAPE_UV)
    c[3].y += noiseFx2(uv, 10);
#elif defined(NOISE_ABSTRACTION_SHAPE_OBJECT)
    c[3].y += noiseFx3(objectPos, 10);
#elif defined(NOISE_ABSTRACTION_SHAPE_WORLD)
    c[3].y += noiseFx3(worldPos, 10);
#endif
#if defined(NOISE_ABSTRACTION_BLENDING_UV)
    c[3].z += noiseFx2(uv, 11);
#elif defined(NOISE_ABSTRACTION_BLENDING_OBJECT)
    c[3].z += noiseFx3(objectPos, 11);
#elif defined(NOISE_ABSTRACTION_BLENDING_WORLD)
    c[3].z += noiseFx3(worldPos, 11);
#endif
#endif
}
