#pragma once
// Simplex noise in 2D and 3D (about -1..1) and the NoiseFX value of a control channel. GL-free: the same
// algorithm, step for step, as shaders/materials/noise.glsl, so CPU evaluations match the shader.
#include "scene/material.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace easel {

// Integer lattice hash shared with the shader (wrapping 32-bit arithmetic).
uint32_t simplexHash(int x, int y, int z);
float simplex2(glm::vec2 p);
float simplex3(glm::vec3 p);

// One NoiseFX channel: simplex(P * scale) * intensity + shift, with P = uv (UV space) or position * 0.25
// (object or world space). Returns 0 when the channel is disabled.
float noiseFxValue(const NoiseFx& n, glm::vec2 uv, glm::vec3 objectPosition, glm::vec3 worldPosition);

} // namespace easel
