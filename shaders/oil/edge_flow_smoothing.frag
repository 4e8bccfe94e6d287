// Oil 10/21, flow-aligned smoothing of the Sobel edges: a Gaussian of sigma 1 px (x render scale) along the
// tangent flow through the pixel (3 bilinear taps on the straight line at 0 and +-1.5 sigma, weights of a
// sigma-1 Gaussian there). Edges that
// follow the image structure stay; speckle across it fades. Used to mask the substrate distortion.
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_edges;
uniform sampler2D u_flow;

layout(location = 0) out vec4 o_flowEdges;

void main() {
    ivec2 p = pixelCoord();
    vec2 t = finiteOr0(texelFetch(u_flow, p, 0)).xy;
    float sigma = sane(u_renderScale, 0.25, 2.0);
    vec2 x = vec2(p) + 0.5;
    float sum = sane(texelFetch(u_edges, p, 0).r, 0.0, 1e3);
    float wsum = 1.0;
    {
        float w = gaussian(1.5, 1.0);
        vec2 o = t * sigma * 1.5;
        sum += w * (sane(textureLod(u_edges, (x + o) / u_targetSize, 0.0).r, 0.0, 1e3) +
                    sane(textureLod(u_edges, (x - o) / u_targetSize, 0.0).r, 0.0, 1e3));
        wsum += 2.0 * w;
    }
    o_flowEdges = vec4(sum / wsum, 0.0, 0.0, 1.0);
}
