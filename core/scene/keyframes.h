#pragma once
// Keyframe evaluation for painted values (PaintKeys on a primitive) and for declared parameters
// (Scene::paramTracks). GL-free.
//
// Interpolation from key a (time ta) to the next key b (time tb), at ta <= t < tb, s = (t - ta) / (tb - ta):
//   step:   f = 0                  (holds a until b)
//   linear: f = s
//   smooth: f = s^2 (3 - 2 s)      (smoothstep: zero slope at both keys; not Catmull-Rom, so values never
//                                   overshoot the keys)
//   value = (1 - f) a + f b, per component. The interpolation is the one stored on key a.
// At a key's time the value is exactly that key's (bit for bit). Before the first key the first key holds;
// after the last key the last key holds. Booleans, enums and strings always step.
#include "scene/scene.h"

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace easel {

// Keys closer than this (seconds) are the same key: setting one replaces the other.
inline constexpr double kKeyTimeEpsilon = 1e-6;

double interpolationFactor(Interpolation interp, double s);
std::string_view interpolationName(Interpolation i);
std::optional<Interpolation> parseInterpolation(std::string_view s);

// ---- painted values ----

// A key of `map` at `time` holding the primitive's current painted values; only non-zero vertices are
// stored. A map never painted gives an empty key (every vertex 0).
PaintKey makePaintKey(const Primitive& prim, ControlMap map, double time, Interpolation interp);
// Inserts keeping the keys sorted by time; replaces a key at the same time. Returns its index.
size_t insertPaintKey(std::vector<PaintKey>& keys, PaintKey key);
// Index of the key at `time` (within kKeyTimeEpsilon), if any.
std::optional<size_t> findPaintKey(const std::vector<PaintKey>& keys, double time);
// The keyed value of one vertex at a time (0 for a map without keys).
glm::vec3 paintKeyValue(const std::vector<PaintKey>& keys, uint32_t vertex, double time);

struct KeyedRange {
    bool changed = false;
    uint32_t first = 0, last = 0;
};
// Writes the keyed values at `time` into prim.painted for every map that has keys (maps without keys are
// not touched). Writes only values that differ, and returns the changed vertex range per map. Cost: the
// keys' vertices plus one read pass over the keyed map (to zero values painted outside the keys).
std::array<KeyedRange, kControlMapCount> evaluatePaintKeys(Primitive& prim, double time);

// ---- parameters ----

// The values a track's target refers to: "style" -> scene.stylization.params, "material:<i>" ->
// scene.materials[i].painterly. Null when the target does not exist.
ParamValues* paramTarget(Scene& scene, const std::string& target);
ParamValue interpolateParam(const ParamValue& a, const ParamValue& b, double f);
std::optional<ParamValue> evaluateParamTrack(const ParamTrack& track, double time);
ParamTrack* findParamTrack(std::vector<ParamTrack>& tracks, const std::string& target,
                           const std::string& param);
// Sets (or replaces, at the same time) a key, creating the track when needed.
void setParamKey(std::vector<ParamTrack>& tracks, const std::string& target, const std::string& param,
                 ParamKey key);
// Removes the key at `time`; removes the track when it has no keys left. Returns whether a key was removed.
bool deleteParamKey(std::vector<ParamTrack>& tracks, const std::string& target, const std::string& param,
                    double time);

// The frame a key time falls on: round(time x fps).
int keyFrame(double time, double fps);
// Frames (sorted, once each) holding a key of `param` on `target`; an empty target or param matches every
// track's (so both empty: the frames of every parameter key of the scene).
std::vector<int> paramKeyFrames(const Scene& scene, const std::string& target = {},
                                const std::string& param = {});
// The keyed parameters of `target` ("style" or "material:<i>") with their key frames, by declared name.
std::map<std::string, std::vector<int>> keyedParams(const Scene& scene, const std::string& target);

struct ParamEvalResult {
    bool stylization = false;
    std::set<int> materials;
};
// Writes every track's value at `time` into its target; reports which targets changed.
ParamEvalResult evaluateParamTracks(Scene& scene, double time);

} // namespace easel
