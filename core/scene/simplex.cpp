#include "scene/simplex.h"

#include <cmath>

namespace easel {
namespace {

constexpr float kF2 = 0.366025403784f; // (sqrt(3) - 1) / 2
constexpr float kG2 = 0.211324865405f; // (3 - sqrt(3)) / 6
constexpr float kF3 = 1.0f / 3.0f;
constexpr float kG3 = 1.0f / 6.0f;

glm::vec2 grad2(uint32_t h) {
    switch (h & 7u) {
    case 0:
        return {1.0f, 1.0f};
    case 1:
        return {-1.0f, 1.0f};
    case 2:
        return {1.0f, -1.0f};
    case 3:
        return {-1.0f, -1.0f};
    case 4:
        return {1.0f, 0.0f};
    case 5:
        return {-1.0f, 0.0f};
    case 6:
        return {0.0f, 1.0f};
    default:
        return {0.0f, -1.0f};
    }
}

glm::vec3 grad3(uint32_t h) {
    switch (h % 12u) {
    case 0:
        return {1, 1, 0};
    case 1:
        return {-1, 1, 0};
    case 2:
        return {1, -1, 0};
    case 3:
        return {-1, -1, 0};
    case 4:
        return {1, 0, 1};
    case 5:
        return {-1, 0, 1};
    case 6:
        return {1, 0, -1};
    case 7:
        return {-1, 0, -1};
    case 8:
        return {0, 1, 1};
    case 9:
        return {0, -1, 1};
    case 10:
        return {0, 1, -1};
    default:
        return {0, -1, -1};
    }
}

float corner2(glm::vec2 x, uint32_t h) {
    float t = 0.5f - glm::dot(x, x);
    if (t <= 0.0f) return 0.0f;
    t *= t;
    return t * t * glm::dot(grad2(h), x);
}

float corner3(glm::vec3 x, uint32_t h) {
    float t = 0.6f - glm::dot(x, x);
    if (t <= 0.0f) return 0.0f;
    t *= t;
    return t * t * glm::dot(grad3(h), x);
}

} // namespace

uint32_t simplexHash(int x, int y, int z) {
    uint32_t h = static_cast<uint32_t>(x) * 0x8da6b343u ^ static_cast<uint32_t>(y) * 0xd8163841u ^
                 static_cast<uint32_t>(z) * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

float simplex2(glm::vec2 p) {
    float s = (p.x + p.y) * kF2;
    glm::vec2 i = glm::floor(p + s);
    float t = (i.x + i.y) * kG2;
    glm::vec2 x0 = p - (i - t);
    glm::ivec2 i1 = x0.x > x0.y ? glm::ivec2(1, 0) : glm::ivec2(0, 1);
    glm::vec2 x1 = x0 - glm::vec2(i1) + kG2;
    glm::vec2 x2 = x0 - 1.0f + 2.0f * kG2;
    glm::ivec2 ii(i);
    float n = corner2(x0, simplexHash(ii.x, ii.y, 0)) +
              corner2(x1, simplexHash(ii.x + i1.x, ii.y + i1.y, 0)) +
              corner2(x2, simplexHash(ii.x + 1, ii.y + 1, 0));
    return 70.0f * n;
}

float simplex3(glm::vec3 p) {
    float s = (p.x + p.y + p.z) * kF3;
    glm::vec3 i = glm::floor(p + s);
    float t = (i.x + i.y + i.z) * kG3;
    glm::vec3 x0 = p - (i - t);
    glm::ivec3 i1, i2;
    if (x0.x >= x0.y) {
        if (x0.y >= x0.z) {
            i1 = {1, 0, 0};
            i2 = {1, 1, 0};
        } else if (x0.x >= x0.z) {
            i1 = {1, 0, 0};
            i2 = {1, 0, 1};
        } else {
            i1 = {0, 0, 1};
            i2 = {1, 0, 1};
        }
    } else {
        if (x0.y < x0.z) {
            i1 = {0, 0, 1};
            i2 = {0, 1, 1};
        } else if (x0.x < x0.z) {
            i1 = {0, 1, 0};
            i2 = {0, 1, 1};
        } else {
            i1 = {0, 1, 0};
            i2 = {1, 1, 0};
        }
    }
    glm::vec3 x1 = x0 - glm::vec3(i1) + kG3;
    glm::vec3 x2 = x0 - glm::vec3(i2) + 2.0f * kG3;
    glm::vec3 x3 = x0 - 1.0f + 3.0f * kG3;
    glm::ivec3 ii(i);
    float n = corner3(x0, simplexHash(ii.x, ii.y, ii.z)) +
              corner3(x1, simplexHash(ii.x + i1.x, ii.y + i1.y, ii.z + i1.z)) +
              corner3(x2, simplexHash(ii.x + i2.x, ii.y + i2.y, ii.z + i2.z)) +
              corner3(x3, simplexHash(ii.x + 1, ii.y + 1, ii.z + 1));
    return 32.0f * n;
}

float noiseFxValue(const NoiseFx& n, glm::vec2 uv, glm::vec3 objectPosition, glm::vec3 worldPosition) {
    if (!n.enabled) return 0.0f;
    float s;
    switch (n.space) {
    case NoiseSpace::UV:
        s = simplex2(uv * n.scale);
        break;
    case NoiseSpace::Object:
        s = simplex3(objectPosition * 0.25f * n.scale);
        break;
    default:
        s = simplex3(worldPosition * 0.25f * n.scale);
        break;
    }
    return s * n.intensity + n.shift;
}

} // namespace easel
