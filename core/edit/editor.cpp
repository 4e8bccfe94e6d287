#include "edit/editor.h"

#include "edit/commands.h"
#include "io/preset/preset_file.h"
#include "scene/animation.h"
#include "scene/keyframes.h"
#include "style/material_decl.h"
#include "style/style.h"

#include <glm/gtx/matrix_decompose.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace easel {

Editor::Editor(Scene& scene, size_t historyCapBytes) : scene_(scene), history_(historyCapBytes) {}

void Editor::sceneReplaced() {
    if (stroking_) {
        recorder_ = StrokeRecorder();
        stroking_ = false;
    }
    index_.invalidate();
    history_.clear();
    selection_.clear();
    changes_.markStructure();
}

void Editor::setSelection(std::vector<int> nodes) {
    std::erase_if(nodes, [&](int n) { return n < 0 || static_cast<size_t>(n) >= scene_.nodes.size(); });
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    selection_ = std::move(nodes);
}

EditError Editor::selectByName(const std::string& name, bool add) {
    int found = -1;
    for (size_t i = 0; i < scene_.nodes.size() && found < 0; ++i)
        if (scene_.nodes[i].name == name) found = static_cast<int>(i);
    for (size_t i = 0; i < scene_.nodes.size() && found < 0; ++i) {
        int m = scene_.nodes[i].mesh;
        if (m >= 0 && static_cast<size_t>(m) < scene_.meshes.size() &&
            scene_.meshes[static_cast<size_t>(m)].name == name)
            found = static_cast<int>(i);
    }
    if (found < 0) return "no node or mesh named '" + name + "'";
    std::vector<int> sel = add ? selection_ : std::vector<int>{};
    sel.push_back(found);
    setSelection(std::move(sel));
    return std::nullopt;
}

std::vector<PaintTarget> Editor::targetsFor(int hitNode) const {
    std::vector<PaintTarget> out;
    auto addNode = [&](int n) {
        if (n < 0 || static_cast<size_t>(n) >= scene_.nodes.size()) return;
        int m = scene_.nodes[static_cast<size_t>(n)].mesh;
        if (m < 0 || static_cast<size_t>(m) >= scene_.meshes.size()) return;
        for (size_t p = 0; p < scene_.meshes[static_cast<size_t>(m)].primitives.size(); ++p)
            out.push_back({n, m, static_cast<int>(p)});
    };
    if (!selection_.empty())
        for (int n : selection_) addNode(n);
    else
        addNode(hitNode);
    return out;
}

std::vector<PaintTarget> Editor::selectedPrimitives() const {
    return selection_.empty() ? std::vector<PaintTarget>{} : targetsFor(-1);
}

EditError Editor::setBrush(const BrushSettings& b) {
    BrushSettings s = b;
    if (auto e = sanitizeBrush(s)) return e;
    brush = s;
    return std::nullopt;
}

std::optional<SceneHit> Editor::pick(const Ray& ray) {
    HitOptions opt;
    opt.onlyNodes = selection_;
    return hitTest(scene_, index_, ray, opt);
}

void Editor::beginStroke() {
    if (stroking_) endStroke();
    stroking_ = true;
    recorder_ = StrokeRecorder();
    lastPx_.reset();
    carry_ = 0.0f;
}

float Editor::worldRadius(const ViewCamera& camera, const glm::vec3& at) const {
    if (brush.unit == RadiusUnit::World) return brush.radius;
    float depth = -(camera.view * glm::vec4(at, 1.0f)).z;
    return camera.pixelsToWorld(brush.radius, depth);
}

void Editor::markDab(const DabResult& r) {
    for (const auto& range : r.changed) changes_.markPainted(range);
}

DabResult Editor::dabAt(const glm::vec3& centre, float radius, const DabView& view, int hitNode) {
    bool own = !stroking_;
    if (own) beginStroke();
    DabResult r = applyDab(scene_, index_, brush, targetsFor(hitNode), centre, radius, view, &recorder_);
    markDab(r);
    if (own) endStroke();
    return r;
}

