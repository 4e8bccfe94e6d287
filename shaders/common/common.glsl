// Shared helpers for full-screen passes.
in vec2 v_uv;

uniform vec2 u_targetSize;  // size of this pass's outputs in pixels
uniform float u_renderScale; // internal targets = viewport x render scale

const vec3 kLumaWeights = vec3(0.241, 0.691, 0.068);

float luma(vec3 c) { return dot(c, kLumaWeights); }

// Texel fetch with clamp-to-edge addressing.
vec4 fetchClamped(sampler2D s, ivec2 p) {
    ivec2 size = textureSize(s, 0);
    return texelFetch(s, clamp(p, ivec2(0), size - 1), 0);
}

// The texel of `s` under this fragment, for inputs at the same size as the outputs.
ivec2 pixelCoord() { return ivec2(gl_FragCoord.xy); }

// Replaces NaN/Inf by 0 so that nothing non-finite leaves a pass.
vec4 finiteOr0(vec4 v) {
    bvec4 bad = bvec4(isnan(v.x) || isinf(v.x), isnan(v.y) || isinf(v.y), isnan(v.z) || isinf(v.z),
                      isnan(v.w) || isinf(v.w));
    return vec4(bad.x ? 0.0 : v.x, bad.y ? 0.0 : v.y, bad.z ? 0.0 : v.z, bad.w ? 0.0 : v.w);
}
