// The model as the Python bindings see it (scene_model.h): views, value conversions, and presets,
// painting, keys and parameters through the scene's Editor.
#include "scene_model.h"

#include "edit/commands.h"
#include "io/preset/preset_file.h"
#include "io/scene_io.h"
#include "scene/animation.h"
#include "scene/keyframes.h"
#include "scene/message.h"
#include "style/material_decl.h"
#include "style/preset.h"
#include "style/style.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace easel::py {

// The node's transform as translation, rotation and scale (a matrix is decomposed), for editing one of them.
Transform trsOf(Transform t) {
    if (t.useMatrix) {
        glm::vec3 skew;
        glm::vec4 persp;
        glm::decompose(t.matrix, t.scale, t.rotation, t.translation, skew, persp);
        t.useMatrix = false;
    }
    return t;
}

// ---- views -------------------------------------------------------------------------------------------

// ---- helpers -----------------------------------------------------------------------------------------

const StyleDecl& activeStyle(const Scene& scene) {
    const StyleDecl* style = findStyle(scene.stylization.style);
    if (!style)
        fail("the scene's style '" + quoteExcerpt(scene.stylization.style) +
             "' is not known to this build (known: " + knownStyles() + "); choose one with scene.style");
    return *style;
}

const ParamDecl& styleDecl(const Scene& scene, const std::string& name) {
    const StyleDecl& style = activeStyle(scene);
    const ParamDecl* decl = findParam(style, name);
    if (!decl) failName("style '" + style.name + "' has no parameter '" + name + "'");
    return *decl;
}

const ParamDecl& materialDecl(const Material& m, int index, const std::string& name) {
    const ParamDecl* decl = materialParams(m.kind).find(name);
    if (!decl) failName("material " + std::to_string(index) + " has no attribute '" + name + "'");
    return *decl;
}

pyb::object valueOr(const ParamValues& values, const ParamDecl& decl) {
    auto it = values.find(decl.name);
    return fromParamValue(decl, it == values.end() ? decl.defaultValue : it->second);
}

pyb::tuple vec3(const glm::vec3& v) {
    return pyb::make_tuple(v.x, v.y, v.z);
}

glm::vec3 toVec3(const pyb::handle& h, const char* what) {
    std::vector<double> v;
    try {
        v = h.cast<std::vector<double>>();
    } catch (const pyb::cast_error&) {
        failType(std::string(what) + " must be three numbers (x, y, z)");
    }
    if (v.size() != 3) failType(std::string(what) + " must be three numbers (x, y, z)");
    glm::vec3 out(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
    if (!std::isfinite(out.x + out.y + out.z)) failValue(std::string(what) + " is not finite");
    return out;
}

pyb::array_t<float> matrixArray(const glm::mat4& m) {
    pyb::array_t<float> a({4, 4});
    auto r = a.mutable_unchecked<2>();
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) r(row, col) = m[col][row]; // glm is column-major
    return a;
}

glm::mat4 toMatrix(const pyb::handle& h) {
    pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast> a;
    try {
        a = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(h);
    } catch (const pyb::error_already_set&) {
        failType("matrix must be 4 x 4 numbers");
    }
    if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4) failType("matrix must be 4 x 4 numbers");
    glm::mat4 m;
    auto r = a.unchecked<2>();
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) m[col][row] = static_cast<float>(r(row, col));
    return m;
}

std::vector<int> meshNodes(const Scene& scene) {
    std::vector<int> out;
    for (size_t i = 0; i < scene.nodes.size(); ++i)
        if (scene.nodes[i].mesh >= 0 && static_cast<size_t>(scene.nodes[i].mesh) < scene.meshes.size())
            out.push_back(static_cast<int>(i));
    return out;
}