DabResult Editor::strokeTo(const ViewCamera& camera, glm::vec2 uv) {
    DabResult total;
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return total;
    bool own = !stroking_;
    if (own) beginStroke();
    const glm::vec2 size(static_cast<float>(std::max(camera.width, 1)),
                         static_cast<float>(std::max(camera.height, 1)));
    const glm::vec2 px = uv * size;
    const DabView view{camera.position(), camera.forward(), camera.orthographic};
    auto dabAtPixel = [&](glm::vec2 p) {
        auto hit = pick(camera.rayThrough(p / size));
        if (!hit) return;
        DabResult r = applyDab(scene_, index_, brush, targetsFor(hit->node), hit->point,
                               worldRadius(camera, hit->point), view, &recorder_);
        markDab(r);
        total.inReach += r.inReach;
        total.written += r.written;
        for (const auto& c : r.changed) total.changed.push_back(c);
    };
    if (!lastPx_) {
        dabAtPixel(px);
    } else {
        // Spacing in pixels: a fraction of the radius (world radii are measured at the previous cursor).
        float radiusPx = brush.radius;
        if (brush.unit == RadiusUnit::World) {
            auto hit = pick(camera.rayThrough(*lastPx_ / size));
            float perPx =
                hit ? camera.pixelsToWorld(1.0f, -(camera.view * glm::vec4(hit->point, 1.0f)).z) : 0.0f;
            radiusPx = perPx > 0.0f ? brush.radius / perPx : 1.0f;
        }
        const float spacing = std::max(kDabSpacing * radiusPx, 1.0f);
        const glm::vec2 seg = px - *lastPx_;
        const float len = glm::length(seg);
        float t = spacing - carry_;
        int guard = 0;
        while (t <= len && guard++ < 100000) {
            dabAtPixel(*lastPx_ + seg * (t / len));
            t += spacing;
        }
        carry_ = len - (t - spacing);
    }
    lastPx_ = px;
    if (own) endStroke();
    return total;
}

bool Editor::endStroke() {
    if (!stroking_) return false;
    stroking_ = false;
    lastPx_.reset();
    auto deltas = recorder_.finish(scene_);
    if (deltas.empty()) return false;
    recordPaint(std::make_unique<PaintCommand>("Paint " + std::string(controlChannelName(brush.channel)),
                                               std::move(deltas)));
    return true;
}

void Editor::cancelStroke() {
    if (!stroking_) return;
    stroking_ = false;
    lastPx_.reset();
    PaintCommand undoIt("cancel", recorder_.finish(scene_));
    undoIt.revert(scene_, changes_);
}

EditError Editor::flood(ControlChannel channel, float value) {
    if (!std::isfinite(value)) return std::string("flood value is not a finite number");
    auto prims = selectedPrimitives();
    if (prims.empty()) return std::string("flood needs a selection");
    auto deltas = floodChannel(scene_, prims, channel, value);
    if (deltas.empty()) return std::nullopt;
    auto cmd = std::make_unique<PaintCommand>("Flood " + std::string(controlChannelName(channel)),
                                              std::move(deltas));
    for (const auto& d : cmd->deltas())
        changes_.markPaintedAll(d.mesh, d.primitive, d.map,
                                scene_.meshes[static_cast<size_t>(d.mesh)]
                                    .primitives[static_cast<size_t>(d.primitive)]
                                    .vertexCount());
    recordPaint(std::move(cmd));
    return std::nullopt;
}

EditError Editor::setVertexValues(int node, ControlChannel channel, const std::vector<uint32_t>& vertices,
                                  const std::vector<float>& values, bool add) {
    if (node < 0 || static_cast<size_t>(node) >= scene_.nodes.size())
        return "no node " + std::to_string(node);
    const Node& n = scene_.nodes[static_cast<size_t>(node)];
    if (n.mesh < 0 || static_cast<size_t>(n.mesh) >= scene_.meshes.size())
        return "node '" + n.name + "' has no mesh to paint";
    if (values.size() != 1 && values.size() != vertices.size())
        return std::to_string(values.size()) + " values for " + std::to_string(vertices.size()) +
               " vertices (give one value, or one per vertex)";
    for (size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i])) return "value " + std::to_string(i) + " is not finite";
    const Mesh& mesh = scene_.meshes[static_cast<size_t>(n.mesh)];
    std::vector<size_t> offsets; // first vertex of each primitive
    size_t total = 0;
    for (const Primitive& p : mesh.primitives) offsets.push_back(total), total += p.vertexCount();
    // New values per primitive, vertex by vertex, starting from the current ones.
    std::vector<std::map<uint32_t, glm::vec3>> next(mesh.primitives.size());
    for (size_t i = 0; i < vertices.size(); ++i) {
        const uint32_t v = vertices[i];
        if (v >= total)
            return "vertex " + std::to_string(v) + " is outside the mesh of '" + n.name + "' (" +
                   std::to_string(total) + " vertices)";
        const size_t p =
            static_cast<size_t>(std::upper_bound(offsets.begin(), offsets.end(), v) - offsets.begin()) - 1;
        const uint32_t local = v - static_cast<uint32_t>(offsets[p]);
        auto it = next[p].find(local);
        if (it == next[p].end())
            it = next[p].emplace(local, mesh.primitives[p].painted.value(channel.map, local)).first;
        const float x = values.size() == 1 ? values[0] : values[i];
        float& c = it->second[channel.component];
        c = std::clamp(add ? c + x : x, -kPaintValueLimit, kPaintValueLimit);
    }
    std::vector<PaintDelta> deltas;
    for (size_t p = 0; p < next.size(); ++p) {
        const Primitive& prim = mesh.primitives[p];
        PaintDelta d;
        d.mesh = n.mesh;
        d.primitive = static_cast<int>(p);
        d.map = channel.map;
        d.allocated = !prim.painted.painted(channel.map);
        for (const auto& [v, after] : next[p]) {
            const glm::vec3 before = prim.painted.value(channel.map, v);
            if (before == after) continue;
            d.vertices.push_back(v);
            d.before.push_back(before);
            d.after.push_back(after);
        }
        if (!d.vertices.empty()) deltas.push_back(std::move(d));
    }
    if (deltas.empty()) return std::nullopt;
    auto cmd = std::make_unique<PaintCommand>("Paint " + std::string(controlChannelName(channel)),
                                              std::move(deltas));
    cmd->apply(scene_, changes_);
    recordPaint(std::move(cmd));
    return std::nullopt;
}

