// Resampling copy: used when a pass that changes a target's size (or name) is switched off.
#include "common.glsl"
uniform sampler2D u_source;
layout(location = 0) out vec4 o_colour;
void main() { o_colour = finiteOr0(texture(u_source, v_uv)); }