// `nodes`: None, a name or a list of names.
std::vector<int> nodeList(const Scene& scene, const pyb::object& nodes) {
    if (nodes.is_none()) return meshNodes(scene);
    if (pyb::isinstance<pyb::str>(nodes)) return {findNode(scene, nodes.cast<std::string>())};
    std::vector<int> out;
    for (const auto& n : nodes) {
        if (pyb::isinstance<NodeRef>(n))
            out.push_back(n.cast<NodeRef>().index);
        else if (pyb::isinstance<pyb::str>(n))
            out.push_back(findNode(scene, n.cast<std::string>()));
        else
            failType("nodes must be a node name, a Node or a list of them");
    }
    return out;
}

int nodeIndex(const Scene& scene, const pyb::object& node) {
    if (pyb::isinstance<NodeRef>(node)) return node.cast<NodeRef>().index;
    if (pyb::isinstance<pyb::str>(node)) return findNode(scene, node.cast<std::string>());
    failType("node must be a node name or a Node");
}

Interpolation parseInterp(const std::string& s) {
    auto i = parseInterpolation(s);
    if (!i) failValue("unknown interpolation '" + s + "' (step, linear, smooth)");
    return *i;
}

std::optional<ControlMap> parseMap(const pyb::object& map) {
    if (map.is_none()) return std::nullopt;
    const std::string m = map.cast<std::string>();
    auto parsed = parseControlMap(m);
    if (!parsed) failName("unknown map '" + m + "' (pigment, substrate, edge, abstraction)");
    return parsed;
}

// "style", or "material:<i>" for a material given by index or name.
std::string keyTarget(const Scene& scene, const pyb::object& material) {
    if (material.is_none()) return "style";
    if (pyb::isinstance<MaterialRef>(material))
        return "material:" + std::to_string(material.cast<MaterialRef>().index);
    return "material:" + std::to_string(findMaterial(scene, material));
}

const ParamDecl* keyDecl(const Scene& scene, const std::string& target, const std::string& name) {
    if (target == "style") {
        const StyleDecl* style = findStyle(scene.stylization.style);
        return style ? findParam(*style, name) : nullptr;
    }
    const size_t i = std::stoul(target.substr(9));
    return i < scene.materials.size() ? materialParams(scene.materials[i].kind).find(name) : nullptr;
}

pyb::object plainValue(const ParamValue& v) {
    return std::visit(
        [](const auto& x) -> pyb::object {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, glm::vec3>)
                return vec3(x);
            else
                return pyb::cast(x);
        },
        v);
}

pyb::dict noiseDict(const NoiseFx& n) {
    pyb::dict d;
    d["enabled"] = n.enabled;
    d["space"] = noiseSpaceName(n.space);
    d["scale"] = n.scale;
    d["intensity"] = n.intensity;
    d["shift"] = n.shift;
    return d;
}

// NoiseFX settings through their declarations (noiseParams): the given fields change, the others stay.
NoiseFx editedNoise(NoiseFx n, const pyb::object& enabled, const pyb::object& space, const pyb::object& scale,
                    const pyb::object& intensity, const pyb::object& shift) {
    auto number = [](const char* name, const pyb::object& v, float& out) {
        if (v.is_none()) return;
        const ParamDecl& d = *noiseParams().find(name);
        ParamValue x = toParamValue(d, v);
        checkParamValue(d, x);
        bool clamped = false;
        validateParam(d, x, clamped);
        if (clamped) warn("NoiseFX '" + std::string(name) + "' was clamped to its range", true);
        out = static_cast<float>(std::get<double>(x));
    };
    if (!enabled.is_none()) {
        ParamValue x = toParamValue(*noiseParams().find("enabled"), enabled);
        checkParamValue(*noiseParams().find("enabled"), x);
        n.enabled = std::get<bool>(x);
    }
    if (!space.is_none()) {
        const std::string s = space.cast<std::string>();
        if (!parseNoiseSpace(s, n.space)) failValue("NoiseFX space '" + s + "' is not uv, object or world");
    }
    number("scale", scale, n.scale);
    number("intensity", intensity, n.intensity);
    number("shift", shift, n.shift);
    return n;
}

// ---- presets -----------------------------------------------------------------------------------------

