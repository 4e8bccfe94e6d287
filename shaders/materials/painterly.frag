// The painterly material (reference section 5): reflectance models, cangiante, dilution, shade colour and
// wrap, diffuse factor, painterly highlight, Blinn / Ward specular, transparency, textures, flip back faces,
// up to MAX_LIGHTS scene lights with shadow maps (USE_SHADOWS). Control maps = painted (M) + NoiseFX (N).
// Switches are defines (materialDefines); everything else is a uniform, clamped to its declared range on
// the CPU side.
#include "common_material.glsl"

#ifndef MAX_LIGHTS
#define MAX_LIGHTS 4
#endif

uniform int u_lightCount;
uniform vec4 u_lightPosition[MAX_LIGHTS]; // w = 0: unit direction toward the light; w = 1: position
uniform vec3 u_lightColor[MAX_LIGHTS];    // colour x intensity
uniform vec4 u_lightSpot[MAX_LIGHTS];     // xyz: spot axis (unit, from the light), w: cos(outer cone)
uniform vec4 u_lightParams[MAX_LIGHTS];   // x: range (0 = infinite), y: cos(inner cone), z: spot (1/0),
                                          // w: shadow map index (-1 = none)

uniform vec4 u_baseColor;
uniform int u_hasVertexColor;
uniform vec3 u_colorTint;
uniform float u_diffuseFactor;
uniform vec3 u_shadeColor;
uniform int u_shadeOverride;
uniform float u_shadeWrap;
uniform float u_cangiante;
uniform float u_cangianteArea;
uniform vec3 u_diluteColor;
uniform float u_dilutePaint;
uniform float u_diluteArea;
uniform float u_highlightRollOff;
uniform float u_highlightTransparency;
uniform vec3 u_specularColor;
uniform float u_specularRollOff;
uniform vec2 u_specularRollOffUV;
uniform float u_specularDiffusion;
uniform float u_specularTransparency;
uniform float u_transparency;
uniform float u_bumpDepth;
uniform vec2 u_invertUV; // -1 where inverted, else 1
uniform float u_alphaCutoff;
uniform vec3 u_emissive; // glTF emissiveFactor x KHR_materials_emissive_strength

#ifdef USE_ALBEDO_TEXTURE
uniform sampler2D u_albedoMap;
#endif
#ifdef USE_NORMAL_MAP
uniform sampler2D u_normalMap;
uniform mat3 u_normalUvTransform;
#endif
#ifdef USE_SPECULAR_MAP
uniform sampler2D u_specularMap;
uniform mat3 u_specularUvTransform;
#endif
#ifdef USE_EMISSIVE_TEXTURE
uniform sampler2D u_emissiveMap;
uniform mat3 u_emissiveUvTransform;
#endif
#ifdef USE_SHADOWS
uniform sampler2DShadow u_shadowMap[MAX_LIGHTS];
uniform mat4 u_shadowMatrix[MAX_LIGHTS];
uniform float u_shadowBias[MAX_LIGHTS];

float shadowFactor(int index) {
    vec4 p = u_shadowMatrix[index] * vec4(v_worldPos, 1.0);
    if (p.w <= 1e-20) return 1.0;
    vec3 q = p.xyz / p.w * 0.5 + 0.5;
    if (any(lessThan(q, vec3(0.0))) || any(greaterThan(q, vec3(1.0)))) return 1.0;
    // 3x3 percentage-closer filtering on top of the hardware's 2x2 comparison filter.
    vec2 texel = 1.0 / vec2(textureSize(u_shadowMap[index], 0));
    float lit = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
            lit += texture(u_shadowMap[index], vec3(q.xy + vec2(x, y) * texel, q.z - u_shadowBias[index]));
    return lit / 9.0;
}
#endif

float reflectance(float ndl) {
#if defined(REFLECTANCE_HALF_LAMBERT)
    float h = 0.5 * ndl + 0.5;
    return h * h;
#elif defined(REFLECTANCE_EXTENDED_LAMBERT)
    return (ndl + 1.0) * 0.5;
#elif defined(REFLECTANCE_ANGULAR_LAMBERT)
    return 1.0 - acos(clamp(ndl, -1.0, 1.0)) / kPi;
#else
    return max(ndl, 0.0);
#endif
}

