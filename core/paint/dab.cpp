#include "paint/dab.h"

#include "paint/hit.h"
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

namespace easel {
namespace {

bool finite3(const glm::vec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

bool sameBits(const glm::vec3& a, const glm::vec3& b) {
    return std::memcmp(&a, &b, sizeof(glm::vec3)) == 0;
}

Primitive* findPrimitive(Scene& scene, int mesh, int primitive) {
    if (mesh < 0 || static_cast<size_t>(mesh) >= scene.meshes.size()) return nullptr;
    auto& prims = scene.meshes[static_cast<size_t>(mesh)].primitives;
    if (primitive < 0 || static_cast<size_t>(primitive) >= prims.size()) return nullptr;
    return &prims[static_cast<size_t>(primitive)];
}

glm::vec3 transformPoint(const glm::mat4& m, const glm::vec3& p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

struct Candidate {
    uint32_t vertex;
    float weight;
};

} // namespace

size_t PaintDelta::bytes() const {
    return sizeof(PaintDelta) + vertices.capacity() * sizeof(uint32_t) +
           (before.capacity() + after.capacity()) * sizeof(glm::vec3);
}

void PaintDelta::apply(Scene& scene) const {
    Primitive* prim = findPrimitive(scene, mesh, primitive);
    if (!prim) return;
    auto& values = prim->painted.ensure(map, prim->vertexCount());
    for (size_t i = 0; i < vertices.size(); ++i)
        if (vertices[i] < values.size()) values[vertices[i]] = after[i];
}

void PaintDelta::revert(Scene& scene) const {
    Primitive* prim = findPrimitive(scene, mesh, primitive);
    if (!prim) return;
    if (allocated) {
        prim->painted.clear(map);
        return;
    }
    auto& values = prim->painted.ensure(map, prim->vertexCount());
    for (size_t i = 0; i < vertices.size(); ++i)
        if (vertices[i] < values.size()) values[vertices[i]] = before[i];
}

VertexRange PaintDelta::range() const {
    VertexRange r{mesh, primitive, map, 0, 0};
    if (!vertices.empty()) {
        r.first = vertices.front();
        r.last = vertices.back();
    }
    return r;
}

void StrokeRecorder::touch(const Primitive& prim, int mesh, int primitive, ControlMap map, uint32_t v) {
    auto key = std::make_tuple(mesh, primitive, static_cast<int>(map));
    auto it = maps_.find(key);
    if (it == maps_.end()) {
        it = maps_.emplace(key, Record{}).first;
        it->second.allocated = !prim.painted.painted(map);
    }
    Record& r = it->second;
    auto [slot, inserted] = r.slot.try_emplace(v, static_cast<uint32_t>(r.vertices.size()));
    if (!inserted) return;
    r.vertices.push_back(v);
    r.before.push_back(prim.painted.value(map, v));
    (void)slot;
}

std::vector<PaintDelta> StrokeRecorder::finish(const Scene& scene) {
    std::vector<PaintDelta> out;
    for (auto& entry : maps_) {
        // Not a structured binding: the lambda below captures `rec`, which clang 14 (the fuzz build)
        // does not allow for a binding.
        auto& rec = entry.second;
        auto [mesh, primitive, map] = entry.first;
        const Primitive& prim =
            scene.meshes.at(static_cast<size_t>(mesh)).primitives.at(static_cast<size_t>(primitive));
        PaintDelta d;
        d.mesh = mesh;
        d.primitive = primitive;
        d.map = static_cast<ControlMap>(map);
        d.allocated = rec.allocated;
        std::vector<uint32_t> order(rec.vertices.size());
        for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(),
                  [&](uint32_t a, uint32_t b) { return rec.vertices[a] < rec.vertices[b]; });
        for (uint32_t i : order) {
            glm::vec3 after = prim.painted.value(d.map, rec.vertices[i]);
            if (sameBits(after, rec.before[i]) && !rec.allocated) continue;
            d.vertices.push_back(rec.vertices[i]);
            d.before.push_back(rec.before[i]);
            d.after.push_back(after);
        }
        if (!d.vertices.empty() || d.allocated) out.push_back(std::move(d));
    }
    maps_.clear();
    return out;
}

DabResult applyDab(Scene& scene, SceneIndex& index, const BrushSettings& brush,
                   const std::vector<PaintTarget>& targets, const glm::vec3& centre, float radius,
                   const DabView& view, StrokeRecorder* recorder) {
    DabResult result;
    if (!finite3(centre) || !std::isfinite(radius) || !(radius > 0.0f)) return result;
    if (brush.frontFacesOnly && (!finite3(view.eye) || !finite3(view.direction))) return result;
    BrushSettings b = brush;
    if (sanitizeBrush(b)) return result;
    const auto world = scene.worldMatrices();
    std::optional<OcclusionTester> occluder;
    if (b.frontFacesOnly) occluder.emplace(scene, index, world);

    // Candidates per primitive, over every target node and mirror copy.
    std::map<std::pair<int, int>, std::vector<Candidate>> groups;
    std::vector<uint32_t> inReach;
    int mirrorMask = (b.mirror[0] ? 1 : 0) | (b.mirror[1] ? 2 : 0) | (b.mirror[2] ? 4 : 0);
    for (const PaintTarget& t : targets) {
        Primitive* prim = findPrimitive(scene, t.mesh, t.primitive);
        if (!prim || t.node < 0 || static_cast<size_t>(t.node) >= world.size()) continue;
        const glm::mat4& m = world[static_cast<size_t>(t.node)];
        float det = glm::determinant(m);
        if (!std::isfinite(det) || det == 0.0f) continue;
        const glm::mat4 inv = glm::inverse(m);
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(m)));
        const PrimitiveIndex& idx = index.get(scene, t.mesh, t.primitive);
        auto& cands = groups[{t.mesh, t.primitive}];
        const glm::vec3 centreL = transformPoint(inv, centre);
        const glm::vec3 eyeL = transformPoint(inv, view.eye);
        const glm::vec3 dirL = glm::vec3(inv * glm::vec4(view.direction, 0.0f));
        for (int copy = 0; copy < 8; ++copy) {
            if ((copy & ~mirrorMask) != 0) continue;
            glm::vec3 s((copy & 1) ? -1.0f : 1.0f, (copy & 2) ? -1.0f : 1.0f, (copy & 4) ? -1.0f : 1.0f);
            const glm::vec3 c = transformPoint(m, centreL * s);
            const glm::vec3 eye = transformPoint(m, eyeL * s);
            glm::vec3 dir = glm::vec3(m * glm::vec4(dirL * s, 0.0f));
            float dirLen = glm::length(dir);
            dir = dirLen > 0.0f ? dir / dirLen : view.direction;
            idx.vertices.querySphere(m, c, radius, inReach);
            result.inReach += inReach.size();
            for (uint32_t v : inReach) {
                const glm::vec3 p = transformPoint(m, idx.points[v]);
                float w = falloffWeight(b.falloff, glm::length(p - c) / radius);
                if (!(w > 0.0f)) continue;
                if (b.frontFacesOnly) {
                    const auto& nl = prim->mesh.normal(TriMesh::VertexHandle(static_cast<int>(v)));
                    glm::vec3 n = normalMatrix * glm::vec3(nl[0], nl[1], nl[2]);
                    glm::vec3 toViewer = view.orthographic ? -dir : eye - p;
                    if (finite3(n) && glm::dot(n, n) > 0.0f && !(glm::dot(n, toViewer) > 0.0f)) continue;
                    glm::vec3 target =
                        view.orthographic ? p - dir * std::max(glm::dot(p - eye, dir), 0.0f) : eye;
                    float eps = 1e-3f * radius + 1e-5f * glm::length(target - p);
                    if (occluder->occluded(p, target, eps)) continue;
                }
                cands.push_back({v, w});
            }
        }
    }