// A preset file path (anything with a '/' or ending in .json), or the id of a preset in the user's or the
// shipped library ("wet-on-wet").
std::string presetPath(const std::string& spec, PresetType type) {
    const bool isPath = spec.find('/') != std::string::npos ||
                        (spec.size() > 5 && spec.compare(spec.size() - 5, 5, ".json") == 0);
    if (isPath) return spec;
    PresetLibrary lib(userPresetFolder(type), type, shippedPresetFolder(type));
    lib.refresh();
    if (const PresetEntry* e = lib.find(spec)) return e->path;
    std::string ids;
    for (const auto& e : lib.entries()) ids += (ids.empty() ? "" : ", ") + e.id;
    failName(std::string("no ") + (type == PresetType::Style ? "style" : "material") + " preset '" + spec +
             "' (available: " + ids + ")");
}

std::vector<std::string> presetIds(PresetType type) {
    PresetLibrary lib(userPresetFolder(type), type, shippedPresetFolder(type));
    lib.refresh();
    std::vector<std::string> ids;
    for (const auto& e : lib.entries()) ids.push_back(e.id);
    return ids;
}

void applyStylePresetTo(PyScene& s, const std::string& spec) {
    auto loaded = loadStylePreset(presetPath(spec, PresetType::Style));
    if (!loaded.ok()) fail(loaded.error);
    for (const auto& w : loaded.warnings) warn(w);
    std::vector<std::string> warnings;
    check(s.editor->applyStylePreset(*loaded.preset, &warnings));
    for (const auto& w : warnings) warn(w);
}

// The preset on each material, as the Material panel applies it, as one undo step.
void applyMaterialPresetTo(PyScene& s, const std::string& spec, const std::vector<int>& materials) {
    auto loaded = loadMaterialPreset(presetPath(spec, PresetType::Material));
    if (!loaded.ok()) fail(loaded.error);
    for (const auto& w : loaded.warnings) warn(w);
    Scene& scene = *s.scene;
    if (materials.empty()) fail("the scene has no materials to apply '" + spec + "' to");
    auto cmd = std::make_unique<CompositeCommand>("Apply material preset " + loaded.preset->name);
    std::vector<std::string> warnings;
    for (int m : materials) {
        Material copy = scene.materials[static_cast<size_t>(m)];
        auto w = applyMaterialPreset(*loaded.preset, copy, scene.textures);
        warnings.insert(warnings.end(), w.begin(), w.end());
        if (copy == scene.materials[static_cast<size_t>(m)]) continue;
        cmd->add(std::make_unique<MaterialCommand>("Apply material preset " + loaded.preset->name, m,
                                                   scene.materials[static_cast<size_t>(m)], copy));
    }
    if (!cmd->empty()) s.editor->history().execute(std::move(cmd), scene, s.editor->changes());
    for (const auto& w : warnings) warn(w);
}

// ---- painting ----------------------------------------------------------------------------------------

size_t nodeVertexCount(const Scene& scene, const Node& n) {
    if (n.mesh < 0 || static_cast<size_t>(n.mesh) >= scene.meshes.size()) return 0;
    size_t total = 0;
    for (const auto& p : scene.meshes[static_cast<size_t>(n.mesh)].primitives) total += p.vertexCount();
    return total;
}

void requireMesh(const Scene& scene, const Node& n) {
    if (n.mesh < 0 || static_cast<size_t>(n.mesh) >= scene.meshes.size())
        failValue("node '" + n.name + "' has no mesh");
}

// The node's painted values of one channel, one per vertex (0 where nothing is painted).
pyb::array_t<float> paintedValues(const Scene& scene, const Node& n, ControlChannel c) {
    requireMesh(scene, n);
    pyb::array_t<float> out(static_cast<pyb::ssize_t>(nodeVertexCount(scene, n)));
    auto w = out.mutable_unchecked<1>();
    pyb::ssize_t k = 0;
    for (const auto& p : scene.meshes[static_cast<size_t>(n.mesh)].primitives)
        for (size_t v = 0; v < p.vertexCount(); ++v) w(k++) = p.painted.value(c.map, v)[c.component];
    return out;
}

