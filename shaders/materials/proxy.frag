// Proxy material: writes only the control maps (the scene pass masks colour, diffuse, specular and
// velocity and blends additively): control = (painted + NoiseFX) x controlScale x feather x cookie,
// feather = saturate(N.V)^feathering, cookie = the cookie texture's alpha (USE_COOKIE, invertible).
#include "common_material.glsl"

uniform float u_feathering;
uniform float u_controlScale;
uniform int u_cookieInvert;
#ifdef USE_COOKIE
uniform sampler2D u_cookieMap;
uniform mat3 u_cookieUvTransform;
#endif

void main() {
    vec3 n = surfaceNormal();
    if (!gl_FrontFacing) n = -n;
    float ndv = saturate(dot(n, viewVector()));
    float feather = u_feathering > 0.0 ? pow(ndv, u_feathering) : 1.0;
    float cookie = 1.0;
#ifdef USE_COOKIE
    cookie = texture(u_cookieMap, (u_cookieUvTransform * vec3(v_texcoord, 1.0)).xy).a;
    if (u_cookieInvert != 0) cookie = 1.0 - cookie;
#endif
    float k = finite3(vec3(u_controlScale * feather * cookie)).x;
    vec3 c[4];
    controlValues(c);
    // Zero colour, diffuse, specular (alpha 0); those attachments are masked anyway.
    o_colour = vec4(0.0);
    o_diffuse = vec4(0.0);
    o_specular = vec4(0.0);
    o_velocity = vec4(0.0);
    // Alpha 0: the additive blend leaves the control maps' alpha untouched.
    o_pigment = vec4(safeControl(c[0] * k), 0.0);
    o_substrate = vec4(safeControl(c[1] * k), 0.0);
    o_edge = vec4(safeControl(c[2] * k), 0.0);
    o_abstraction = vec4(safeControl(c[3] * k), 0.0);
}