std::vector<Editor::UnkeyedPaint> Editor::keyedMapsOf(const std::vector<PaintDelta>& deltas) const {
    std::vector<UnkeyedPaint> out;
    for (const PaintDelta& d : deltas) {
        const Primitive& prim =
            scene_.meshes[static_cast<size_t>(d.mesh)].primitives[static_cast<size_t>(d.primitive)];
        if (prim.keys.maps[static_cast<size_t>(d.map)].empty()) continue;
        UnkeyedPaint u{d.mesh, d.primitive, d.map};
        if (std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);
    }
    return out;
}

void Editor::noteUnkeyed(const Command& undoneOrRedone) {
    // Paint on keyed maps put back or taken away by undo or redo (auto-key's steps carry their keys) is
    // again paint the keys do not hold: the next frame change replaces it, so it is reported.
    const auto* paint = dynamic_cast<const PaintCommand*>(&undoneOrRedone);
    if (!paint) return;
    for (const UnkeyedPaint& u : keyedMapsOf(paint->deltas()))
        if (std::find(unkeyed_.begin(), unkeyed_.end(), u) == unkeyed_.end()) unkeyed_.push_back(u);
}

void Editor::recordPaint(std::unique_ptr<PaintCommand> cmd) {
    // The paint is in the scene already. Maps that have keys lose an unkeyed change at the next frame
    // change: auto-key keys them at the current time in the same step, or the change is reported.
    const std::vector<UnkeyedPaint> keyed = keyedMapsOf(cmd->deltas());
    if (keyed.empty()) {
        history_.record(std::move(cmd));
        return;
    }
    if (!autoKey) {
        for (const UnkeyedPaint& u : keyed)
            if (std::find(unkeyed_.begin(), unkeyed_.end(), u) == unkeyed_.end()) unkeyed_.push_back(u);
        history_.record(std::move(cmd));
        return;
    }
    const double t = scene_.timeline.time;
    auto all = std::make_unique<CompositeCommand>(cmd->label() + " (auto-key)");
    all->add(std::move(cmd));
    for (const UnkeyedPaint& u : keyed) {
        const Primitive& prim =
            scene_.meshes[static_cast<size_t>(u.mesh)].primitives[static_cast<size_t>(u.primitive)];
        const auto& keys = prim.keys.maps[static_cast<size_t>(u.map)];
        std::optional<PaintKey> before;
        Interpolation interp = Interpolation::Linear;
        if (auto i = findPaintKey(keys, t)) before = keys[*i], interp = keys[*i].interpolation;
        auto key = std::make_unique<PaintKeyCommand>(u.mesh, u.primitive, u.map, t, std::move(before),
                                                     makePaintKey(prim, u.map, t, interp));
        key->apply(scene_, changes_);
        all->add(std::move(key));
    }
    history_.record(std::move(all));
}

