// Scene pass: vertex stage. Control maps come from per-vertex attributes 4..7 (a constant 0 when a mesh has
// no painted values for a map: no buffer is allocated for it).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_color;
layout(location = 4) in vec3 a_pigment;
layout(location = 5) in vec3 a_substrate;
layout(location = 6) in vec3 a_edge;
layout(location = 7) in vec3 a_abstraction;

uniform mat4 u_model;
uniform mat3 u_normalMatrix;
uniform mat4 u_viewProj;
uniform mat4 u_prevModelViewProj;
uniform mat3 u_uvTransform;

out vec3 v_worldPos;
out vec3 v_normal;
out vec2 v_uv;
out vec4 v_color;
out vec3 v_ctrl[4];
out vec4 v_clip;
out vec4 v_prevClip;

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_worldPos = world.xyz;
    v_normal = u_normalMatrix * a_normal;
    v_uv = (u_uvTransform * vec3(a_uv, 1.0)).xy;
    v_color = a_color;
    v_ctrl[0] = a_pigment;
    v_ctrl[1] = a_substrate;
    v_ctrl[2] = a_edge;
    v_ctrl[3] = a_abstraction;
    v_clip = u_viewProj * world;
    v_prevClip = u_prevModelViewProj * vec4(a_position, 1.0);
    gl_Position = v_clip;
}
