// Watercolor 8/8, substrate distortion: the paper's slope pushes the paint around. n = substrate.rg * 2 - 1;
// amount = lerp(0, distortion, 5 saturate(ctrl + 0.2)) (ctrl = substrate.R: 0 gives the global amount,
// -0.2 and below none, 0.8 and above five times); offset = n x amount pixels (distortion x render scale);
// cancelled where the destination is in front of the source by > 0.01 linear depth (no far paint over a near
// edge); mirror addressing, point filtering.
#include "../common/common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_substrate;
uniform sampler2D u_substrateCtrl;
uniform sampler2D u_linearDepth;
uniform float u_substrateDistortion; // pixels, x render scale

layout(location = 0) out vec4 o_stylization;

int mirrorCoord(int x, int n) {
    int period = 2 * n;
    int m = x % period;
    if (m < 0) m += period;
    return m < n ? m : period - 1 - m;
}

void main() {
    ivec2 p = pixelCoord();
    ivec2 size = textureSize(u_stylization, 0);
    vec2 n = clamp(finiteOr0(texelFetch(u_substrate, p, 0)).rg, 0.0, 1.0) * 2.0 - 1.0;
    float ctrl = clamp(finiteOr0(texelFetch(u_substrateCtrl, p, 0)).r, -10.0, 10.0);
    float distortion = clamp(isnan(u_substrateDistortion) ? 0.0 : u_substrateDistortion, 0.0, 1e4);
    float amount = distortion * 5.0 * clamp(ctrl + 0.2, 0.0, 1.0);
    ivec2 q = p + ivec2(floor(n * amount + 0.5));
    q = ivec2(mirrorCoord(q.x, size.x), mirrorCoord(q.y, size.y));
    float dDst = finiteOr0(texelFetch(u_linearDepth, p, 0)).r;
    float dSrc = finiteOr0(texelFetch(u_linearDepth, q, 0)).r;
    if (dSrc - dDst > 0.01) q = p;
    o_stylization = finiteOr0(texelFetch(u_stylization, q, 0));
}
