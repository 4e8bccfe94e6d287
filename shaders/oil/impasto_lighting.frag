// Impasto and impasto lighting (oil; replaces the framework's substrate lighting). The relief: height = the
// flow-smoothed brush noise (paint.A); its slope by central differences over one internal texel, scaled by
// the bump scale impasto / 10 x render scale (so the relief keeps its look at any render scale) and by the
// paint's thickness min(mask, 2): no paint, no relief (within +-64). At render scale 1 the texels under the
// pixel are read; otherwise the height and mask are sampled bilinearly at the pixel's position (the slope of
// the interpolated height, as a bilinearly sampled slope field would give). Over paint, Phong on the relief: N = normalize(-slope, 1), L = normalize(sin th, cos th, tilt / 89) (the paper light's direction
// and tilt); diffuse k = N.L, relative to flat paint (0.5 = flat), overlaid on the colour; specular
// 0.6 (N.L)^16 added (linear dodge). Elsewhere (bare canvas) the substrate shading of the framework:
// s = 1 - (1 - N'.L')^2 x shading on the canvas relief. Thin paint (mask < 1) blends the two.
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_output;
uniform sampler2D u_substrate; // internal size: sampled by uv
uniform sampler2D u_paint;     // internal size: A = brush-noise height
uniform sampler2D u_paintMask; // internal size

uniform float u_impasto;

uniform float u_substrateLightDir;  // degrees
uniform float u_substrateLightTilt; // degrees, 0..89
uniform float u_substrateShading;

layout(location = 0) out vec4 o_output;

float heightAt(vec2 uv) { return clamp(finiteOr0(textureLod(u_paint, uv, 0.0)).a, -4.0, 5.0); }
float heightAt(ivec2 q) { return clamp(finiteOr0(fetchClamped(u_paint, q)).a, -4.0, 5.0); }

// (slope x, slope y, saturate(mask)) of the paint under this pixel.
vec3 relief() {
    float mask;
    vec2 g;
#if !defined(RESAMPLE)
    // The internal targets are at the output size (render scale 1): texel for texel.
    ivec2 p = pixelCoord();
    mask = sane(texelFetch(u_paintMask, p, 0).r, 0.0, 4.0);
    g = 0.5 * vec2(heightAt(p + ivec2(1, 0)) - heightAt(p - ivec2(1, 0)),
                   heightAt(p + ivec2(0, 1)) - heightAt(p - ivec2(0, 1)));
#else
    vec2 d = 1.0 / vec2(textureSize(u_paint, 0));
    mask = sane(textureLod(u_paintMask, v_uv, 0.0).r, 0.0, 4.0);
    g = 0.5 * vec2(heightAt(v_uv + vec2(d.x, 0.0)) - heightAt(v_uv - vec2(d.x, 0.0)),
                   heightAt(v_uv + vec2(0.0, d.y)) - heightAt(v_uv - vec2(0.0, d.y)));
#endif
    float bump = sane(u_impasto, 0.0, 1e4) / 10.0 * sane(u_renderScale, 0.25, 2.0) * min(mask, 2.0);
    vec2 slope = bump > 0.0 ? clamp(bump * g, vec2(-64.0), vec2(64.0)) : vec2(0.0);
    return finiteOr0(vec4(slope, clamp(mask, 0.0, 1.0), 0.0)).xyz;
}

void main() {
    vec3 c = clamp(finiteOr0(texelFetch(u_output, pixelCoord(), 0)).rgb, 0.0, 1.0);
    float th = radians(sane(u_substrateLightDir, 0.0, 360.0));
    float tilt = sane(u_substrateLightTilt, 0.0, 89.0) / 89.0;

    // The canvas: the framework's substrate shading.
#if !defined(RESAMPLE)
    vec2 slope = texelFetch(u_substrate, pixelCoord(), 0).rg; // the texel a bilinear fetch would return
#else
    vec2 slope = textureLod(u_substrate, v_uv, 0.0).rg;
#endif
    vec3 Lc = vec3(sin(th), cos(th), tilt);
    vec3 Nc = vec3(-(slope - 0.5), 1.0);
    float shading = sane(u_substrateShading, 0.0, 1e4);
    float s = clamp(1.0 - pow(1.0 - clamp(dot(Nc, Lc), -1.0, 1.0), 2.0) * shading, 0.0, 1.0);
    vec3 canvas = c * s;

    vec3 imp = relief();
    float paint = imp.z;
    vec3 rgb = canvas;
    if (paint > 0.0) {
        vec3 L = normalize(vec3(sin(th), cos(th), max(tilt, 0.02)));
        vec3 N = normalize(vec3(-imp.xy, 1.0));
        float ndl = max(dot(N, L), 0.0);
        float diffuse = clamp(0.5 * ndl / L.z, 0.0, 1.0);
        vec3 lit = overlayBlend(c, vec3(diffuse)) + vec3(0.6 * pow(ndl, 16.0));
        rgb = mix(canvas, clamp(lit, 0.0, 1.0), paint);
    }
    o_output = finiteOr0(vec4(clamp(rgb, 0.0, 1.0), 1.0));
}