EditError Editor::reset(ControlChannel channel) {
    auto prims = selectedPrimitives();
    if (prims.empty()) return std::string("reset needs a selection");
    auto deltas = resetChannel(scene_, prims, channel);
    if (deltas.empty()) return std::nullopt;
    auto cmd = std::make_unique<PaintCommand>("Reset " + std::string(controlChannelName(channel)),
                                              std::move(deltas));
    for (const auto& d : cmd->deltas()) changes_.markPainted(d.range());
    recordPaint(std::move(cmd));
    return std::nullopt;
}

EditError Editor::setStylization(const Stylization& s, const std::string& label) {
    if (!findStyle(s.style)) return "unknown style '" + s.style + "'";
    if (s.style == scene_.stylization.style && s.params == scene_.stylization.params &&
        s.controls == scene_.stylization.controls)
        return std::nullopt;
    history_.execute(std::make_unique<StylizationCommand>(label, scene_.stylization, s), scene_, changes_);
    return std::nullopt;
}

EditError Editor::setStyle(const std::string& style) {
    Stylization s = scene_.stylization;
    s.style = style;
    return setStylization(s, "Style " + style);
}

namespace {
EditError validated(const ParamDecl& decl, ParamValue& value, std::string* warning) {
    bool clamped = false;
    if (auto e = validateParam(decl, value, clamped)) return e;
    if (clamped && warning) *warning = "parameter '" + decl.name + "' was clamped to its range";
    return std::nullopt;
}

void putValue(ParamValues& values, const ParamDecl& decl, const ParamValue& value) {
    if (value == decl.defaultValue)
        values.erase(decl.name);
    else
        values[decl.name] = value;
}
} // namespace

EditError Editor::setParam(const std::string& name, ParamValue value, std::string* warning) {
    const StyleDecl* style = findStyle(scene_.stylization.style);
    if (!style) return "unknown style '" + scene_.stylization.style + "'";
    const ParamDecl* decl = findParam(*style, name);
    if (!decl) return "style '" + style->name + "' has no parameter '" + name + "'";
    if (auto e = validated(*decl, value, warning)) return e;
    Stylization s = scene_.stylization;
    putValue(s.params, *decl, value);
    return setStylization(s, "Set " + name);
}

EditError Editor::applyStylePreset(const StylePreset& preset, std::vector<std::string>* warnings) {
    Stylization s = scene_.stylization;
    try {
        auto w = easel::applyStylePreset(preset, s);
        if (warnings) warnings->insert(warnings->end(), w.begin(), w.end());
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    return setStylization(s, "Preset " + preset.name);
}

EditError Editor::setMaterial(int index, const Material& m, const std::string& label) {
    if (index < 0 || static_cast<size_t>(index) >= scene_.materials.size())
        return "no material " + std::to_string(index);
    const Material& before = scene_.materials[static_cast<size_t>(index)];
    if (before == m) return std::nullopt;
    history_.execute(std::make_unique<MaterialCommand>(label, index, before, m), scene_, changes_);
    return std::nullopt;
}

EditError Editor::setMaterialParam(int index, const std::string& name, ParamValue value,
                                   std::string* warning) {
    if (index < 0 || static_cast<size_t>(index) >= scene_.materials.size())
        return "no material " + std::to_string(index);
    Material m = scene_.materials[static_cast<size_t>(index)];
    const ParamDecl* decl = materialParams(m.kind).find(name);
    if (!decl) return "material " + std::to_string(index) + " has no attribute '" + name + "'";
    if (auto e = validated(*decl, value, warning)) return e;
    putValue(m.painterly, *decl, value);
    return setMaterial(index, m, "Set " + name);
}

namespace {
bool finiteTransform(const Transform& t) {
    auto f = [](float x) { return std::isfinite(x); };
    for (int i = 0; i < 3; ++i)
        if (!f(t.translation[i]) || !f(t.scale[i])) return false;
    for (int i = 0; i < 4; ++i)
        if (!f(t.rotation[i])) return false;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!f(t.matrix[c][r])) return false;
    return true;
}
} // namespace

EditError Editor::setTransform(int node, const Transform& t) {
    if (node < 0 || static_cast<size_t>(node) >= scene_.nodes.size())
        return "no node " + std::to_string(node);
    if (!finiteTransform(t)) return std::string("transform has a non-finite component");
    const Node& n = scene_.nodes[static_cast<size_t>(node)];
    history_.execute(std::make_unique<NodeCommand>("Transform " + n.name, node,
                                                   NodeCommand::State{n.transform, n.visible},
                                                   NodeCommand::State{t, n.visible}),
                     scene_, changes_);
    return std::nullopt;
}