pyb::array_t<float> positions(const Scene& scene, int node, bool world) {
    const Node& n = scene.nodes[static_cast<size_t>(node)];
    requireMesh(scene, n);
    const glm::mat4 m = world ? scene.worldMatrices()[static_cast<size_t>(node)] : glm::mat4(1.0f);
    pyb::array_t<float> out({static_cast<pyb::ssize_t>(nodeVertexCount(scene, n)), pyb::ssize_t(3)});
    auto w = out.mutable_unchecked<2>();
    pyb::ssize_t k = 0;
    for (const auto& p : scene.meshes[static_cast<size_t>(n.mesh)].primitives)
        for (size_t v = 0; v < p.vertexCount(); ++v, ++k) {
            const glm::vec3 q = glm::vec3(m * glm::vec4(p.drawnPosition(v), 1.0f));
            w(k, 0) = q.x, w(k, 1) = q.y, w(k, 2) = q.z;
        }
    return out;
}

// node.paint(channel, values, vertices=None, mode="set"): vertices are indices, a boolean mask over the
// node's vertices, or None (every vertex).
void paintNode(PyScene& s, int node, const std::string& channel, const pyb::object& values,
               const pyb::object& vertices, const std::string& mode) {
    const ControlChannel c = parseChannel(channel);
    if (mode != "set" && mode != "add") failValue("mode must be \"set\" or \"add\", not '" + mode + "'");
    const Scene& scene = *s.scene;
    const Node& n = scene.nodes[static_cast<size_t>(node)];
    requireMesh(scene, n);
    const size_t count = nodeVertexCount(scene, n);
    std::vector<uint32_t> idx;
    if (vertices.is_none()) {
        idx.resize(count);
        for (size_t i = 0; i < count; ++i) idx[i] = static_cast<uint32_t>(i);
    } else {
        pyb::array a = pyb::array::ensure(vertices);
        if (!a) failType("vertices must be indices, a boolean mask or None");
        if (a.dtype().kind() == 'b') {
            auto mask = pyb::array_t<bool, pyb::array::forcecast>::ensure(a);
            if (mask.ndim() != 1 || static_cast<size_t>(mask.shape(0)) != count)
                failValue("a vertex mask needs one entry per vertex (" + std::to_string(count) + " for '" +
                          n.name + "')");
            auto r = mask.unchecked<1>();
            for (size_t i = 0; i < count; ++i)
                if (r(static_cast<pyb::ssize_t>(i))) idx.push_back(static_cast<uint32_t>(i));
        } else if (a.dtype().kind() == 'i' || a.dtype().kind() == 'u') {
            auto ints = pyb::array_t<int64_t, pyb::array::forcecast>::ensure(a);
            if (ints.ndim() > 1) failValue("vertices must be a flat list of indices");
            auto r = ints.unchecked();
            for (pyb::ssize_t i = 0; i < ints.size(); ++i) {
                const int64_t v = r.data(0)[i];
                if (v < 0 || static_cast<uint64_t>(v) >= count)
                    failValue("vertex " + std::to_string(v) + " is outside the mesh of '" + n.name + "' (" +
                              std::to_string(count) + " vertices)");
                idx.push_back(static_cast<uint32_t>(v));
            }
        } else {
            failType("vertices must be integer indices or a boolean mask");
        }
    }
    std::vector<float> vals;
    if (PyNumber_Check(values.ptr()) && !pyb::isinstance<pyb::array>(values)) {
        vals.push_back(values.cast<float>());
    } else {
        auto a = pyb::array_t<float, pyb::array::forcecast>::ensure(values);
        if (!a) failType("values must be a number or one number per vertex");
        if (a.ndim() == 0) {
            vals.push_back(*a.data());
        } else {
            if (a.ndim() != 1) failValue("values must be a number or a flat array");
            vals.assign(a.data(), a.data() + a.size());
            if (vals.size() != idx.size())
                failValue(std::to_string(vals.size()) + " values for " + std::to_string(idx.size()) +
                          " vertices (give one value, or one per vertex)");
        }
    }
    for (float v : vals)
        if (!std::isfinite(v)) failValue("a value is not finite");
    if (idx.empty()) return;
    check(s.editor->setVertexValues(node, c, idx, vals, mode == "add"));
}

