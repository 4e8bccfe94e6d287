// Editor-only selection outline: an orange line just outside the selected objects' silhouettes (from the
// mask that selection_mask.frag drew), as Maya and Blender show selection. Never part of a render.
#include "../common/common.glsl"

uniform sampler2D u_mask;
uniform vec2 u_texel; // 1 / viewport size
layout(location = 0) out vec4 o_colour;

void main() {
    float inside = texture(u_mask, v_uv).r;
    float near = 0.0;
    for (int y = -2; y <= 2; ++y)
        for (int x = -2; x <= 2; ++x) near = max(near, texture(u_mask, v_uv + vec2(x, y) * u_texel).r);
    float edge = near * (1.0 - inside);
    if (edge <= 0.0) discard;
    o_colour = vec4(1.0, 0.55, 0.1, 0.95);
}
