// Oil 9/12, coherent noise advection (after Kass and Pesare 2011) and the brush noise evaluated there. What
// is carried from frame to frame is not the noise but its coordinates: every pixel holds the noise-space
// position of the surface point it shows, taken from where that point was in the previous frame (velocity =
// current - previous position, in pixels; bilinear, exact for a translation). The brush noise is then
// evaluated there, so the strokes stay on a moving object instead of the object sliding under a
// screen-space texture ("shower door"), and a parameter change applies at once. Where the previous frame saw
// something else at the source position (its depth, linearDepth.G there, differs from this pixel's by more
// than 0.02), the source lies off screen, or the previous frame wrote nothing there (the first frame), the
// coordinates start afresh at the pixel's own position. noiseCoords: RG coordinates (px), B 1 (written).
// The brush noise: value noise of cell size brushScale x stroke width (paintStrokeWidth x render scale x
// max(1 + abstraction.R, 0.1), at least 0.5 px), a second octave at half the size (weight 0.35), and a
// bristle grain: brushMicro grooves per stroke cell (cell / brushMicro, at least 0.75 px), amplitude
// 0.15 x min(brushMicro, 4) (0: no grain). Denser paint (pigment.B > 0) has a stronger texture: contrast
// x (1 + 0.5 min(density, 2)). brushNoise: R noise (about 0..1), G 1; the bare background 0.5.
#include "../common/common.glsl"
#include "oil_common.glsl"

uniform sampler2D u_noiseCoords; // previous frame (ping-pong)
uniform sampler2D u_velocity;
uniform sampler2D u_linearDepth;
uniform sampler2D u_pigmentCtrl;
uniform sampler2D u_abstractionCtrl;
uniform float u_paintStrokeWidth; // px, x render scale
uniform float u_brushScale;
uniform float u_brushMicro;

layout(location = 0) out vec4 o_noiseCoords;
layout(location = 1) out vec4 o_brushNoise;

float brushNoise(ivec2 p, vec2 q) {
    q = clamp(q, vec2(-1e7), vec2(1e7));
#if defined(LIVE_ABSTRACTION_DETAIL)
    float width = controlAt(u_abstractionCtrl, p).r;
#else
    const float width = 0.0; // nothing in the scene drives abstraction.detail
#endif
#if defined(LIVE_PIGMENT_DENSITY)
    float density = controlAt(u_pigmentCtrl, p).b;
#else
    const float density = 0.0; // nothing in the scene drives pigment.density
#endif
    float cell = sane(u_brushScale, 0.01, 100.0) * sane(u_paintStrokeWidth, 0.0, 1e3) * max(1.0 + width, 0.1);
    cell = clamp(cell, 0.5, 400.0);
    vec2 x = q / cell;
    float n = 0.65 * valueNoise01(x, 1u) + 0.35 * valueNoise01(2.03 * x + 17.0, 2u);
    float micro = sane(u_brushMicro, 0.0, 8.0);
    float grain = max(cell / max(micro, 1.0), 0.75);
    n += 0.15 * min(micro, 4.0) * (valueNoise01(q / grain, 3u) - 0.5);
    n = 0.5 + (n - 0.5) * (1.0 + 0.5 * clamp(density, 0.0, 2.0));
    return clamp(n, -4.0, 5.0);
}

void main() {
    ivec2 p = pixelCoord();
    vec2 here = vec2(p) + 0.5;
    vec2 v = clamp(finiteOr0(texelFetch(u_velocity, p, 0)).xy, vec2(-1e4), vec2(1e4));
    float depth = finiteOr0(texelFetch(u_linearDepth, p, 0)).r;
    vec2 src = here - v;
    vec2 coords = here;
    if (depth < 1.0 && all(greaterThanEqual(src, vec2(0.5))) && all(lessThanEqual(src, u_targetSize - 0.5))) {
        // On a texel centre (no motion, or a whole-pixel one) the texel itself: a bilinear fetch there may
        // still mix in 1/256 of a neighbour, which would make still coordinates creep frame after frame.
        vec2 f = src - 0.5, r = floor(f + 0.5);
        vec4 prev;
        float prevDepth;
        if (all(lessThan(abs(f - r), vec2(1e-3)))) {
            prev = finiteOr0(texelFetch(u_noiseCoords, ivec2(r), 0));
            prevDepth = finiteOr0(texelFetch(u_linearDepth, ivec2(r), 0)).g;
        } else {
            vec2 uv = src / u_targetSize;
            prev = finiteOr0(textureLod(u_noiseCoords, uv, 0.0));
            prevDepth = finiteOr0(textureLod(u_linearDepth, uv, 0.0)).g;
        }
        if (prev.b > 0.999 && abs(prevDepth - depth) < 0.02) coords = prev.rg;
    }
    coords = clamp(coords, vec2(-1e7), vec2(1e7));
    o_noiseCoords = vec4(coords, 1.0, 1.0);
    o_brushNoise = vec4(depth >= 1.0 ? 0.5 : brushNoise(p, coords), 1.0, 0.0, 1.0);
}