EditError Editor::setViewBookmarks(std::vector<Scene::ViewBookmark> marks, const std::string& label) {
    for (const auto& m : marks)
        if (m.name.empty()) return std::string("a bookmark needs a name");
    history_.execute(std::make_unique<BookmarksCommand>(label, scene_.viewBookmarks, std::move(marks)),
                     scene_, changes_);
    return std::nullopt;
}

EditError Editor::setTransforms(const std::vector<std::pair<int, Transform>>& edits,
                                const std::string& label) {
    if (edits.empty()) return std::nullopt;
    for (const auto& [node, t] : edits) {
        if (node < 0 || static_cast<size_t>(node) >= scene_.nodes.size())
            return "no node " + std::to_string(node);
        if (!finiteTransform(t)) return std::string("transform has a non-finite component");
    }
    const std::string name = edits.size() == 1 ? scene_.nodes[static_cast<size_t>(edits.front().first)].name
                                               : std::to_string(edits.size()) + " objects";
    auto cmd = std::make_unique<CompositeCommand>(label + " " + name);
    for (const auto& [node, t] : edits) {
        const Node& n = scene_.nodes[static_cast<size_t>(node)];
        cmd->add(std::make_unique<NodeCommand>(label + " " + n.name, node,
                                               NodeCommand::State{n.transform, n.visible},
                                               NodeCommand::State{t, n.visible}));
    }
    history_.execute(std::move(cmd), scene_, changes_);
    return std::nullopt;
}

EditError Editor::setVisible(int node, bool visible) {
    if (node < 0 || static_cast<size_t>(node) >= scene_.nodes.size())
        return "no node " + std::to_string(node);
    const Node& n = scene_.nodes[static_cast<size_t>(node)];
    if (n.visible == visible) return std::nullopt;
    history_.execute(std::make_unique<NodeCommand>(visible ? "Show " + n.name : "Hide " + n.name, node,
                                                   NodeCommand::State{n.transform, n.visible},
                                                   NodeCommand::State{n.transform, visible}),
                     scene_, changes_);
    return std::nullopt;
}

EditError Editor::deleteNodes(const std::vector<int>& nodes) {
    const size_t count = scene_.nodes.size();
    std::vector<bool> gone(count, false);
    std::vector<int> stack;
    for (int n : nodes) {
        if (n < 0 || static_cast<size_t>(n) >= count) return "no node " + std::to_string(n);
        stack.push_back(n);
    }
    if (stack.empty()) return std::string("nothing selected to delete");
    while (!stack.empty()) {
        int n = stack.back();
        stack.pop_back();
        if (gone[static_cast<size_t>(n)]) continue;
        gone[static_cast<size_t>(n)] = true;
        for (int c : scene_.nodes[static_cast<size_t>(n)].children)
            if (c >= 0 && static_cast<size_t>(c) < count) stack.push_back(c);
    }
    std::vector<int> remap(count, -1);
    NodeTreeCommand::Tree after;
    for (size_t i = 0; i < count; ++i)
        if (!gone[i]) remap[i] = static_cast<int>(after.nodes.size()), after.nodes.push_back(scene_.nodes[i]);
    auto keep = [&](std::vector<int>& list) {
        std::vector<int> out;
        for (int i : list)
            if (i >= 0 && static_cast<size_t>(i) < count && remap[static_cast<size_t>(i)] >= 0)
                out.push_back(remap[static_cast<size_t>(i)]);
        list = std::move(out);
    };
    for (auto& n : after.nodes) keep(n.children);
    after.roots = scene_.roots;
    keep(after.roots);
    // Animation channels follow their nodes; those of deleted nodes go (their samplers stay, unused).
    after.animations = scene_.animations;
    for (auto& a : after.animations) {
        std::erase_if(a.channels, [&](const AnimationChannel& c) {
            return c.node < 0 || static_cast<size_t>(c.node) >= count ||
                   remap[static_cast<size_t>(c.node)] < 0;
        });
        for (auto& c : a.channels) c.node = remap[static_cast<size_t>(c.node)];
    }
    // Skin joints follow their nodes; a deleted joint becomes -1 (scene/deform.h gives it the identity).
    after.skins = scene_.skins;
    auto renumber = [&](int& n) {
        n = n >= 0 && static_cast<size_t>(n) < count ? remap[static_cast<size_t>(n)] : -1;
    };
    for (auto& skin : after.skins) {
        for (int& j : skin.joints) renumber(j);
        if (skin.skeleton >= 0) renumber(skin.skeleton);
    }
    const size_t removed = count - after.nodes.size();
    std::string label = removed == 1 ? "Delete " + scene_.nodes[static_cast<size_t>(nodes.front())].name
                                     : "Delete " + std::to_string(removed) + " nodes";
    auto command = std::make_unique<NodeTreeCommand>(
        label, NodeTreeCommand::Tree{scene_.nodes, scene_.roots, scene_.animations, scene_.skins},
        std::move(after));
    command->setSelectionBefore(nodes);
    selection_.clear();
    history_.execute(std::move(command), scene_, changes_);
    return std::nullopt;
}

