// Shared by the material fragment stages: inputs from materials/material.vert, the framework's outputs,
// camera uniforms and helpers.
#include "noise.glsl"

in vec3 v_worldPos;
in vec3 v_objectPos;
in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_uv;
in vec2 v_texcoord;
in vec4 v_color;
in vec3 v_ctrl[4];
in vec4 v_clip;
in vec4 v_prevClip;

layout(location = 0) out vec4 o_colour;
layout(location = 1) out vec4 o_diffuse;
layout(location = 2) out vec4 o_specular; // alpha: painterly mask
layout(location = 3) out vec4 o_pigment;
layout(location = 4) out vec4 o_substrate;
layout(location = 5) out vec4 o_edge;
layout(location = 6) out vec4 o_abstraction;
layout(location = 7) out vec4 o_velocity;

uniform vec3 u_cameraPosition;
uniform vec3 u_cameraForward;
uniform int u_orthographic;
uniform vec2 u_viewport;

const float kPi = 3.14159265358979;
const vec3 kLuma = vec3(0.241, 0.691, 0.068);

float saturate(float x) { return clamp(x, 0.0, 1.0); }
float linstep(float a, float b, float x) { return saturate((x - a) / max(b - a, 1e-6)); }

bool badFloat(float x) { return isnan(x) || isinf(x); }
vec3 finite3(vec3 c) { return vec3(badFloat(c.x) ? 0.0 : c.x, badFloat(c.y) ? 0.0 : c.y, badFloat(c.z) ? 0.0 : c.z); }
vec4 finite4(vec4 c) { return vec4(finite3(c.xyz), badFloat(c.w) ? 0.0 : c.w); }
// Control values are kept finite and inside half-float range (far beyond anything meaningful).
vec3 safeControl(vec3 c) { return clamp(finite3(c), vec3(-1000.0), vec3(1000.0)); }

// The geometric normal: interpolated, or a fixed one where it has zero length (degenerate data).
vec3 surfaceNormal() {
    vec3 n = v_normal;
    float len = length(n);
    return len > 1e-12 && !badFloat(len) ? n / len : vec3(0.0, 0.0, 1.0);
}

// Unit vector from the surface toward the viewer.
vec3 viewVector() {
    if (u_orthographic != 0) return -u_cameraForward;
    vec3 v = u_cameraPosition - v_worldPos;
    float vl = length(v);
    return vl > 1e-20 && !badFloat(vl) ? v / vl : -u_cameraForward;
}

// Painted values (M) plus NoiseFX (N).
void controlValues(out vec3 c[4]) {
    c[0] = v_ctrl[0];
    c[1] = v_ctrl[1];
    c[2] = v_ctrl[2];
    c[3] = v_ctrl[3];
    applyNoiseFx(c, v_texcoord, v_objectPos, v_worldPos);
}

// Scene-wide controls (the style preset's "controls" section), painterly objects only: an offset per
// channel and a NoiseFX per channel, on or off by uniform (u_sceneNoise[i].w: 0 off, 1 UV, 2 object,
// 3 world; 3D positions sized to the scene), added to N + M (+ P, which proxies blend on top).
uniform float u_sceneOffset[12];
uniform vec4 u_sceneNoise[12];   // scale, intensity, shift, space
uniform float u_sceneNoiseScale; // 3 / the scene's bounding radius: 3D noise sized to the scene

void applySceneControls(inout vec3 c[4]) {
    for (int i = 0; i < 12; ++i) {
        float v = u_sceneOffset[i];
        vec4 n = u_sceneNoise[i];
        if (n.w > 0.5) {
            float s = n.w < 1.5 ? simplex2(v_texcoord * n.x)
                                : simplex3((n.w < 2.5 ? v_objectPos : v_worldPos) * u_sceneNoiseScale * 0.25 * n.x);
            v += s * n.y + n.z;
        }
        c[i / 3][i % 3] += v;
    }
}

vec4 velocity() {
    vec2 cur = v_clip.xy / max(abs(v_clip.w), 1e-20) * sign(v_clip.w);
    vec2 prev = v_prevClip.xy / max(abs(v_prevClip.w), 1e-20) * sign(v_prevClip.w);
    vec2 vel = finite3(vec3((cur - prev) * 0.5 * u_viewport, 0.0)).xy;
    return vec4(clamp(vel, vec2(-65000.0), vec2(65000.0)), 0.0, 1.0);
}
