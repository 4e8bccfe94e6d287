// Anti-aliasing (FXAA-style, at output size; also resamples from the render scale to the viewport).
// Edge threshold min 0.0312, relative 0.125; 12 search steps (FAST: 4, reaching 15 texels instead of 52);
// subpixel 0.75; alpha is never overwritten.
#include "../common/common.glsl"

uniform sampler2D u_stylization; // internal size, bilinear

layout(location = 0) out vec4 o_output;

const float kEdgeThresholdMin = 0.0312;
const float kEdgeThreshold = 0.125;
const float kSubpixel = 0.75;
#if defined(FAST)
const int kSteps = 4;
const float kStepSize[4] = float[](1.0, 2.0, 4.0, 8.0);
#else
const int kSteps = 12;
const float kStepSize[12] = float[](2.0, 2.0, 2.0, 2.0, 2.0, 3.0, 4.0, 4.0, 4.0, 4.0, 8.0, 16.0);
#endif

float lumaAt(vec2 uv) { return sqrt(max(dot(texture(u_stylization, uv).rgb, vec3(0.299, 0.587, 0.114)), 0.0)); }

void main() {
    vec2 texel = 1.0 / vec2(textureSize(u_stylization, 0));
    vec2 uv = v_uv;
    vec4 centre = texture(u_stylization, uv);
    float lM = sqrt(max(dot(centre.rgb, vec3(0.299, 0.587, 0.114)), 0.0));
    float lN = lumaAt(uv + vec2(0, texel.y)), lS = lumaAt(uv - vec2(0, texel.y));
    float lE = lumaAt(uv + vec2(texel.x, 0)), lW = lumaAt(uv - vec2(texel.x, 0));
    float lMax = max(lM, max(max(lN, lS), max(lE, lW)));
    float lMin = min(lM, min(min(lN, lS), min(lE, lW)));
    float range = lMax - lMin;
    if (range < max(kEdgeThresholdMin, lMax * kEdgeThreshold)) {
        o_output = finiteOr0(centre);
        return;
    }
    float lNE = lumaAt(uv + texel), lSW = lumaAt(uv - texel);
    float lNW = lumaAt(uv + vec2(-texel.x, texel.y)), lSE = lumaAt(uv + vec2(texel.x, -texel.y));

    float edgeH = abs(lNW + lNE - 2.0 * lN) + 2.0 * abs(lW + lE - 2.0 * lM) + abs(lSW + lSE - 2.0 * lS);
    float edgeV = abs(lNW + lSW - 2.0 * lW) + 2.0 * abs(lN + lS - 2.0 * lM) + abs(lNE + lSE - 2.0 * lE);
    bool horizontal = edgeH >= edgeV;

    float l1 = horizontal ? lS : lW, l2 = horizontal ? lN : lE;
    float g1 = abs(l1 - lM), g2 = abs(l2 - lM);
    bool steepest1 = g1 >= g2;
    float gradScaled = 0.25 * max(g1, g2);
    float stepLen = horizontal ? texel.y : texel.x;
    float lLocal;
    if (steepest1) {
        stepLen = -stepLen;
        lLocal = 0.5 * (l1 + lM);
    } else {
        lLocal = 0.5 * (l2 + lM);
    }
    vec2 cuv = uv;
    if (horizontal) cuv.y += stepLen * 0.5; else cuv.x += stepLen * 0.5;
    vec2 off = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
    vec2 uv1 = cuv - off, uv2 = cuv + off;
    float e1 = lumaAt(uv1) - lLocal, e2 = lumaAt(uv2) - lLocal;
    bool done1 = abs(e1) >= gradScaled, done2 = abs(e2) >= gradScaled;
    for (int i = 1; i < kSteps && !(done1 && done2); ++i) {
        if (!done1) {
            uv1 -= off * kStepSize[i];
            e1 = lumaAt(uv1) - lLocal;
            done1 = abs(e1) >= gradScaled;
        }
        if (!done2) {
            uv2 += off * kStepSize[i];
            e2 = lumaAt(uv2) - lLocal;
            done2 = abs(e2) >= gradScaled;
        }
    }
    float d1 = horizontal ? uv.x - uv1.x : uv.y - uv1.y;
    float d2 = horizontal ? uv2.x - uv.x : uv2.y - uv.y;
    bool nearer1 = d1 < d2;
    float dMin = min(d1, d2);
    float edgeLength = d1 + d2;
    bool centreSmaller = lM < lLocal;
    bool correct = ((nearer1 ? e1 : e2) < 0.0) != centreSmaller;
    float pixelOffset = correct ? -dMin / max(edgeLength, 1e-20) + 0.5 : 0.0;

    float lAvg = (2.0 * (lN + lS + lE + lW) + lNE + lNW + lSE + lSW) / 12.0;
    float sub = clamp(abs(lAvg - lM) / range, 0.0, 1.0);
    sub = (-2.0 * sub + 3.0) * sub * sub;
    float subOffset = sub * sub * kSubpixel;
    float finalOffset = max(pixelOffset, subOffset);
    vec2 fuv = uv;
    if (horizontal) fuv.y += finalOffset * stepLen; else fuv.x += finalOffset * stepLen;
    o_output = finiteOr0(vec4(texture(u_stylization, fuv).rgb, centre.a));
}