namespace {

// A root node's transform for world matrix `m`: translation, rotation and scale (what the transform fields
// and handles edit) when they give `m` back to 1e-5 of its size; else the matrix itself (a shear).
Transform worldPlacement(const glm::mat4& m) {
    Transform t;
    glm::vec3 skew;
    glm::vec4 perspective;
    glm::quat q;
    if (glm::decompose(m, t.scale, q, t.translation, skew, perspective)) {
        t.rotation = glm::normalize(q);
        const glm::mat4 back = t.local();
        float err = 0.0f, size = 1e-30f;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                err = std::max(err, std::abs(back[i][j] - m[i][j])), size = std::max(size, std::abs(m[i][j]));
        if (std::isfinite(err) && err <= 1e-5f * size) return t;
    }
    Transform exact;
    exact.useMatrix = true;
    exact.matrix = m;
    return exact;
}

} // namespace

EditError Editor::duplicateNodes(const std::vector<int>& nodes) {
    auto world = scene_.worldMatrices();
    auto composite = std::make_unique<CompositeCommand>("Duplicate");
    std::vector<int> copies;
    int next = static_cast<int>(scene_.nodes.size());
    for (int n : nodes) {
        if (n < 0 || static_cast<size_t>(n) >= scene_.nodes.size()) return "no node " + std::to_string(n);
        const Node& src = scene_.nodes[static_cast<size_t>(n)];
        if (src.mesh < 0 || static_cast<size_t>(src.mesh) >= scene_.meshes.size()) continue;
        Node copy;
        copy.name = src.name + " copy";
        copy.visible = src.visible;
        copy.transform = worldPlacement(world[static_cast<size_t>(n)]);
        composite->add(std::make_unique<AddNodeCommand>(
            "Duplicate " + src.name, copy, scene_.meshes[static_cast<size_t>(src.mesh)], std::nullopt));
        copies.push_back(next++);
    }
    if (copies.empty()) return std::string("nothing to duplicate (select nodes with geometry)");
    history_.execute(std::move(composite), scene_, changes_);
    setSelection(copies);
    return std::nullopt;
}

EditError Editor::setTimeline(int firstFrame, int lastFrame, double fps) {
    constexpr int kFrameLimit = 10'000'000;
    if (!std::isfinite(fps) || fps <= 0.0 || fps > 1000.0)
        return "fps " + std::to_string(fps) + " is outside (0, 1000]";
    if (std::abs(firstFrame) > kFrameLimit || std::abs(lastFrame) > kFrameLimit)
        return std::string("frame numbers are limited to +-10,000,000");
    if (lastFrame < firstFrame)
        return "the last frame (" + std::to_string(lastFrame) + ") is before the first (" +
               std::to_string(firstFrame) + ")";
    Timeline after = scene_.timeline;
    after.firstFrame = firstFrame;
    after.lastFrame = lastFrame;
    after.fps = fps;
    const Timeline& before = scene_.timeline;
    if (before.firstFrame == firstFrame && before.lastFrame == lastFrame && before.fps == fps)
        return std::nullopt;
    history_.execute(std::make_unique<TimelineCommand>(before, after), scene_, changes_);
    return std::nullopt;
}

int Editor::addCameraFromView(const ViewCamera& view, const std::string& name) {
    std::string unique = name.empty() ? std::string("Camera") : name;
    auto taken = [&](const std::string& n) {
        for (const Node& node : scene_.nodes)
            if (node.name == n) return true;
        return false;
    };
    for (int k = 2; taken(unique); ++k)
        unique = (name.empty() ? std::string("Camera") : name) + " " + std::to_string(k);
    Camera cam;
    cam.name = unique;
    cam.orthographic = view.orthographic;
    cam.yfov = view.yfov;
    cam.aspectRatio = static_cast<float>(view.width) / static_cast<float>(std::max(view.height, 1));
    cam.znear = view.znear;
    cam.zfar = view.zfar;
    cam.ymag = view.orthoHeight * 0.5f;
    cam.xmag = cam.ymag * cam.aspectRatio;
    // The camera's world placement: the inverse of the view (a rigid motion), as translation and rotation.
    const glm::mat4 world = glm::inverse(view.view);
    Node node;
    node.name = unique;
    node.transform.translation = glm::vec3(world[3]);
    node.transform.rotation = glm::normalize(glm::quat_cast(glm::mat3(world)));
    history_.execute(std::make_unique<AddCameraCommand>(std::move(node), std::move(cam)), scene_, changes_);
    return static_cast<int>(scene_.nodes.size()) - 1;
}

