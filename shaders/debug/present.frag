// Debug/present: shows any target with a channel mask, a negative view (positive blue, negative red, as in
// the paper's Fig. 7), linear or sRGB display and a Lab view.
#include "../common/common.glsl"

uniform sampler2D u_source;
uniform vec4 u_channelMask;   // 1 = shown
uniform int u_negative;       // 1: show signed values, positive blue, negative red
uniform int u_toSrgb;         // 1: encode linear values for display
uniform int u_lab;            // 1: show CIE Lab (L/100, 0.5 + a/254, 0.5 + b/254)
uniform int u_isDepth;        // depth targets: show as grey
uniform float u_exposure;
uniform int u_overlay;            // 1: tint by one signed control channel
uniform sampler2D u_overlaySource;
uniform int u_overlayComponent;
uniform int u_viewLut;                // 1: the display's view transform (an OCIO config's), as a 3D table
uniform sampler3D u_viewLutTexture;
uniform float u_viewLutSize;

layout(location = 0) out vec4 o_colour;

vec3 srgbToLinear(vec3 c) { return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c)); }
vec3 linearToSrgb(vec3 c) {
    c = max(c, vec3(0.0));
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

vec3 rgbToLab(vec3 c) {
    vec3 lin = srgbToLinear(clamp(c, 0.0, 1.0));
    mat3 m = mat3(0.4124, 0.2126, 0.0193, 0.3576, 0.7152, 0.1192, 0.1805, 0.0722, 0.9505);
    vec3 xyz = m * lin / vec3(0.95047, 1.0, 1.08883);
    vec3 f = mix(7.787 * xyz + 16.0 / 116.0, pow(max(xyz, vec3(1e-9)), vec3(1.0 / 3.0)), step(0.008856, xyz));
    return vec3(116.0 * f.y - 16.0, 500.0 * (f.x - f.y), 200.0 * (f.y - f.z));
}

void main() {
    vec4 v = finiteOr0(texture(u_source, v_uv)) * u_exposure;
    if (u_isDepth != 0) v = vec4(v.rrr, 1.0);
    if (u_lab != 0) {
        vec3 lab = rgbToLab(v.rgb);
        v.rgb = vec3(lab.x / 100.0, 0.5 + lab.y / 254.0, 0.5 + lab.z / 254.0);
    }
    int shown = int(u_channelMask.r + u_channelMask.g + u_channelMask.b + u_channelMask.a + 0.5);
    vec3 c;
    if (shown == 1) {
        // A single channel shows as grey (or signed when negative is on).
        float s = dot(v, u_channelMask);
        c = u_negative != 0 ? vec3(max(-s, 0.0), 0.0, max(s, 0.0)) : vec3(s);
    } else {
        vec3 m = v.rgb * u_channelMask.rgb;
        if (u_negative != 0) {
            // Each channel's sign, summed: a signed control map reads blue where positive, red where negative.
            c = vec3(max(-m.r, 0.0) + max(-m.g, 0.0) + max(-m.b, 0.0), 0.0,
                     max(m.r, 0.0) + max(m.g, 0.0) + max(m.b, 0.0));
        } else {
            c = m;
        }
    }
    if (u_toSrgb != 0) c = linearToSrgb(c);
    if (u_viewLut != 0) {
        // Texel centres: 0 and 1 fall on the table's first and last entries.
        vec3 at = (clamp(c, 0.0, 1.0) * (u_viewLutSize - 1.0) + 0.5) / u_viewLutSize;
        c = texture(u_viewLutTexture, at).rgb;
    }
    if (u_overlay != 0) {
        // The painted channel over a muted grey copy of the image, so that blue (+) and red (-) read on any
        // paint colour (a blue wash, a red object), with a dark or light contour where painting begins.
        float s = finiteOr0(texture(u_overlaySource, v_uv))[u_overlayComponent];
        float l = dot(clamp(c, 0.0, 1.0), vec3(0.2126, 0.7152, 0.0722));
        c = mix(c, vec3(0.25 + 0.5 * l), 0.8);
        c = mix(c, s > 0.0 ? vec3(0.05, 0.35, 1.0) : vec3(1.0, 0.12, 0.05), clamp(abs(s), 0.0, 1.0) * 0.85);
        float painted = step(0.02, abs(s));
        if (fwidth(painted) > 0.0) c = l > 0.5 ? vec3(0.0) : vec3(1.0);
    }
    o_colour = vec4(clamp(c, 0.0, 1.0), 1.0);
}