    const int comp = b.channel.component;
    const ControlMap map = b.channel.map;
    std::vector<float> next;
    for (auto& [key, cands] : groups) {
        if (cands.empty()) continue;
        Primitive& prim = *findPrimitive(scene, key.first, key.second);
        // One write per vertex per dab: overlapping mirror copies (and instances) take the larger weight.
        std::sort(cands.begin(), cands.end(), [](const Candidate& l, const Candidate& r) {
            return l.vertex < r.vertex || (l.vertex == r.vertex && l.weight > r.weight);
        });
        cands.erase(std::unique(cands.begin(), cands.end(),
                                [](const Candidate& l, const Candidate& r) { return l.vertex == r.vertex; }),
                    cands.end());
        // New values from the values before this dab (smooth reads neighbours that may change too).
        next.resize(cands.size());
        bool any = false;
        for (size_t i = 0; i < cands.size(); ++i) {
            uint32_t v = cands[i].vertex;
            float current = prim.painted.value(map, v)[comp];
            float mean = current;
            if (b.mode == BrushMode::Smooth) {
                double sum = 0.0;
                int count = 0;
                for (auto nb : prim.mesh.vv_range(TriMesh::VertexHandle(static_cast<int>(v)))) {
                    sum += prim.painted.value(map, static_cast<size_t>(nb.idx()))[comp];
                    ++count;
                }
                if (count > 0) mean = static_cast<float>(sum / count);
            }
            next[i] = brushValue(b, cands[i].weight, current, mean);
            any = any || std::memcmp(&next[i], &current, sizeof(float)) != 0;
        }
        if (!any) continue;
        VertexRange range{key.first, key.second, map, UINT32_MAX, 0};
        for (size_t i = 0; i < cands.size(); ++i) {
            uint32_t v = cands[i].vertex;
            float current = prim.painted.value(map, v)[comp];
            if (std::memcmp(&next[i], &current, sizeof(float)) == 0) continue;
            if (recorder) recorder->touch(prim, key.first, key.second, map, v);
            prim.painted.ensure(map, prim.vertexCount())[v][comp] = next[i];
            range.first = std::min(range.first, v);
            range.last = std::max(range.last, v);
            ++result.written;
        }
        result.changed.push_back(range);
    }
    return result;
}