int Editor::addProxy(const std::string& name, Primitive geometry, const Transform& transform,
                     Material material) {
    material.kind = MaterialKind::Proxy;
    if (material.name.empty()) material.name = name;
    Node node;
    node.name = name;
    node.transform = transform;
    Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(std::move(geometry));
    history_.execute(std::make_unique<AddNodeCommand>("Add proxy " + name, std::move(node), std::move(mesh),
                                                      std::move(material)),
                     scene_, changes_);
    return static_cast<int>(scene_.nodes.size()) - 1;
}

EditError Editor::setPaintKeys(std::optional<ControlMap> map, Interpolation interp) {
    auto prims = selectedPrimitives();
    if (prims.empty()) return std::string("keying paint needs a selection");
    const double t = scene_.timeline.time;
    auto cmd = std::make_unique<CompositeCommand>("Set paint key");
    std::vector<std::pair<int, int>> done;
    for (const auto& p : prims) {
        if (std::find(done.begin(), done.end(), std::make_pair(p.mesh, p.primitive)) != done.end()) continue;
        done.push_back({p.mesh, p.primitive});
        const Primitive& prim =
            scene_.meshes[static_cast<size_t>(p.mesh)].primitives[static_cast<size_t>(p.primitive)];
        std::vector<ControlMap> maps;
        if (map) {
            maps.push_back(*map);
        } else {
            for (int m = 0; m < kControlMapCount; ++m)
                if (prim.painted.painted(static_cast<ControlMap>(m)) ||
                    !prim.keys.maps[static_cast<size_t>(m)].empty())
                    maps.push_back(static_cast<ControlMap>(m));
            if (maps.empty()) maps.push_back(brush.channel.map);
        }
        for (ControlMap m : maps) {
            const auto& keys = prim.keys.maps[static_cast<size_t>(m)];
            std::optional<PaintKey> before;
            if (auto i = findPaintKey(keys, t)) before = keys[*i];
            cmd->add(std::make_unique<PaintKeyCommand>(p.mesh, p.primitive, m, t, std::move(before),
                                                       makePaintKey(prim, m, t, interp)));
        }
    }
    history_.execute(std::move(cmd), scene_, changes_);
    std::erase_if(unkeyed_, [&](const UnkeyedPaint& u) {
        return std::find(done.begin(), done.end(), std::make_pair(u.mesh, u.primitive)) != done.end() &&
               (!map || *map == u.map);
    });
    return std::nullopt;
}

EditError Editor::deletePaintKeys(std::optional<ControlMap> map) {
    auto prims = selectedPrimitives();
    if (prims.empty()) return std::string("deleting paint keys needs a selection");
    const double t = scene_.timeline.time;
    auto cmd = std::make_unique<CompositeCommand>("Delete paint key");
    for (const auto& p : prims) {
        const Primitive& prim =
            scene_.meshes[static_cast<size_t>(p.mesh)].primitives[static_cast<size_t>(p.primitive)];
        for (int m = 0; m < kControlMapCount; ++m) {
            if (map && static_cast<int>(*map) != m) continue;
            const auto& keys = prim.keys.maps[static_cast<size_t>(m)];
            if (auto i = findPaintKey(keys, t))
                cmd->add(std::make_unique<PaintKeyCommand>(p.mesh, p.primitive, static_cast<ControlMap>(m), t,
                                                           keys[*i], std::nullopt));
        }
    }
    if (cmd->empty()) return "no paint key at time " + std::to_string(t);
    history_.execute(std::move(cmd), scene_, changes_);
    return std::nullopt;
}

