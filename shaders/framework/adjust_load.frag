// adjust-load: linear depth (range from the scene bounds and camera), deferred light composite, colour
// adjustments, atmospheric perspective, paper background and the substrate load.
#include "../common/common.glsl"

uniform sampler2D u_colour;
uniform sampler2D u_diffuse;
uniform sampler2D u_specular;
uniform sampler2D u_depth;
uniform sampler2D u_linearDepth; // previous frame (ping-pong): R is moved to G
uniform sampler2D u_paper;       // the substrate texture: RG slope, B height

uniform mat4 u_invProjection;
uniform vec2 u_depthRange; // view distances mapped to 0 and 1

uniform float u_saturation;
uniform float u_contrast;
uniform float u_brightness;
uniform vec3 u_substrateColor;
uniform vec3 u_atmosphereTint;
uniform float u_atmosphereStart;
uniform float u_atmosphereEnd;
uniform float u_atmosphereAmount;
uniform float u_substrateScale; // already x render scale
uniform float u_substrateRoughness;
uniform vec2 u_substrateOffset;
uniform int u_substrateMotion;           // 0 screen, 1 camera
uniform vec2 u_paperAnchor;              // camera: the world anchor's pixel (core/style/substrate.h)
uniform float u_paperPixelsPerUnit;      // camera: pixels per world unit at the anchor; 0 = screen paper
uniform float u_paperTexelsPerUnit;

layout(location = 0) out vec4 o_stylization;
layout(location = 1) out vec4 o_linearDepth;
layout(location = 2) out vec4 o_substrate;

void main() {
    ivec2 p = pixelCoord();
    vec4 colour = texelFetch(u_colour, p, 0);
    vec3 diffuse = texelFetch(u_diffuse, p, 0).rgb;
    vec4 specular = texelFetch(u_specular, p, 0);
    float hw = texelFetch(u_depth, p, 0).r;

    // Linear depth: view distance remapped by the range derived from the scene bounds (not clamped).
    vec4 view = u_invProjection * vec4(v_uv * 2.0 - 1.0, hw * 2.0 - 1.0, 1.0);
    float z = -view.z / view.w;
    float range = max(u_depthRange.y - u_depthRange.x, 1e-20);
    float d = hw >= 1.0 ? 1.0 : (z - u_depthRange.x) / range;
    float previous = texelFetch(u_linearDepth, p, 0).r;
    o_linearDepth = finiteOr0(vec4(d, previous, 0.0, 0.0));

    vec3 c = colour.rgb;
    // Deferred composite where the painterly mask is set; the diffuse target is linear.
    if (specular.a > 0.0) c = c * pow(max(diffuse, vec3(0.0)), vec3(1.0 / 2.2)) + specular.rgb;

    float l = luma(c);
    c = mix(vec3(l), c, u_saturation);
    c = mix(vec3(0.5), c, 0.5 * u_contrast + 0.5);
    c = clamp(c + (u_brightness - 1.0), 0.0, 1.0);
    if (u_atmosphereAmount > 0.0 && hw < 1.0) {
        float span = max(u_atmosphereEnd - u_atmosphereStart, 1e-20);
        float t = clamp((z - u_atmosphereStart) / span, 0.0, 1.0) * u_atmosphereAmount;
        c = mix(c, u_atmosphereTint, t);
    }
    // Transparent paint can only darken the paper it lies on: after the colour adjustments (and the
    // atmosphere), no channel is lighter than the paper's.
    vec3 paperColour = clamp(u_substrateColor, 0.0, 1.0);
    c = min(c, paperColour);
    // Paper shows where nothing covers it.
    c = mix(paperColour, c, clamp(colour.a, 0.0, 1.0));
    o_stylization = finiteOr0(vec4(c, colour.a));

    // Substrate: tiled in screen space, one texel per pixel at scale 1.
    vec2 paperSize = vec2(textureSize(u_paper, 0));
    float texelPx = max(u_substrateScale, 1e-6); // pixels per paper texel
    vec2 uv = v_uv * (u_targetSize / paperSize) / texelPx + u_substrateOffset;
    vec3 paper = texture(u_paper, uv).rgb;
    if (u_substrateMotion == 1 && u_paperPixelsPerUnit > 0.0) {
        // Camera: the paper is pinned at the anchor and scaled by the zoom z, blended from two octaves
        // (pixels per texel texelPx 2^f and texelPx 2^(f-1), f = fract(log2 z), weights 1-f and f) so that
        // the grain keeps its size; each octave level has its own offset into the tile. The blend is
        // rescaled to keep the paper's contrast (two uncorrelated layers).
        float l = clamp(log2(u_paperPixelsPerUnit / (u_paperTexelsPerUnit * texelPx)), -60.0, 60.0);
        float n = floor(l), f = l - n;
        vec2 d = v_uv * u_targetSize - u_paperAnchor;
        vec2 offA = fract(sin(vec2(n, n + 0.5) * vec2(12.9898, 78.233)) * 43758.5453);
        vec2 offB = fract(sin(vec2(n + 1.0, n + 1.5) * vec2(12.9898, 78.233)) * 43758.5453);
        vec3 a = texture(u_paper, d / (texelPx * exp2(f)) / paperSize + offA).rgb;
        vec3 b = texture(u_paper, d / (texelPx * exp2(f - 1.0)) / paperSize + offB).rgb;
        float wa = 1.0 - f, wb = f;
        paper = 0.5 + (wa * (a - 0.5) + wb * (b - 0.5)) / sqrt(wa * wa + wb * wb);
    }
    paper = (paper - 0.5) * u_substrateRoughness + 0.5;
    o_substrate = finiteOr0(vec4(paper, 1.0));
}
