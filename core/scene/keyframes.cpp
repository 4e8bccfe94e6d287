#include "scene/keyframes.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>

namespace easel {

double interpolationFactor(Interpolation interp, double s) {
    if (!(s > 0.0)) return 0.0;
    if (s >= 1.0) return 1.0;
    switch (interp) {
    case Interpolation::Step:
        return 0.0;
    case Interpolation::Linear:
        return s;
    case Interpolation::Smooth:
        return s * s * (3.0 - 2.0 * s);
    }
    return s;
}

namespace {
constexpr std::array<std::string_view, 3> kInterpNames = {"step", "linear", "smooth"};

// Bracketing keys at `time`: (a, b, f); b == a when holding.
template <class Key> std::tuple<size_t, size_t, double> bracket(const std::vector<Key>& keys, double time) {
    if (keys.size() == 1 || !(time > keys.front().time)) return {0, 0, 0.0};
    if (time >= keys.back().time) return {keys.size() - 1, keys.size() - 1, 0.0};
    auto it =
        std::upper_bound(keys.begin(), keys.end(), time, [](double t, const Key& k) { return t < k.time; });
    size_t b = static_cast<size_t>(it - keys.begin());
    size_t a = b - 1;
    double span = keys[b].time - keys[a].time;
    double s = span > 0.0 ? (time - keys[a].time) / span : 1.0;
    double f = interpolationFactor(keys[a].interpolation, s);
    if (f >= 1.0) return {b, b, 0.0};
    return {a, b, f};
}

glm::vec3 mixExact(const glm::vec3& a, const glm::vec3& b, float f) {
    if (f == 0.0f) return a;
    return a * (1.0f - f) + b * f;
}

glm::vec3 sparseValue(const PaintKey& k, uint32_t v) {
    auto it = std::lower_bound(k.vertices.begin(), k.vertices.end(), v);
    if (it == k.vertices.end() || *it != v) return glm::vec3(0.0f);
    return k.values[static_cast<size_t>(it - k.vertices.begin())];
}
} // namespace

std::string_view interpolationName(Interpolation i) {
    return kInterpNames[static_cast<size_t>(i)];
}
std::optional<Interpolation> parseInterpolation(std::string_view s) {
    for (size_t i = 0; i < kInterpNames.size(); ++i)
        if (kInterpNames[i] == s) return static_cast<Interpolation>(i);
    return std::nullopt;
}

PaintKey makePaintKey(const Primitive& prim, ControlMap map, double time, Interpolation interp) {
    PaintKey k;
    k.time = time;
    k.interpolation = interp;
    if (!prim.painted.painted(map)) return k;
    const auto& values = prim.painted.values(map);
    for (uint32_t v = 0; v < values.size(); ++v)
        if (values[v] != glm::vec3(0.0f)) {
            k.vertices.push_back(v);
            k.values.push_back(values[v]);
        }
    return k;
}

size_t insertPaintKey(std::vector<PaintKey>& keys, PaintKey key) {
    if (auto i = findPaintKey(keys, key.time)) {
        keys[*i] = std::move(key);
        return *i;
    }
    auto it = std::upper_bound(keys.begin(), keys.end(), key.time,
                               [](double t, const PaintKey& k) { return t < k.time; });
    it = keys.insert(it, std::move(key));
    return static_cast<size_t>(it - keys.begin());
}

std::optional<size_t> findPaintKey(const std::vector<PaintKey>& keys, double time) {
    for (size_t i = 0; i < keys.size(); ++i)
        if (std::abs(keys[i].time - time) <= kKeyTimeEpsilon) return i;
    return std::nullopt;
}

glm::vec3 paintKeyValue(const std::vector<PaintKey>& keys, uint32_t vertex, double time) {
    if (keys.empty()) return glm::vec3(0.0f);
    auto [a, b, f] = bracket(keys, time);
    return mixExact(sparseValue(keys[a], vertex), sparseValue(keys[b], vertex), static_cast<float>(f));
}

std::array<KeyedRange, kControlMapCount> evaluatePaintKeys(Primitive& prim, double time) {
    std::array<KeyedRange, kControlMapCount> out{};
    for (int m = 0; m < kControlMapCount; ++m) {
        const auto& keys = prim.keys.maps[static_cast<size_t>(m)];
        if (keys.empty()) continue;
        const ControlMap map = static_cast<ControlMap>(m);
        auto [a, b, f] = bracket(keys, time);
        const PaintKey& ka = keys[a];
        const PaintKey& kb = keys[b];
        const float ff = static_cast<float>(f);
        const bool useB = a != b && ff != 0.0f;
        if (!prim.painted.painted(map) && ka.vertices.empty() && (!useB || kb.vertices.empty())) continue;
        auto& values = prim.painted.ensure(map, prim.vertexCount());
        KeyedRange& r = out[static_cast<size_t>(m)];
        auto write = [&](uint32_t v, const glm::vec3& x) {
            if (v >= values.size() || std::memcmp(&values[v], &x, sizeof(glm::vec3)) == 0) return;
            values[v] = x;
            if (!r.changed) r.first = r.last = v;
            r.first = std::min(r.first, v);
            r.last = std::max(r.last, v);
            r.changed = true;
        };
        // Merge the two sparse lists with the dense map: unlisted vertices are 0 at both keys.
        size_t ia = 0, ib = 0;
        const size_t na = ka.vertices.size(), nb = useB ? kb.vertices.size() : 0;
        const uint32_t n = static_cast<uint32_t>(values.size());
        for (uint32_t v = 0; v < n; ++v) {
            glm::vec3 va(0.0f), vb(0.0f);
            bool listed = false;
            if (ia < na && ka.vertices[ia] == v) va = ka.values[ia++], listed = true;
            if (ib < nb && kb.vertices[ib] == v) vb = kb.values[ib++], listed = true;
            if (listed) {
                write(v, useB ? mixExact(va, vb, ff) : va);
            } else if (values[v] != glm::vec3(0.0f)) {
                write(v, glm::vec3(0.0f));
            }
        }
    }
    return out;
}

ParamValues* paramTarget(Scene& scene, const std::string& target) {
    if (target == "style") return &scene.stylization.params;
    const std::string prefix = "material:";
    if (target.rfind(prefix, 0) == 0) {
        int i = -1;
        const char* begin = target.data() + prefix.size();
        const char* end = target.data() + target.size();
        auto [p, ec] = std::from_chars(begin, end, i);
        if (ec != std::errc() || p != end || i < 0 || static_cast<size_t>(i) >= scene.materials.size())
            return nullptr;
        return &scene.materials[static_cast<size_t>(i)].painterly;
    }
    return nullptr;
}

ParamValue interpolateParam(const ParamValue& a, const ParamValue& b, double f) {
    if (f <= 0.0 || a.index() != b.index()) return f >= 1.0 ? b : a;
    if (f >= 1.0) return b;
    if (std::holds_alternative<double>(a)) return std::get<double>(a) * (1.0 - f) + std::get<double>(b) * f;
    if (std::holds_alternative<glm::vec3>(a))
        return mixExact(std::get<glm::vec3>(a), std::get<glm::vec3>(b), static_cast<float>(f));
    return a; // bool, enum, string: step
}

std::optional<ParamValue> evaluateParamTrack(const ParamTrack& track, double time) {
    if (track.keys.empty()) return std::nullopt;
    auto [a, b, f] = bracket(track.keys, time);
    if (a == b) return track.keys[a].value;
    return interpolateParam(track.keys[a].value, track.keys[b].value, f);
}

ParamTrack* findParamTrack(std::vector<ParamTrack>& tracks, const std::string& target,
                           const std::string& param) {
    for (auto& t : tracks)
        if (t.target == target && t.param == param) return &t;
    return nullptr;
}

void setParamKey(std::vector<ParamTrack>& tracks, const std::string& target, const std::string& param,
                 ParamKey key) {
    ParamTrack* t = findParamTrack(tracks, target, param);
    if (!t) {
        tracks.push_back({target, param, {}});
        t = &tracks.back();
    }
    for (auto& k : t->keys)
        if (std::abs(k.time - key.time) <= kKeyTimeEpsilon) {
            k = std::move(key);
            return;
        }
    auto it = std::upper_bound(t->keys.begin(), t->keys.end(), key.time,
                               [](double x, const ParamKey& k) { return x < k.time; });
    t->keys.insert(it, std::move(key));
}

bool deleteParamKey(std::vector<ParamTrack>& tracks, const std::string& target, const std::string& param,
                    double time) {
    for (size_t i = 0; i < tracks.size(); ++i) {
        ParamTrack& t = tracks[i];
        if (t.target != target || t.param != param) continue;
        for (size_t k = 0; k < t.keys.size(); ++k)
            if (std::abs(t.keys[k].time - time) <= kKeyTimeEpsilon) {
                t.keys.erase(t.keys.begin() + static_cast<std::ptrdiff_t>(k));
                if (t.keys.empty()) tracks.erase(tracks.begin() + static_cast<std::ptrdiff_t>(i));
                return true;
            }
    }
    return false;
}

ParamEvalResult evaluateParamTracks(Scene& scene, double time) {
    ParamEvalResult r;
    for (const ParamTrack& t : scene.paramTracks) {
        auto v = evaluateParamTrack(t, time);
        ParamValues* values = paramTarget(scene, t.target);
        if (!v || !values) continue;
        auto it = values->find(t.param);
        if (it != values->end() && it->second == *v) continue;
        (*values)[t.param] = *v;
        if (t.target == "style")
            r.stylization = true;
        else
            r.materials.insert(std::stoi(t.target.substr(9)));
    }
    return r;
}

int keyFrame(double time, double fps) {
    const double f = std::round(time * std::max(fps, 1e-3));
    return static_cast<int>(std::clamp(f, -1e9, 1e9));
}

std::vector<int> paramKeyFrames(const Scene& scene, const std::string& target, const std::string& param) {
    std::vector<int> frames;
    for (const auto& t : scene.paramTracks)
        if ((target.empty() || t.target == target) && (param.empty() || t.param == param))
            for (const auto& k : t.keys) frames.push_back(keyFrame(k.time, scene.timeline.fps));
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    return frames;
}

std::map<std::string, std::vector<int>> keyedParams(const Scene& scene, const std::string& target) {
    std::map<std::string, std::vector<int>> out;
    for (const auto& t : scene.paramTracks)
        if (t.target == target && !t.keys.empty()) out[t.param] = paramKeyFrames(scene, target, t.param);
    return out;
}

} // namespace easel
