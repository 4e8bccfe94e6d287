// Material vertex stage, shared by the painterly and proxy materials and the shadow-map pass. Control maps
// come from per-vertex attributes 4..7 (a constant 0 when a map was never painted); attribute 8 holds the
// tangent (xyz, w = handedness) when the primitive has tangents, else the constant 0 (derivative frame).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_color;
layout(location = 4) in vec3 a_pigment;
layout(location = 5) in vec3 a_substrate;
layout(location = 6) in vec3 a_edge;
layout(location = 7) in vec3 a_abstraction;
layout(location = 8) in vec4 a_tangent;

uniform mat4 u_model;
uniform mat3 u_normalMatrix;
uniform mat4 u_viewProj;
uniform mat4 u_prevModelViewProj;
uniform mat3 u_uvTransform;

out vec3 v_worldPos;
out vec3 v_objectPos;
out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_uv;       // texture coordinates with the albedo texture transform
out vec2 v_texcoord; // raw texture coordinates (NoiseFX UV space, other maps)
out vec4 v_color;
out vec3 v_ctrl[4];
out vec4 v_clip;
out vec4 v_prevClip;

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_worldPos = world.xyz;
    v_objectPos = a_position;
    v_normal = u_normalMatrix * a_normal;
    v_tangent = vec4(mat3(u_model) * a_tangent.xyz, a_tangent.w);
    v_uv = (u_uvTransform * vec3(a_uv, 1.0)).xy;
    v_texcoord = a_uv;
    v_color = a_color;
    v_ctrl[0] = a_pigment;
    v_ctrl[1] = a_substrate;
    v_ctrl[2] = a_edge;
    v_ctrl[3] = a_abstraction;
    v_clip = u_viewProj * world;
    v_prevClip = u_prevModelViewProj * vec4(a_position, 1.0);
    gl_Position = v_clip;
}
