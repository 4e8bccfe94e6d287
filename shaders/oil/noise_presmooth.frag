// Oil 16/21, noise pre-smoothing: a Gaussian of sigma 0.5 px on the brush noise (the centre and its
// four neighbours; the diagonal weights, e^-4, are dropped), so the bristle grain does not alias when the
// flow smoothing samples it between texels.
#include "../common/common.glsl"

uniform sampler2D u_brushNoise;

layout(location = 0) out vec4 o_brushNoise;

void main() {
    ivec2 p = pixelCoord();
    const float w = 0.135335283; // exp(-1 / (2 * 0.5^2))
    float c = finiteOr0(texelFetch(u_brushNoise, p, 0)).r;
    float s = finiteOr0(fetchClamped(u_brushNoise, p + ivec2(1, 0))).r +
              finiteOr0(fetchClamped(u_brushNoise, p + ivec2(-1, 0))).r +
              finiteOr0(fetchClamped(u_brushNoise, p + ivec2(0, 1))).r +
              finiteOr0(fetchClamped(u_brushNoise, p + ivec2(0, -1))).r;
    o_brushNoise = vec4((c + w * s) / (1.0 + 4.0 * w), 1.0, 0.0, 1.0);
}