EditError Editor::setParamKey(const std::string& target, const std::string& name,
                              std::optional<ParamValue> value, Interpolation interp) {
    ParamValues* values = paramTarget(scene_, target);
    if (!values) return "unknown key target '" + target + "' (expected \"style\" or \"material:<index>\")";
    const ParamDecl* decl = nullptr;
    if (target == "style") {
        const StyleDecl* style = findStyle(scene_.stylization.style);
        if (style) decl = findParam(*style, name);
    } else {
        int i = std::stoi(target.substr(9));
        decl = materialParams(scene_.materials[static_cast<size_t>(i)].kind).find(name);
    }
    if (!decl) return "'" + target + "' has no parameter '" + name + "'";
    ParamValue v = decl->defaultValue;
    if (value) {
        v = *value;
    } else if (auto it = values->find(name); it != values->end()) {
        v = it->second;
    }
    if (auto e = validated(*decl, v, nullptr)) return e;
    std::vector<ParamTrack> tracks = scene_.paramTracks;
    std::optional<ParamTrack> before;
    if (ParamTrack* t = findParamTrack(tracks, target, name)) before = *t;
    easel::setParamKey(tracks, target, name, ParamKey{scene_.timeline.time, v, interp});
    history_.execute(std::make_unique<ParamTrackCommand>("Key " + name, target, name, before,
                                                         *findParamTrack(tracks, target, name)),
                     scene_, changes_);
    return std::nullopt;
}

EditError Editor::deleteParamKey(const std::string& target, const std::string& name) {
    std::vector<ParamTrack> tracks = scene_.paramTracks;
    ParamTrack* t = findParamTrack(tracks, target, name);
    if (!t) return "'" + name + "' on '" + target + "' has no keys";
    ParamTrack before = *t;
    if (!easel::deleteParamKey(tracks, target, name, scene_.timeline.time))
        return "'" + name + "' has no key at time " + std::to_string(scene_.timeline.time);
    std::optional<ParamTrack> after;
    if (ParamTrack* a = findParamTrack(tracks, target, name)) after = *a;
    history_.execute(std::make_unique<ParamTrackCommand>("Delete key " + name, target, name, before, after),
                     scene_, changes_);
    return std::nullopt;
}

void Editor::setTime(double seconds) {
    if (!std::isfinite(seconds)) return;
    if (seconds != scene_.timeline.time && !unkeyed_.empty()) // the keys' values replace the unkeyed paint
        lostUnkeyed_ = unkeyed_.size(), unkeyed_.clear();
    scene_.timeline.time = seconds;
    changes_.markTime();
    evaluateKeys();
}

void Editor::setFrame(double frame) {
    double fps = scene_.timeline.fps > 0.0 ? scene_.timeline.fps : 24.0;
    setTime(frame / fps);
}

void Editor::evaluateKeys() {
    const double t = scene_.timeline.time;
    for (size_t m = 0; m < scene_.meshes.size(); ++m)
        for (size_t p = 0; p < scene_.meshes[m].primitives.size(); ++p) {
            Primitive& prim = scene_.meshes[m].primitives[p];
            if (prim.keys.empty()) continue;
            auto ranges = evaluatePaintKeys(prim, t);
            for (int c = 0; c < kControlMapCount; ++c)
                if (ranges[static_cast<size_t>(c)].changed)
                    changes_.markPainted({static_cast<int>(m), static_cast<int>(p),
                                          static_cast<ControlMap>(c), ranges[static_cast<size_t>(c)].first,
                                          ranges[static_cast<size_t>(c)].last});
        }
    auto r = evaluateParamTracks(scene_, t);
    if (r.stylization) changes_.markStylization();
    for (int mi : r.materials) changes_.markMaterial(mi);
    // The scene's own glTF animations (node TRS, morph weights, skin poses), as `easel render` plays them,
    // so the viewport at any time is the final render's frame.
    if (applyAnimations(scene_, t)) changes_.markTransforms();
}

bool Editor::undo() {
    if (stroking_) endStroke();
    bool done = history_.undo(scene_, changes_);
    if (const Command* c = done ? history_.nextRedo() : nullptr) noteUnkeyed(*c);
    if (const Command* c = done ? history_.nextRedo() : nullptr; c && c->selectionBefore())
        setSelection(*c->selectionBefore()); // an undone delete selects its nodes again
    else if (changes_.structure)
        setSelection(selection_); // nodes may have gone: keep only those that exist
    return done;
}

bool Editor::redo() {
    if (stroking_) endStroke();
    const Command* next = history_.nextRedo();
    bool done = history_.redo(scene_, changes_);
    if (done && next) noteUnkeyed(*next);
    if (done && next && next->selectionBefore())
        setSelection({}); // a redone delete removes the nodes it selected again
    else if (changes_.structure)
        setSelection(selection_);
    return done;
}

} // namespace easel