// A brush dab at a world position: the scene's Editor::dabAt with the brush set from the arguments.
size_t dab(PyScene& s, const pyb::object& position, double radius, const std::string& channel, double value,
           double strength, const std::string& mode, const std::string& falloff, const pyb::object& node,
           bool frontFaces, const pyb::object& eye, const std::string& mirror) {
    Editor& ed = *s.editor;
    const glm::vec3 centre = toVec3(position, "position");
    if (!(radius > 0.0) || !std::isfinite(radius))
        failValue("radius must be a positive number (world units)");
    BrushSettings b = ed.brush;
    b.channel = parseChannel(channel);
    auto m = parseBrushMode(mode);
    if (!m) failValue("unknown mode '" + mode + "' (add, subtract, set, smooth, erase)");
    b.mode = *m;
    auto f = parseFalloff(falloff);
    if (!f) failValue("unknown falloff '" + falloff + "' (smooth, linear, constant)");
    b.falloff = *f;
    b.unit = RadiusUnit::World;
    b.radius = static_cast<float>(radius);
    b.strength = static_cast<float>(strength);
    b.value = static_cast<float>(value);
    b.frontFacesOnly = frontFaces;
    for (int i = 0; i < 3; ++i) b.mirror[i] = false;
    for (char ch : mirror) {
        if (ch == 'x' || ch == 'X')
            b.mirror[0] = true;
        else if (ch == 'y' || ch == 'Y')
            b.mirror[1] = true;
        else if (ch == 'z' || ch == 'Z')
            b.mirror[2] = true;
        else
            failValue("mirror takes a combination of x, y and z (or \"\"), not '" + mirror + "'");
    }
    const float strengthAsked = b.strength;
    check(ed.setBrush(b));
    if (ed.brush.strength != strengthAsked) warn("brush strength was clamped to 0..100", true);
    DabView view;
    if (eye.is_none()) {
        // Seen from the camera `easel.render` uses (the scene's first camera, or the framing one).
        float sceneRadius = 1.0f;
        if (auto box = s.scene->bounds()) sceneRadius = glm::length(box->max - box->min) * 0.5f;
        view.eye = framedCamera(*s.scene).view(960, 540, sceneRadius).position();
        if (auto c = firstSceneCamera(*s.scene, 960, 540)) {
            view.eye = c->position();
            view.orthographic = c->orthographic;
            view.direction = c->forward();
        }
    } else {
        view.eye = toVec3(eye, "eye");
    }
    if (!view.orthographic) {
        const glm::vec3 d = centre - view.eye;
        view.direction = glm::length(d) > 0.0f ? glm::normalize(d) : glm::vec3(0, 0, -1);
    }
    TemporarySelection sel(ed, node.is_none() ? meshNodes(*s.scene)
                                              : std::vector<int>{nodeIndex(*s.scene, node)});
    DabResult r = ed.dabAt(centre, static_cast<float>(radius), view, -1);
    if (r.written == 0) warn("dab changed nothing (no paintable vertex within the radius, or facing away)");
    return r.written;
}

// ---- keys --------------------------------------------------------------------------------------------

void maybeSetFrame(PyScene& s, const pyb::object& frame) {
    if (frame.is_none()) return;
    const double f = frame.cast<double>();
    if (!std::isfinite(f)) failValue("frame is not finite");
    s.editor->setFrame(f);
}

// nodes=None: every node whose mesh is painted or keyed.
std::vector<int> keyNodes(const Scene& scene, const pyb::object& nodes) {
    if (!nodes.is_none()) return nodeList(scene, nodes);
    std::vector<int> out;
    for (int n : meshNodes(scene))
        for (const auto& p :
             scene.meshes[static_cast<size_t>(scene.nodes[static_cast<size_t>(n)].mesh)].primitives)
            if (p.painted.anyPainted() || !p.keys.empty()) {
                out.push_back(n);
                break;
            }
    if (out.empty()) fail("nothing is painted or keyed to key (give nodes=...)");
    return out;
}

