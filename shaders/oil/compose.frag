// Oil 20/21, compose: the flow-smoothed paint over the painted coverage (colour alpha); the bare background
// keeps the canvas colour of the stylization, so no paint is smeared over it. Alpha stays the coverage.
#include "../common/common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_paint;

layout(location = 0) out vec4 o_stylization;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
    vec3 paint = clamp(finiteOr0(texelFetch(u_paint, p, 0)).rgb, 0.0, 1.0);
    o_stylization = vec4(mix(clamp(c.rgb, 0.0, 1.0), paint, clamp(c.a, 0.0, 1.0)), c.a);
}
