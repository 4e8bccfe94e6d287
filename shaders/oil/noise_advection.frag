// Oil 14/21, coherent noise advection (after Kass and Pesare 2011). What is carried from frame to frame is
// not the noise but its coordinates: every pixel holds the noise-space position of the surface point it
// shows, taken from where that point was in the previous frame (velocity = current - previous position, in
// pixels; bilinear, exact for a translation). The brush noise is then evaluated there (the next pass), so
// the strokes stay on a moving object instead of the object sliding under a screen-space texture ("shower
// door"), and a parameter change applies at once. Where the previous frame saw something else at the
// source position (its depth, linearDepth.G there, differs from this pixel's by more than 0.02), the
// source lies off screen, or the previous frame wrote nothing there (the first frame), the coordinates start
// afresh at the pixel's own position. RG coordinates (px), B 1 (written).
#include "../common/common.glsl"

uniform sampler2D u_noiseCoords; // previous frame (ping-pong)
uniform sampler2D u_velocity;
uniform sampler2D u_linearDepth;

layout(location = 0) out vec4 o_noiseCoords;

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
    o_noiseCoords = vec4(clamp(coords, vec2(-1e7), vec2(1e7)), 1.0, 1.0);
}
