// Watercolor 4/8, bleeding composite with the bloom of wet-in-wet.
//   m = saturate(bleed.a) (the blurred bleeding control); n = 0.6 (2h - 1) + 0.4 noise (h = paper height,
//   noise = smooth screen noise, 12 px x render scale, -1..1): the paper and the water decide where the
//   flow stops, so the edge is irregular, not a perfect Gaussian;
//   t = m > 0 ? saturate(5 m + 0.8 B n) : 0 (B = bleedingBloom; 0 gives the reference's t = saturate(5 m));
//   rgb = lerp(c, bleed.rgb, t);
//   darker rim where the flow stops (pigment carried by the water piles up at its front):
//   rim = 4 t (1 - t) B; rgb = rgb^(1 + 0.8 rim) where rim > 0;
//   alpha = saturate(alpha + m) (colour bled over the paper counts as painted in later passes).
#include "../common/common.glsl"
#include "screen_noise.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_bleeding;
uniform sampler2D u_substrate;
uniform float u_bleedingBloom;

layout(location = 0) out vec4 o_stylization;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = texelFetch(u_stylization, p, 0);
    vec4 b = finiteOr0(texelFetch(u_bleeding, p, 0));
    float mask = clamp(b.a, 0.0, 1.0);
    float bloom = clamp(isnan(u_bleedingBloom) ? 0.0 : u_bleedingBloom, 0.0, 1.0);
    float t = 0.0;
    if (mask > 0.0) {
        float h = clamp(finiteOr0(texelFetch(u_substrate, p, 0)).b, 0.0, 1.0);
        float wavelength = 12.0 * max(u_renderScale, 0.25);
        float n = 0.6 * (2.0 * h - 1.0) + 0.4 * tremorNoise((vec2(p) + 0.5) / wavelength, 5u);
        t = clamp(5.0 * mask + 0.8 * bloom * n, 0.0, 1.0);
    }
    vec3 rgb = mix(c.rgb, b.rgb, t);
    float rim = 4.0 * t * (1.0 - t) * bloom;
    rgb = clamp(rgb, 0.0, 1.0);
    // Where nothing bleeds (t = 0) the pixel passes unchanged (pow(x, 1) is not exactly x), as it does when
    // the pass is skipped because nothing in the scene bleeds.
    if (rim > 0.0) rgb = pow(max(rgb, vec3(1e-6)), vec3(1.0 + 0.8 * rim));
    o_stylization = finiteOr0(vec4(rgb, clamp(c.a + mask, 0.0, 1.0)));
}