namespace {
std::vector<PaintTarget> uniquePrimitives(const std::vector<PaintTarget>& prims) {
    std::vector<PaintTarget> out;
    for (const auto& t : prims) {
        bool dup = false;
        for (const auto& o : out) dup = dup || (o.mesh == t.mesh && o.primitive == t.primitive);
        if (!dup) out.push_back(t);
    }
    return out;
}
} // namespace

std::vector<PaintDelta> floodChannel(Scene& scene, const std::vector<PaintTarget>& prims,
                                     ControlChannel channel, float value) {
    std::vector<PaintDelta> out;
    if (!std::isfinite(value)) return out;
    float add = std::clamp(value, -kPaintValueLimit, kPaintValueLimit) * kFloodScale;
    if (add == 0.0f) return out;
    const int comp = channel.component;
    for (const auto& t : uniquePrimitives(prims)) {
        Primitive* prim = findPrimitive(scene, t.mesh, t.primitive);
        if (!prim || prim->vertexCount() == 0) continue;
        PaintDelta d;
        d.mesh = t.mesh;
        d.primitive = t.primitive;
        d.map = channel.map;
        d.allocated = !prim->painted.painted(channel.map);
        auto& values = prim->painted.ensure(channel.map, prim->vertexCount());
        d.vertices.reserve(values.size());
        d.before.reserve(values.size());
        d.after.reserve(values.size());
        for (uint32_t v = 0; v < values.size(); ++v) {
            glm::vec3 before = values[v];
            float r = std::clamp(before[comp] + add, -kPaintValueLimit, kPaintValueLimit);
            if (r == before[comp] && !d.allocated) continue;
            values[v][comp] = r;
            d.vertices.push_back(v);
            d.before.push_back(before);
            d.after.push_back(values[v]);
        }
        if (!d.vertices.empty() || d.allocated) out.push_back(std::move(d));
    }
    return out;
}

std::vector<PaintDelta> resetChannel(Scene& scene, const std::vector<PaintTarget>& prims,
                                     ControlChannel channel) {
    std::vector<PaintDelta> out;
    const int comp = channel.component;
    for (const auto& t : uniquePrimitives(prims)) {
        Primitive* prim = findPrimitive(scene, t.mesh, t.primitive);
        if (!prim || !prim->painted.painted(channel.map)) continue;
        auto& values = prim->painted.ensure(channel.map, prim->vertexCount());
        PaintDelta d;
        d.mesh = t.mesh;
        d.primitive = t.primitive;
        d.map = channel.map;
        for (uint32_t v = 0; v < values.size(); ++v) {
            if (values[v][comp] == 0.0f && !std::signbit(values[v][comp])) continue;
            d.vertices.push_back(v);
            d.before.push_back(values[v]);
            values[v][comp] = 0.0f;
            d.after.push_back(values[v]);
        }
        if (!d.vertices.empty()) out.push_back(std::move(d));
    }
    return out;
}

} // namespace easel
