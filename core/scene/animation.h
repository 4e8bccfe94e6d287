#pragma once
// Node animations (glTF 2.0 animations: channels drive a node's translation, rotation, scale or morph-target
// weights through keyframe samplers) and their evaluation at a time. GL-free.
//
// Sampling at time t (seconds), keys t_0 < t_1 < ... < t_n-1:
//   t <= t_0: the first value; t >= t_n-1: the last value (glTF clamps; no looping).
//   t_k <= t < t_k+1, s = (t - t_k) / (t_k+1 - t_k):
//     STEP:        v_k
//     LINEAR:      (1 - s) v_k + s v_k+1; rotations: spherical linear (shortest arc), then normalised
//     CUBICSPLINE: Hermite with d = t_k+1 - t_k, out-tangent b_k and in-tangent a_k+1:
//                  (2s^3 - 3s^2 + 1) v_k + d (s^3 - 2s^2 + s) b_k + (-2s^3 + 3s^2) v_k+1 + d (s^3 - s^2)
//                  a_k+1 rotations are normalised afterwards.
// Rotations are stored as glTF does (x, y, z, w). A weights channel has one component per morph target of
// the node's mesh (interpolated component-wise like translations).
#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace easel {

struct Scene;

enum class AnimationPath { Translation, Rotation, Scale, Weights };
enum class AnimationInterpolation { Step, Linear, CubicSpline };

struct AnimationSampler {
    std::vector<float> input; // key times, seconds, strictly increasing
    // Values, `components` floats each (3 for translation and scale, 4 for rotation, the morph-target count
    // for weights). CUBICSPLINE stores
    // three elements per key: in-tangent, value, out-tangent.
    std::vector<float> output;
    AnimationInterpolation interpolation = AnimationInterpolation::Linear;
    friend bool operator==(const AnimationSampler&, const AnimationSampler&) = default;
};

struct AnimationChannel {
    int sampler = 0;
    int node = -1;
    AnimationPath path = AnimationPath::Translation;
    friend bool operator==(const AnimationChannel&, const AnimationChannel&) = default;
};

struct Animation {
    std::string name;
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels;
    friend bool operator==(const Animation&, const Animation&) = default;
};

// Floats per element: 3, 4 or (weights) `morphTargets`.
int animationComponents(AnimationPath path, size_t morphTargets = 0);
const char* animationPathName(AnimationPath path);
std::optional<AnimationPath> parseAnimationPath(const std::string& name);
const char* animationInterpolationName(AnimationInterpolation i);
std::optional<AnimationInterpolation> parseAnimationInterpolation(const std::string& name);

// Checks a sampler against its path: key count, increasing times, output length. nullopt when valid, else
// the problem (without a location; the caller names it).
// `morphTargets`: for a weights channel, the number of morph targets of the node's mesh.
std::optional<std::string> checkAnimationSampler(const AnimationSampler& s, AnimationPath path,
                                                 size_t morphTargets = 0);

// The sampler's value at `time`: xyz for translation/scale, xyzw (normalised) for rotation. The sampler must
// be valid for `path` (checkAnimationSampler).
glm::vec4 sampleAnimation(const AnimationSampler& s, AnimationPath path, double time);
// The sampler's `components` values at `time` into `out` (component-wise: STEP, LINEAR or CUBICSPLINE).
void sampleComponents(const AnimationSampler& s, int components, double time, float* out);

// The number of morph targets of node `node`'s mesh (0 without a mesh).
size_t nodeMorphTargets(const Scene& scene, int node);

// The first and last key time over every sampler of every animation; nullopt when there are none.
std::optional<std::pair<double, double>> animationTimeRange(const std::vector<Animation>& animations);

// Writes every channel's value at `time` into its node's translation, rotation, scale or weights (every
// animation of the scene plays at once, as glTF viewers do when no clip is chosen), then poses the skinned
// and morphed meshes (scene/deform.h). Channels on missing nodes or on nodes that use a matrix are
// skipped. Returns whether any node transform, weight or pose changed.
bool applyAnimations(Scene& scene, double time);

} // namespace easel
