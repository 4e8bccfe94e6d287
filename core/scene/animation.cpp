#include "scene/animation.h"

#include "scene/scene.h"

#include <algorithm>
#include <cmath>

namespace easel {

int animationComponents(AnimationPath path) {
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
    }
    return "translation";
}

std::optional<AnimationPath> parseAnimationPath(const std::string& name) {
    if (name == "translation") return AnimationPath::Translation;
    if (name == "rotation") return AnimationPath::Rotation;
    if (name == "scale") return AnimationPath::Scale;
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

std::optional<std::string> checkAnimationSampler(const AnimationSampler& s, AnimationPath path) {
    if (s.input.empty()) return "sampler has no keys";
    for (size_t i = 0; i < s.input.size(); ++i) {
        if (!std::isfinite(s.input[i])) return "key time " + std::to_string(i) + " is not finite";
        if (i > 0 && !(s.input[i] > s.input[i - 1]))
            return "key times must increase (key " + std::to_string(i) + " at " + std::to_string(s.input[i]) +
                   " follows " + std::to_string(s.input[i - 1]) + ")";
    }
    const size_t per = s.interpolation == AnimationInterpolation::CubicSpline ? 3 : 1;
    const size_t want = s.input.size() * per * static_cast<size_t>(animationComponents(path));
    if (s.output.size() != want)
        return "output has " + std::to_string(s.output.size()) + " values; " +
               std::to_string(s.input.size()) + " keys of " + animationPathName(path) +
               (per == 3 ? " (CUBICSPLINE: 3 per key)" : "") + " need " + std::to_string(want);
    for (float v : s.output)
        if (!std::isfinite(v)) return "output holds a value that is not finite";
    return std::nullopt;
}

namespace {

glm::vec4 element(const AnimationSampler& s, size_t index, int n) {
    glm::vec4 v(0.0f);
    for (int c = 0; c < n; ++c) v[c] = s.output[index * static_cast<size_t>(n) + static_cast<size_t>(c)];
    return v;
}

// The value of key k (for CUBICSPLINE the middle of its three elements).
glm::vec4 keyValue(const AnimationSampler& s, size_t k, int n) {
    return s.interpolation == AnimationInterpolation::CubicSpline ? element(s, 3 * k + 1, n)
                                                                  : element(s, k, n);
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

} // namespace

glm::vec4 sampleAnimation(const AnimationSampler& s, AnimationPath path, double time) {
    const int n = animationComponents(path);
    const bool rotation = path == AnimationPath::Rotation;
    const size_t count = s.input.size();
    if (count == 0) return rotation ? glm::vec4(0, 0, 0, 1) : glm::vec4(0.0f);
    auto finish = [&](glm::vec4 v) { return rotation ? normalised(v) : v; };
    if (!(time > s.input.front())) return finish(keyValue(s, 0, n));
    if (time >= s.input.back()) return finish(keyValue(s, count - 1, n));
    // The last key at or before `time`.
    size_t k =
        static_cast<size_t>(std::upper_bound(s.input.begin(), s.input.end(), time) - s.input.begin()) - 1;
    const double t0 = s.input[k], t1 = s.input[k + 1];
    const double d = t1 - t0;
    const float u = static_cast<float>((time - t0) / d);
    switch (s.interpolation) {
    case AnimationInterpolation::Step:
        return finish(keyValue(s, k, n));
    case AnimationInterpolation::Linear: {
        glm::vec4 a = keyValue(s, k, n), b = keyValue(s, k + 1, n);
        return rotation ? slerp(normalised(a), normalised(b), u) : a + (b - a) * u;
    }
    case AnimationInterpolation::CubicSpline: {
        const glm::vec4 v0 = element(s, 3 * k + 1, n), b0 = element(s, 3 * k + 2, n);
        const glm::vec4 a1 = element(s, 3 * (k + 1), n), v1 = element(s, 3 * (k + 1) + 1, n);
        const float u2 = u * u, u3 = u2 * u, df = static_cast<float>(d);
        glm::vec4 v = (2 * u3 - 3 * u2 + 1) * v0 + df * (u3 - 2 * u2 + u) * b0 + (-2 * u3 + 3 * u2) * v1 +
                      df * (u3 - u2) * a1;
        return finish(v);
    }
    }
    return finish(keyValue(s, k, n));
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
            Transform& t = scene.nodes[static_cast<size_t>(c.node)].transform;
            if (t.useMatrix) continue;
            const AnimationSampler& s = a.samplers[static_cast<size_t>(c.sampler)];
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
            }
        }
    return changed;
}

} // namespace easel
