// Oil 12/12, substrate distortion masked by edges: the canvas weave pushes the paint along stroke and object
// edges, where a loaded brush catches on it; flat interiors stay. n = substrate.rg x 2 - 1; amount =
// substrateDistortion (x render scale) x 5 saturate(ctrl + 0.2) (ctrl = substrate.R: 0 the global amount,
// -0.2 and below none) x saturate(3 x flow-smoothed edge); offset = n x amount px, bilinear fetch, clamp
// addressing; cancelled where the fetched pixel is nearer than this one by more than 0.01 linear depth.
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_stylization;
uniform sampler2D u_substrate;
uniform sampler2D u_substrateCtrl;
uniform sampler2D u_flowEdges;
uniform sampler2D u_linearDepth;
uniform float u_substrateDistortion; // px, x render scale

layout(location = 0) out vec4 o_stylization;

void main() {
    ivec2 p = pixelCoord();
    vec4 c = finiteOr0(texelFetch(u_stylization, p, 0));
#if defined(LIVE_SUBSTRATE_DISTORTION)
    float ctrl = controlAt(u_substrateCtrl, p).r;
#else
    const float ctrl = 0.0; // nothing in the scene drives substrate.distortion
#endif
    float edge = sane(texelFetch(u_flowEdges, p, 0).r, 0.0, 1e3);
    float amount = sane(u_substrateDistortion, 0.0, 1e4) * 5.0 * clamp(ctrl + 0.2, 0.0, 1.0) *
                   clamp(3.0 * edge, 0.0, 1.0);
    amount = min(amount, 200.0);
    if (amount > 0.01) {
        vec2 n = clamp(finiteOr0(texelFetch(u_substrate, p, 0)).rg, 0.0, 1.0) * 2.0 - 1.0;
        vec2 uv = (vec2(p) + 0.5 + n * amount) / u_targetSize;
        float dHere = finiteOr0(texelFetch(u_linearDepth, p, 0)).r;
        float dThere = finiteOr0(textureLod(u_linearDepth, uv, 0.0)).r;
        if (dThere >= dHere - 0.01) c = finiteOr0(textureLod(u_stylization, uv, 0.0));
    }
    o_stylization = c;
}
