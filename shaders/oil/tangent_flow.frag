// Oil 9/21 and 13/21, tangent flow from a (smoothed) structure tensor (E, F, G): the eigenvalues
// l1,2 = (E + G +- sqrt((E - G)^2 + 4 F^2)) / 2; the tangent is the minor eigenvector, the larger of
// (l1 - E, -F) and (-F, l1 - G) normalised ((0, 1) where the tensor is isotropic); the anisotropy
// (l1 - l2) / (l1 + l2) (0 where both are 0). RG tangent, B anisotropy, A 1.
#include "../common/common.glsl"

uniform sampler2D u_tensor;

layout(location = 0) out vec4 o_flow;

void main() {
    vec3 t = finiteOr0(texelFetch(u_tensor, pixelCoord(), 0)).rgb;
    float E = t.x, F = t.y, G = t.z;
    float root = sqrt(max((E - G) * (E - G) + 4.0 * F * F, 0.0));
    float l1 = 0.5 * (E + G + root), l2 = 0.5 * (E + G - root);
    vec2 a = vec2(l1 - E, -F), b = vec2(-F, l1 - G);
    vec2 v = dot(a, a) >= dot(b, b) ? a : b;
    float len = length(v);
    vec2 tangent = len > 1e-12 ? v / len : vec2(0.0, 1.0);
    float sum = l1 + l2;
    float anisotropy = sum > 1e-12 ? clamp((l1 - l2) / sum, 0.0, 1.0) : 0.0;
    o_flow = finiteOr0(vec4(tangent, anisotropy, 1.0));
}
