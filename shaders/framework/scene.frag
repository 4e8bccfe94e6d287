// Scene pass: fragment stage. Writes the multiple render targets of the framework. For now a simple lit
// material (Lambert diffuse, Blinn specular); the painterly material replaces it in its own shader.
in vec3 v_worldPos;
in vec3 v_normal;
in vec2 v_uv;
in vec4 v_color;
in vec3 v_ctrl[4];
in vec4 v_clip;
in vec4 v_prevClip;

layout(location = 0) out vec4 o_colour;
layout(location = 1) out vec4 o_diffuse;
layout(location = 2) out vec4 o_specular;
layout(location = 3) out vec4 o_pigment;
layout(location = 4) out vec4 o_substrate;
layout(location = 5) out vec4 o_edge;
layout(location = 6) out vec4 o_abstraction;
layout(location = 7) out vec4 o_velocity;

#define MAX_LIGHTS 4
uniform int u_lightCount;
uniform vec4 u_lightPosition[MAX_LIGHTS]; // w = 0: direction towards the light; w = 1: position
uniform vec3 u_lightColor[MAX_LIGHTS];
uniform vec3 u_ambient;
uniform vec3 u_cameraPosition;
uniform vec4 u_baseColor;
uniform int u_hasAlbedo;
uniform int u_hasVertexColor;
uniform sampler2D u_albedo;
uniform float u_alphaCutoff; // < 0: no alpha mask
uniform vec2 u_viewport;

vec3 safeControl(vec3 c) {
    bvec3 bad = bvec3(isnan(c.x) || isinf(c.x), isnan(c.y) || isinf(c.y), isnan(c.z) || isinf(c.z));
    c = vec3(bad.x ? 0.0 : c.x, bad.y ? 0.0 : c.y, bad.z ? 0.0 : c.z);
    return clamp(c, vec3(-1000.0), vec3(1000.0));
}

void main() {
    vec4 albedo = u_baseColor;
    if (u_hasAlbedo != 0) albedo *= texture(u_albedo, v_uv);
    if (u_hasVertexColor != 0) albedo *= v_color;
    if (u_alphaCutoff >= 0.0 && albedo.a < u_alphaCutoff) discard;

    vec3 n = v_normal;
    float len = length(n);
    n = len > 1e-12 ? n / len : vec3(0.0, 0.0, 1.0); // zero-length normals fall back to a fixed one
    vec3 v = u_cameraPosition - v_worldPos;
    float vl = length(v);
    v = vl > 1e-20 ? v / vl : vec3(0.0, 0.0, 1.0);
    if (!gl_FrontFacing) n = -n;

    vec3 diffuse = u_ambient;
    vec3 specular = vec3(0.0);
    for (int i = 0; i < u_lightCount && i < MAX_LIGHTS; ++i) {
        vec3 l = u_lightPosition[i].w == 0.0 ? u_lightPosition[i].xyz : u_lightPosition[i].xyz - v_worldPos;
        float ll = length(l);
        l = ll > 1e-20 ? l / ll : n;
        float ndl = max(dot(n, l), 0.0);
        diffuse += u_lightColor[i] * ndl;
        vec3 h = normalize(l + v);
        specular += u_lightColor[i] * pow(max(dot(n, h), 0.0), 48.0) * 0.25 * step(0.0, dot(n, l));
    }
    o_colour = vec4(albedo.rgb, 1.0);
    o_diffuse = vec4(diffuse, 1.0);
    o_specular = vec4(specular, 1.0); // alpha: painterly mask
    // Control values are kept finite and inside half-float range (far beyond anything meaningful).
    o_pigment = vec4(safeControl(v_ctrl[0]), 1.0);
    o_substrate = vec4(safeControl(v_ctrl[1]), 1.0);
    o_edge = vec4(safeControl(v_ctrl[2]), 1.0);
    o_abstraction = vec4(safeControl(v_ctrl[3]), 1.0);
    vec2 cur = v_clip.xy / max(abs(v_clip.w), 1e-20) * sign(v_clip.w);
    vec2 prev = v_prevClip.xy / max(abs(v_prevClip.w), 1e-20) * sign(v_prevClip.w);
    vec2 vel = (cur - prev) * 0.5 * u_viewport;
    o_velocity = vec4(clamp(vel, vec2(-65000.0), vec2(65000.0)), 0.0, 1.0);
}