pyb::list paramKeys(const Scene& scene) {
    pyb::list out;
    const double fps = scene.timeline.fps > 0.0 ? scene.timeline.fps : 24.0;
    for (const auto& t : scene.paramTracks) {
        pyb::dict d;
        d["param"] = t.param;
        if (t.target == "style") {
            d["material"] = pyb::none();
        } else {
            const size_t i = std::stoul(t.target.substr(9));
            d["material"] = i < scene.materials.size() ? pyb::cast(scene.materials[i].name) : pyb::none();
        }
        d["target"] = t.target;
        const ParamDecl* decl = keyDecl(scene, t.target, t.param);
        pyb::list keys;
        for (const auto& k : t.keys) {
            pyb::dict kd;
            kd["frame"] = keyFrame(k.time, fps);
            kd["time"] = k.time;
            kd["value"] = decl ? fromParamValue(*decl, k.value) : plainValue(k.value);
            kd["interpolation"] = std::string(interpolationName(k.interpolation));
            keys.append(kd);
        }
        d["keys"] = keys;
        out.append(d);
    }
    return out;
}

pyb::list paintKeys(const Scene& scene) {
    pyb::list out;
    const double fps = scene.timeline.fps > 0.0 ? scene.timeline.fps : 24.0;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        std::vector<std::string> nodes;
        for (const auto& n : scene.nodes)
            if (n.mesh == static_cast<int>(m)) nodes.push_back(n.name);
        for (size_t p = 0; p < scene.meshes[m].primitives.size(); ++p) {
            const auto& keys = scene.meshes[m].primitives[p].keys;
            for (int c = 0; c < kControlMapCount; ++c) {
                const auto& list = keys.maps[static_cast<size_t>(c)];
                if (list.empty()) continue;
                pyb::dict d;
                d["nodes"] = nodes;
                d["mesh"] = scene.meshes[m].name;
                d["primitive"] = p;
                d["map"] = std::string(controlMapName(static_cast<ControlMap>(c)));
                std::vector<int> frames;
                for (const auto& k : list) frames.push_back(keyFrame(k.time, fps));
                d["frames"] = frames;
                out.append(d);
            }
        }
    }
    return out;
}

// ---- parameter mappings ------------------------------------------------------------------------------

std::vector<std::string> styleParamNames(const Scene& scene) {
    std::vector<std::string> out;
    for (const ParamDecl* d : stylePresetDecls(activeStyle(scene))) out.push_back(d->name);
    return out;
}

void setStyleParam(PyScene& s, const std::string& name, const pyb::handle& value) {
    const ParamDecl& decl = styleDecl(*s.scene, name);
    ParamValue v = toParamValue(decl, value);
    checkParamValue(decl, v);
    std::string warning;
    check(s.editor->setParam(name, v, &warning));
    if (!warning.empty()) warn(warning, true);
}

void setMaterialParam(PyScene& s, int index, const std::string& name, const pyb::handle& value) {
    const Material& m = s.scene->materials.at(static_cast<size_t>(index));
    const ParamDecl& decl = materialDecl(m, index, name);
    ParamValue v = toParamValue(decl, value);
    checkParamValue(decl, v);
    std::string warning;
    check(s.editor->setMaterialParam(index, name, v, &warning));
    if (!warning.empty()) warn(warning, true);
}

std::string describeScene(const PyScene& s) {
    const Scene& sc = *s.scene;
    return "<easel.Scene " + (s.path.empty() ? std::string("demo") : "'" + s.path + "'") + ": " +
           std::to_string(sc.nodes.size()) + " nodes, " + std::to_string(sc.materials.size()) +
           " materials, style " + sc.stylization.style + ">";
}

} // namespace easel::py
