#include "scene/animation.h"

#include "scene/deform.h"
#include "scene/scene.h"

#include <algorithm>
#include <cmath>

namespace easel {

int animationComponents(AnimationPath path, size_t morphTargets) {
    if (path == AnimationPath::Weights) return static_cast<int>(morphTargets);
    return path == AnimationPath::Rotation ? 4 : 3;
}

const char* animationPathName(AnimationPath path) {
    switch (path) {
    case AnimationPath::Translation:
        return "translation";
    case AnimationPath::Rotation:
        return "rotation";
    case AnimationPath::Scale:
        return "scale";
    case AnimationPath::Weights:
        return "weights";
    }
    return "translation";
}

std::optional<AnimationPath> parseAnimationPath(const std::string& name) {
    if (name == "translation") return AnimationPath::Translation;
    if (name == "rotation") return AnimationPath::Rotation;
    if (name == "scale") return AnimationPath::Scale;
    if (name == "weights") return AnimationPath::Weights;
    return std::nullopt;
}

const char* animationInterpolationName(AnimationInterpolation i) {
    switch (i) {
    case AnimationInterpolation::Step:
        return "STEP";
    case AnimationInterpolation::Linear:
        return "LINEAR";
    case AnimationInterpolation::CubicSpline:
        return "CUBICSPLINE";
    }
    return "LINEAR";
}

std::optional<AnimationInterpolation> parseAnimationInterpolation(const std::string& name) {
    if (name == "STEP") return AnimationInterpolation::Step;
    if (name == "LINEAR" || name.empty()) return AnimationInterpolation::Linear;
    if (name == "CUBICSPLINE") return AnimationInterpolation::CubicSpline;
    return std::nullopt;
}

std::optional<std::string> checkAnimationSampler(const AnimationSampler& s, AnimationPath path,
                                                 size_t morphTargets) {
    if (s.input.empty()) return "sampler has no keys";
    if (path == AnimationPath::Weights && morphTargets == 0) return "the node's mesh has no morph targets";
    for (size_t i = 0; i < s.input.size(); ++i) {
        if (!std::isfinite(s.input[i])) return "key time " + std::to_string(i) + " is not finite";
        if (i > 0 && !(s.input[i] > s.input[i - 1]))
            return "key times must increase (key " + std::to_string(i) + " at " + std::to_string(s.input[i]) +
                   " follows " + std::to_string(s.input[i - 1]) + ")";
    }
    const size_t per = s.interpolation == AnimationInterpolation::CubicSpline ? 3 : 1;
    const size_t want = s.input.size() * per * static_cast<size_t>(animationComponents(path, morphTargets));
    if (s.output.size() != want)
        return "output has " + std::to_string(s.output.size()) + " values; " +
               std::to_string(s.input.size()) + " keys of " + animationPathName(path) +
               (path == AnimationPath::Weights ? " (" + std::to_string(morphTargets) + " morph targets)"
                                               : "") +
               (per == 3 ? " (CUBICSPLINE: 3 per key)" : "") + " need " + std::to_string(want);
    for (float v : s.output)
        if (!std::isfinite(v)) return "output holds a value that is not finite";
    return std::nullopt;
}

namespace {

const float* element(const AnimationSampler& s, size_t index, int n) {
    return s.output.data() + index * static_cast<size_t>(n);
}

// The value of key k (for CUBICSPLINE the middle of its three elements).
const float* keyValue(const AnimationSampler& s, size_t k, int n) {
    return s.interpolation == AnimationInterpolation::CubicSpline ? element(s, 3 * k + 1, n)
                                                                  : element(s, k, n);
}

glm::vec4 toVec4(const float* p) {
    return {p[0], p[1], p[2], p[3]};
}

glm::vec4 normalised(glm::vec4 q) {
    float len = std::sqrt(glm::dot(q, q));
    return len > 0.0f ? q / len : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

// Spherical linear interpolation of unit quaternions (x, y, z, w) along the shorter arc.
glm::vec4 slerp(glm::vec4 a, glm::vec4 b, float s) {
    float d = glm::dot(a, b);
    if (d < 0.0f) b = -b, d = -d;
    if (d > 0.9995f) return normalised(a + (b - a) * s); // nearly parallel: linear is exact enough
    float theta = std::acos(std::min(d, 1.0f));
    float sinTheta = std::sin(theta);
    return normalised(a * (std::sin((1.0f - s) * theta) / sinTheta) + b * (std::sin(s * theta) / sinTheta));
}

// The key interval holding `time`: k with t_k <= time < t_k+1 and the fraction u; nullopt outside the keys
// (`k` is then the key to hold).
std::optional<float> interval(const AnimationSampler& s, double time, size_t& k) {
    const size_t count = s.input.size();
    if (!(time > s.input.front())) return k = 0, std::nullopt;
    if (time >= s.input.back()) return k = count - 1, std::nullopt;
    k = static_cast<size_t>(std::upper_bound(s.input.begin(), s.input.end(), time) - s.input.begin()) - 1;
    return static_cast<float>((time - s.input[k]) / (static_cast<double>(s.input[k + 1]) - s.input[k]));
}

} // namespace

void sampleComponents(const AnimationSampler& s, int n, double time, float* out) {
    const size_t nc = static_cast<size_t>(n);
    if (s.input.empty() || n <= 0) return std::fill(out, out + std::max(n, 0), 0.0f);
    size_t k = 0;
    const auto u = interval(s, time, k);
    if (!u || s.interpolation == AnimationInterpolation::Step) {
        const float* v = keyValue(s, k, n);
        return std::copy(v, v + nc, out), void();
    }
    if (s.interpolation == AnimationInterpolation::Linear) {
        const float *a = keyValue(s, k, n), *b = keyValue(s, k + 1, n);
        for (size_t c = 0; c < nc; ++c) out[c] = a[c] + (b[c] - a[c]) * *u;
        return;
    }
    const float *v0 = element(s, 3 * k + 1, n), *b0 = element(s, 3 * k + 2, n);
    const float *a1 = element(s, 3 * (k + 1), n), *v1 = element(s, 3 * (k + 1) + 1, n);
    const float u1 = *u, u2 = u1 * u1, u3 = u2 * u1;
    const float d = s.input[k + 1] - s.input[k];
    for (size_t c = 0; c < nc; ++c)
        out[c] = (2 * u3 - 3 * u2 + 1) * v0[c] + d * (u3 - 2 * u2 + u1) * b0[c] + (-2 * u3 + 3 * u2) * v1[c] +
                 d * (u3 - u2) * a1[c];
}

glm::vec4 sampleAnimation(const AnimationSampler& s, AnimationPath path, double time) {
    const bool rotation = path == AnimationPath::Rotation;
    if (s.input.empty()) return rotation ? glm::vec4(0, 0, 0, 1) : glm::vec4(0.0f);
    if (!rotation) {
        glm::vec4 v(0.0f);
        sampleComponents(s, 3, time, &v[0]);
        return v;
    }
    size_t k = 0;
    const auto u = interval(s, time, k);
    if (u && s.interpolation == AnimationInterpolation::Linear)
        return slerp(normalised(toVec4(keyValue(s, k, 4))), normalised(toVec4(keyValue(s, k + 1, 4))), *u);
    glm::vec4 v;
    sampleComponents(s, 4, time, &v[0]);
    return normalised(v);
}

size_t nodeMorphTargets(const Scene& scene, int node) {
    if (node < 0 || static_cast<size_t>(node) >= scene.nodes.size()) return 0;
    const int m = scene.nodes[static_cast<size_t>(node)].mesh;
    if (m < 0 || static_cast<size_t>(m) >= scene.meshes.size()) return 0;
    return morphTargetCount(scene.meshes[static_cast<size_t>(m)]);
}

std::optional<std::pair<double, double>> animationTimeRange(const std::vector<Animation>& animations) {
    std::optional<std::pair<double, double>> r;
    for (const Animation& a : animations)
        for (const AnimationSampler& s : a.samplers) {
            if (s.input.empty()) continue;
            double lo = s.input.front(), hi = s.input.back();
            if (!r)
                r = std::make_pair(lo, hi);
            else
                r->first = std::min(r->first, lo), r->second = std::max(r->second, hi);
        }
    return r;
}

bool applyAnimations(Scene& scene, double time) {
    bool changed = false;
    for (const Animation& a : scene.animations)
        for (const AnimationChannel& c : a.channels) {
            if (c.node < 0 || static_cast<size_t>(c.node) >= scene.nodes.size()) continue;
            if (c.sampler < 0 || static_cast<size_t>(c.sampler) >= a.samplers.size()) continue;
            Node& node = scene.nodes[static_cast<size_t>(c.node)];
            Transform& t = node.transform;
            const AnimationSampler& s = a.samplers[static_cast<size_t>(c.sampler)];
            if (c.path == AnimationPath::Weights) {
                const size_t count = nodeMorphTargets(scene, c.node);
                if (checkAnimationSampler(s, c.path, count)) continue;
                std::vector<float> w(count);
                sampleComponents(s, static_cast<int>(count), time, w.data());
                changed |= node.weights != w;
                node.weights = std::move(w);
                continue;
            }
            if (t.useMatrix) continue;
            if (checkAnimationSampler(s, c.path)) continue;
            glm::vec4 v = sampleAnimation(s, c.path, time);
            switch (c.path) {
            case AnimationPath::Translation:
                changed |= t.translation != glm::vec3(v);
                t.translation = glm::vec3(v);
                break;
            case AnimationPath::Rotation: {
                glm::quat q(v.w, v.x, v.y, v.z);
                changed |= t.rotation != q;
                t.rotation = q;
                break;
            }
            case AnimationPath::Scale:
                changed |= t.scale != glm::vec3(v);
                t.scale = glm::vec3(v);
                break;
            case AnimationPath::Weights:
                break; // handled above
            }
        }
    changed |= updatePoses(scene);
    return changed;
}

} // namespace easel