// Specular diffusion: 0 gives a crisp painterly highlight (a threshold at half the lobe), 1 the raw lobe.
float diffuseSpecular(float lobe) {
    float d = u_specularDiffusion;
    return linstep(0.5 - 0.5 * d, 0.5 + 0.5 * d + 1e-3, lobe);
}

void main() {
    vec4 albedo = u_baseColor;
#ifdef USE_ALBEDO_TEXTURE
    albedo *= texture(u_albedoMap, v_uv);
#endif
    if (u_hasVertexColor != 0) albedo *= v_color;
    albedo = finite4(albedo);
#ifdef USE_ALPHA_MASK
    if (albedo.a < u_alphaCutoff) discard;
#endif
    albedo.rgb *= u_colorTint;

    vec3 ng = surfaceNormal();
    vec3 v = viewVector();
#ifdef FLIP_BACK_FACES
    if (!gl_FrontFacing) ng = -ng;
#endif
    vec3 n = ng;

    // Tangent frame: the primitive's tangents, else one from screen-space derivatives, else any.
    vec3 t = v_tangent.xyz - ng * dot(ng, v_tangent.xyz);
    float handed = v_tangent.w < 0.0 ? -1.0 : 1.0;
    if (!(length(t) > 1e-6)) {
        vec3 dp1 = dFdx(v_worldPos), dp2 = dFdy(v_worldPos);
        vec2 duv1 = dFdx(v_texcoord), duv2 = dFdy(v_texcoord);
        vec3 dp2perp = cross(dp2, ng), dp1perp = cross(ng, dp1);
        t = dp2perp * duv1.x + dp1perp * duv2.x;
        t -= ng * dot(ng, t);
        vec3 b = dp2perp * duv1.y + dp1perp * duv2.y;
        handed = dot(cross(ng, t), b) < 0.0 ? -1.0 : 1.0;
    }
    if (!(length(t) > 1e-6) || badFloat(length(t))) {
        t = abs(ng.y) < 0.99 ? cross(vec3(0.0, 1.0, 0.0), ng) : cross(vec3(1.0, 0.0, 0.0), ng);
        handed = 1.0;
    }
    t = normalize(t);
    vec3 b = cross(ng, t) * handed;
#ifdef USE_NORMAL_MAP
    vec3 nm = texture(u_normalMap, (u_normalUvTransform * vec3(v_texcoord, 1.0)).xy).xyz * 2.0 - 1.0;
    nm.xy *= u_bumpDepth * u_invertUV;
    vec3 bumped = t * nm.x + b * nm.y + ng * max(nm.z, 0.0);
    float bl = length(bumped);
    if (bl > 1e-6 && !badFloat(bl)) n = bumped / bl;
    t = normalize(t - n * dot(n, t) + 1e-12 * b);
    b = cross(n, t) * handed;
#endif
    float ndv = dot(n, v);

    vec3 L = vec3(0.0);    // summed lit diffuse
    float iota = 0.0;      // summed shade: saturate(-N.L) x luma(light)
    vec3 specular = vec3(0.0);
    for (int i = 0; i < u_lightCount && i < MAX_LIGHTS; ++i) {
        vec3 l;
        float att = 1.0;
        if (u_lightPosition[i].w == 0.0) {
            l = u_lightPosition[i].xyz;
        } else {
            vec3 d = u_lightPosition[i].xyz - v_worldPos;
            float dist = length(d);
            l = dist > 1e-20 ? d / dist : n;
            float range = u_lightParams[i].x;
            if (range > 0.0) {
                float r = dist / range;
                att = saturate(1.0 - r * r * r * r);
                att *= att;
            }
            if (u_lightParams[i].z > 0.0) // spot cone
                att *= smoothstep(u_lightSpot[i].w, max(u_lightParams[i].y, u_lightSpot[i].w + 1e-4),
                                  dot(-l, u_lightSpot[i].xyz));
        }
        float shadow = 1.0;
#ifdef USE_SHADOWS
        int si = int(u_lightParams[i].w);
        if (si >= 0) shadow = shadowFactor(si);
#endif
        float ndl = clamp(dot(n, l), -1.0, 1.0);
        vec3 light = u_lightColor[i] * att;
        L += light * reflectance(ndl) * shadow;
        // Shade: where the surface faces away from the light, and where the light is shadowed.
        iota += (saturate(-ndl) + (1.0 - shadow) * saturate(ndl)) * dot(light, kLuma);
#if defined(SPECULAR_BLINN) || defined(SPECULAR_WARD)
        if (ndl > 0.0 && ndv > 0.0) {
            vec3 h = l + v;
            float hl = length(h);
            h = hl > 1e-6 ? h / hl : n;
            float ndh = saturate(dot(n, h));
#ifdef SPECULAR_BLINN
            float r = u_specularRollOff;
            float lobe = pow(ndh, 2.0 / (r * r) - 2.0 + 1e-4);
#else
            vec2 a = u_specularRollOffUV;
            float ht = dot(h, t) / a.x, hb = dot(h, b) / a.y;
            float lobe = exp(-2.0 * (ht * ht + hb * hb) / (1.0 + ndh));
#endif
            specular += light * shadow * diffuseSpecular(lobe) * saturate(ndl * 4.0);
        }
#endif
    }
    L = finite3(L);
    iota = badFloat(iota) ? 0.0 : iota;
    specular *= u_specularColor * (1.0 - u_specularTransparency);
#ifdef USE_SPECULAR_MAP
    specular *= texture(u_specularMap, (u_specularUvTransform * vec3(v_texcoord, 1.0)).xy).rgb;
#endif

    // The painterly colour chain.
    float g = dot(L, kLuma);
    float cangianteMask = u_cangianteArea > 0.0 ? linstep(1.0 - u_cangianteArea, 1.0, g) : 0.0;
    float diluteMask = u_diluteArea > 0.0 ? linstep(1.0 - u_diluteArea, 1.0, g) : 0.0;
    vec3 c1 = albedo.rgb + u_cangiante * cangianteMask;
    vec3 c2 = mix(c1, u_diluteColor, u_dilutePaint * diluteMask);
    vec3 D = mix(vec3(1.0), L, u_diffuseFactor);
    float w = u_shadeWrap * linstep(1.0 - u_shadeWrap, 1.0, iota);
    vec3 colour, diffuse;
    if (u_shadeOverride != 0) {
        colour = mix(c2, u_shadeColor, vec3(1.0) - D);
        diffuse = vec3(1.0);
    } else {
        colour = mix(c2, u_shadeColor * w, w);
        diffuse = clamp(D + pow(w, 2.2), 0.0, 1.0);
    }
    // Painterly highlight: diluted paint in the brightest light.
    if (u_highlightRollOff > 0.0) {
        float e = 1.0 - u_highlightRollOff;
        specular += u_diluteColor * pow(max(g, e) - e, 0.1) * (1.0 - u_highlightTransparency);
    }

    // Emission: light of the surface's own, after the lights and their shadows. It joins the additive
    // specular term, which the load pass adds after the diffuse (shade) multiply: never shadowed.
    vec3 emissive = u_emissive;
#ifdef USE_EMISSIVE_TEXTURE
    emissive *= texture(u_emissiveMap, (u_emissiveUvTransform * vec3(v_texcoord, 1.0)).xy).rgb;
#endif
    specular += finite3(emissive);

    float alpha = 1.0;
#ifdef USE_TRANSPARENCY
    alpha = saturate(albedo.a * (1.0 - u_transparency));
#endif
    o_colour = finite4(vec4(colour, alpha));
    o_diffuse = finite4(vec4(diffuse, alpha));
    o_specular = finite4(vec4(clamp(specular, 0.0, 1000.0), alpha));
    vec3 c[4];
    controlValues(c);
    applySceneControls(c);
    o_pigment = vec4(safeControl(c[0]), 1.0);
    o_substrate = vec4(safeControl(c[1]), 1.0);
    o_edge = vec4(safeControl(c[2]), 1.0);
    o_abstraction = vec4(safeControl(c[3]), 1.0);
    o_velocity = velocity();
}
