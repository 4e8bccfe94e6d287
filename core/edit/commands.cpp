#include "edit/commands.h"

#include "scene/keyframes.h"

namespace easel {

namespace {
Primitive* primitiveAt(Scene& scene, int mesh, int primitive) {
    if (mesh < 0 || static_cast<size_t>(mesh) >= scene.meshes.size()) return nullptr;
    auto& prims = scene.meshes[static_cast<size_t>(mesh)].primitives;
    if (primitive < 0 || static_cast<size_t>(primitive) >= prims.size()) return nullptr;
    return &prims[static_cast<size_t>(primitive)];
}

void markDelta(Scene& scene, SceneChanges& changes, const PaintDelta& d) {
    Primitive* prim = primitiveAt(scene, d.mesh, d.primitive);
    if (!prim) return;
    if (d.allocated || d.vertices.empty())
        changes.markPaintedAll(d.mesh, d.primitive, d.map, prim->vertexCount());
    else
        changes.markPainted(d.range());
}

size_t keyBytes(const PaintKey& k) {
    return sizeof(PaintKey) + k.vertices.capacity() * sizeof(uint32_t) +
           k.values.capacity() * sizeof(glm::vec3);
}
} // namespace

size_t paramValuesBytes(const ParamValues& values) {
    size_t n = 0;
    for (const auto& [k, v] : values) {
        n += 64 + k.capacity() + sizeof(ParamValue);
        if (std::holds_alternative<std::string>(v)) n += std::get<std::string>(v).capacity();
    }
    return n;
}

void PaintCommand::apply(Scene& scene, SceneChanges& changes) {
    for (const auto& d : deltas_) {
        d.apply(scene);
        markDelta(scene, changes, d);
    }
}

void PaintCommand::revert(Scene& scene, SceneChanges& changes) {
    for (auto it = deltas_.rbegin(); it != deltas_.rend(); ++it) {
        it->revert(scene);
        markDelta(scene, changes, *it);
    }
}

size_t PaintCommand::bytes() const {
    size_t n = sizeof(*this) + label_.capacity();
    for (const auto& d : deltas_) n += d.bytes();
    return n;
}

void StylizationCommand::put(Scene& scene, SceneChanges& changes, const Stylization& s) {
    scene.stylization = s;
    changes.markStylization();
}

size_t StylizationCommand::bytes() const {
    return sizeof(*this) + label_.capacity() + paramValuesBytes(before_.params) +
           paramValuesBytes(after_.params);
}

void MaterialCommand::put(Scene& scene, SceneChanges& changes, const Material& m) {
    if (index_ < 0 || static_cast<size_t>(index_) >= scene.materials.size()) return;
    scene.materials[static_cast<size_t>(index_)] = m;
    changes.markMaterial(index_);
}

size_t MaterialCommand::bytes() const {
    return sizeof(*this) + label_.capacity() + paramValuesBytes(before_.painterly) +
           paramValuesBytes(after_.painterly);
}

void NodeCommand::put(Scene& scene, SceneChanges& changes, const State& state) {
    if (node_ < 0 || static_cast<size_t>(node_) >= scene.nodes.size()) return;
    auto& n = scene.nodes[static_cast<size_t>(node_)];
    n.transform = state.transform;
    n.visible = state.visible;
    changes.markTransforms();
}

void PaintKeyCommand::put(Scene& scene, SceneChanges& changes, const std::optional<PaintKey>& key) {
    Primitive* prim = primitiveAt(scene, mesh_, primitive_);
    if (!prim) return;
    auto& keys = prim->keys.maps[static_cast<size_t>(map_)];
    if (key) {
        insertPaintKey(keys, *key);
    } else if (auto i = findPaintKey(keys, time_)) {
        keys.erase(keys.begin() + static_cast<std::ptrdiff_t>(*i));
    }
    changes.markKeys();
}

size_t PaintKeyCommand::bytes() const {
    return sizeof(*this) + (before_ ? keyBytes(*before_) : 0) + (after_ ? keyBytes(*after_) : 0);
}

void ParamTrackCommand::put(Scene& scene, SceneChanges& changes, const std::optional<ParamTrack>& track) {
    auto& tracks = scene.paramTracks;
    ParamTrack* t = findParamTrack(tracks, target_, param_);
    if (track) {
        if (t)
            *t = *track;
        else
            tracks.push_back(*track);
    } else if (t) {
        tracks.erase(tracks.begin() + (t - tracks.data()));
    }
    changes.markKeys();
}

size_t ParamTrackCommand::bytes() const {
    size_t n = sizeof(*this) + label_.capacity() + target_.capacity() + param_.capacity();
    for (const auto* t : {&before_, &after_})
        if (*t) n += (*t)->keys.capacity() * sizeof(ParamKey);
    return n;
}

void AddNodeCommand::apply(Scene& scene, SceneChanges& changes) {
    Mesh mesh = mesh_;
    if (material_) {
        scene.materials.push_back(*material_);
        int mi = static_cast<int>(scene.materials.size()) - 1;
        for (auto& p : mesh.primitives) p.material = mi;
    }
    scene.meshes.push_back(std::move(mesh));
    Node node = node_;
    node.mesh = static_cast<int>(scene.meshes.size()) - 1;
    scene.nodes.push_back(std::move(node));
    scene.roots.push_back(static_cast<int>(scene.nodes.size()) - 1);
    changes.markStructure();
}

void AddNodeCommand::revert(Scene& scene, SceneChanges& changes) {
    int ni = static_cast<int>(scene.nodes.size()) - 1;
    if (ni < 0) return;
    std::erase(scene.roots, ni);
    scene.nodes.pop_back();
    if (!scene.meshes.empty()) scene.meshes.pop_back();
    if (material_ && !scene.materials.empty()) scene.materials.pop_back();
    changes.markStructure();
}

size_t AddNodeCommand::bytes() const {
    size_t n = sizeof(*this) + label_.capacity();
    for (const auto& p : mesh_.primitives)
        n += p.vertexCount() * 64 + p.triangleCount() * 48 + p.painted.bytes() + p.keys.bytes();
    return n;
}

void AddCameraCommand::apply(Scene& scene, SceneChanges& changes) {
    scene.cameras.push_back(camera_);
    Node node = node_;
    node.camera = static_cast<int>(scene.cameras.size()) - 1;
    scene.nodes.push_back(std::move(node));
    scene.roots.push_back(static_cast<int>(scene.nodes.size()) - 1);
    changes.markStructure();
}

void AddCameraCommand::revert(Scene& scene, SceneChanges& changes) {
    const int ni = static_cast<int>(scene.nodes.size()) - 1;
    if (ni < 0) return;
    std::erase(scene.roots, ni);
    scene.nodes.pop_back();
    if (!scene.cameras.empty()) scene.cameras.pop_back();
    changes.markStructure();
}

void NodeTreeCommand::put(Scene& scene, SceneChanges& changes, const Tree& tree) {
    scene.nodes = tree.nodes;
    scene.roots = tree.roots;
    scene.animations = tree.animations;
    scene.skins = tree.skins;
    changes.markStructure();
}

size_t NodeTreeCommand::bytes() const {
    size_t n = sizeof(*this) + label_.capacity();
    for (const Tree* t : {&before_, &after_}) {
        n += t->roots.capacity() * sizeof(int);
        for (const auto& node : t->nodes)
            n += sizeof(Node) + node.name.capacity() + node.children.capacity() * sizeof(int);
    }
    return n;
}

namespace {
void putTimeline(Scene& scene, SceneChanges& changes, const Timeline& t) {
    const double time = scene.timeline.time;
    scene.timeline = t;
    scene.timeline.time = time;
    changes.markKeys(); // the timeline panel redraws its range
}
} // namespace

void TimelineCommand::put(Scene& scene, SceneChanges& changes, const Timeline& t) {
    putTimeline(scene, changes, t);
}

void CompositeCommand::apply(Scene& scene, SceneChanges& changes) {
    for (auto& c : parts_) c->apply(scene, changes);
}

void CompositeCommand::revert(Scene& scene, SceneChanges& changes) {
    for (auto it = parts_.rbegin(); it != parts_.rend(); ++it) (*it)->revert(scene, changes);
}

size_t CompositeCommand::bytes() const {
    size_t n = sizeof(*this) + label_.capacity();
    for (const auto& c : parts_) n += c->bytes();
    return n;
}

} // namespace easel
