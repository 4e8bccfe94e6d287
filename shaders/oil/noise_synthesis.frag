// Oil 15/21, brush-noise synthesis at the advected noise coordinates: value noise of cell size brushScale x
// stroke width (paintStrokeWidth x render scale x max(1 + abstraction.R, 0.1), at least 0.5 px), a second
// octave at half the size (weight 0.35), and a bristle grain: brushMicro grooves per stroke cell (cell /
// brushMicro, at least 0.75 px), amplitude 0.15 x min(brushMicro, 4) (0: no grain). Denser paint (pigment.B > 0) has a stronger texture: contrast x (1 + 0.5 min(density,
// 2)). R noise (about 0..1), G 1. Bare background: 0.5.
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_noiseCoords;
uniform sampler2D u_linearDepth;
uniform sampler2D u_pigmentCtrl;
uniform sampler2D u_abstractionCtrl;
uniform float u_paintStrokeWidth; // px, x render scale
uniform float u_brushScale;
uniform float u_brushMicro;

layout(location = 0) out vec4 o_brushNoise;

void main() {
    ivec2 p = pixelCoord();
    float depth = finiteOr0(texelFetch(u_linearDepth, p, 0)).r;
    if (depth >= 1.0) {
        o_brushNoise = vec4(0.5, 1.0, 0.0, 1.0);
        return;
    }
    vec2 q = clamp(finiteOr0(texelFetch(u_noiseCoords, p, 0)).rg, vec2(-1e7), vec2(1e7));
    float width = controlAt(u_abstractionCtrl, p).r;
    float density = controlAt(u_pigmentCtrl, p).b;
    float cell = sane(u_brushScale, 0.01, 100.0) * sane(u_paintStrokeWidth, 0.0, 1e3) * max(1.0 + width, 0.1);
    cell = clamp(cell, 0.5, 400.0);
    vec2 x = q / cell;
    float n = 0.65 * valueNoise01(x, 1u) + 0.35 * valueNoise01(2.03 * x + 17.0, 2u);
    float micro = sane(u_brushMicro, 0.0, 8.0);
    float grain = max(cell / max(micro, 1.0), 0.75);
    n += 0.15 * min(micro, 4.0) * (valueNoise01(q / grain, 3u) - 0.5);
    n = 0.5 + (n - 0.5) * (1.0 + 0.5 * clamp(density, 0.0, 2.0));
    o_brushNoise = vec4(clamp(n, -4.0, 5.0), 1.0, 0.0, 1.0);
}
