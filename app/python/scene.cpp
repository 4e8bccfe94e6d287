// easel.Scene, Node, Material and their parameter mappings: the model as Python sees it. Every edit goes
// through the scene's Editor (core/edit), so it is one step of the editor's undo history.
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

// ---- bindings ----------------------------------------------------------------------------------------

void bindScene(pyb::module_& m) {
    using pyb::arg;

    pyb::class_<StyleParams>(
        m, "StyleParams",
        "The active style's parameters and the framework's, by declared name (a mapping). "
        "Setting one is an undoable edit; numbers are clamped to the declared range "
        "(easel.ClampWarning).")
        .def("__getitem__",
             [](const StyleParams& p, const std::string& name) {
                 return valueOr(p.s->scene->stylization.params, styleDecl(*p.s->scene, name));
             })
        .def("__setitem__", [](StyleParams& p, const std::string& name,
                               const pyb::object& v) { setStyleParam(*p.s, name, v); })
        .def("__contains__",
             [](const StyleParams& p, const std::string& name) {
                 return findParam(activeStyle(*p.s->scene), name) != nullptr;
             })
        .def("__len__", [](const StyleParams& p) { return styleParamNames(*p.s->scene).size(); })
        .def("__iter__",
             [](const StyleParams& p) { return pyb::iter(pyb::cast(styleParamNames(*p.s->scene))); })
        .def("keys", [](const StyleParams& p) { return styleParamNames(*p.s->scene); })
        .def("items",
             [](const StyleParams& p) {
                 pyb::list out;
                 for (const ParamDecl* d : stylePresetDecls(activeStyle(*p.s->scene)))
                     out.append(pyb::make_tuple(d->name, valueOr(p.s->scene->stylization.params, *d)));
                 return out;
             })
        .def(
            "get",
            [](const StyleParams& p, const std::string& name, const pyb::object& dflt) -> pyb::object {
                const ParamDecl* d = findParam(activeStyle(*p.s->scene), name);
                return d ? valueOr(p.s->scene->stylization.params, *d) : dflt;
            },
            arg("name"), arg("default") = pyb::none())
        .def(
            "info",
            [](const StyleParams& p, const std::string& name) {
                return paramInfo(styleDecl(*p.s->scene, name));
            },
            "The declaration: type, default, hard range (min, max), slider range, unit, options, "
            "description.")
        .def(
            "reset",
            [](StyleParams& p, const std::string& name) {
                const ParamDecl& d = styleDecl(*p.s->scene, name);
                check(p.s->editor->setParam(name, d.defaultValue));
            },
            "Sets the parameter back to its declared default (an undoable edit).")
        .def(
            "changed",
            [](const StyleParams& p) {
                pyb::dict out;
                const StyleDecl& style = activeStyle(*p.s->scene);
                for (const auto& [name, v] : p.s->scene->stylization.params)
                    if (const ParamDecl* d = findParam(style, name))
                        out[pyb::str(name)] = fromParamValue(*d, v);
                return out;
            },
            "The parameters that differ from their defaults.")
        .def("__repr__", [](const StyleParams& p) {
            return "<easel.StyleParams " + p.s->scene->stylization.style + ": " +
                   std::to_string(styleParamNames(*p.s->scene).size()) + " parameters>";
        });

    pyb::class_<MaterialParams>(m, "MaterialParams",
                                "A material's painterly or proxy attributes by declared name (a mapping); "
                                "setting one is an undoable edit.")
        .def("__getitem__",
             [](const MaterialParams& p, const std::string& name) {
                 const Material& mat = MaterialRef{p.s, p.index}.material();
                 return valueOr(mat.painterly, materialDecl(mat, p.index, name));
             })
        .def("__setitem__",
             [](MaterialParams& p, const std::string& name, const pyb::object& v) {
                 MaterialRef{p.s, p.index}.material();
                 setMaterialParam(*p.s, p.index, name, v);
             })
        .def("__contains__",
             [](const MaterialParams& p, const std::string& name) {
                 return materialParams(MaterialRef{p.s, p.index}.material().kind).find(name) != nullptr;
             })
        .def("__len__",
             [](const MaterialParams& p) {
                 return materialParams(MaterialRef{p.s, p.index}.material().kind).decls().size();
             })
        .def("keys",
             [](const MaterialParams& p) {
                 std::vector<std::string> out;
                 for (const auto& d : materialParams(MaterialRef{p.s, p.index}.material().kind).decls())
                     out.push_back(d.name);
                 return out;
             })
        .def("__iter__",
             [](const MaterialParams& p) {
                 std::vector<std::string> out;
                 for (const auto& d : materialParams(MaterialRef{p.s, p.index}.material().kind).decls())
                     out.push_back(d.name);
                 return pyb::iter(pyb::cast(out));
             })
        .def("items",
             [](const MaterialParams& p) {
                 const Material& mat = MaterialRef{p.s, p.index}.material();
                 pyb::list out;
                 for (const auto& d : materialParams(mat.kind).decls())
                     out.append(pyb::make_tuple(d.name, valueOr(mat.painterly, d)));
                 return out;
             })
        .def("info", [](const MaterialParams& p, const std::string& name) {
            const Material& mat = MaterialRef{p.s, p.index}.material();
            return paramInfo(materialDecl(mat, p.index, name));
        });

    pyb::class_<NodeRef>(m, "Node", "A node of the scene (by index; look it up again after deleting nodes).")
        .def_property_readonly("index", [](const NodeRef& n) { return n.index; })
        .def_property_readonly("name", [](const NodeRef& n) { return n.node().name; })
        .def_property_readonly("mesh",
                               [](const NodeRef& n) -> pyb::object {
                                   const Node& node = n.node();
                                   if (node.mesh < 0) return pyb::none();
                                   return pyb::cast(n.s->scene->meshes[static_cast<size_t>(node.mesh)].name);
                               })
        .def_property_readonly(
            "materials",
            [](const NodeRef& n) {
                std::vector<int> out;
                const Node& node = n.node();
                if (node.mesh >= 0)
                    for (const auto& p : n.s->scene->meshes[static_cast<size_t>(node.mesh)].primitives)
                        if (p.material >= 0 && std::find(out.begin(), out.end(), p.material) == out.end())
                            out.push_back(p.material);
                pyb::list l;
                for (int i : out) l.append(MaterialRef{n.s, i});
                return l;
            })
        .def_property_readonly("camera", [](const NodeRef& n) { return n.node().camera >= 0; })
        .def_property_readonly("light", [](const NodeRef& n) { return n.node().light >= 0; })
        .def_property_readonly("children",
                               [](const NodeRef& n) {
                                   pyb::list l;
                                   for (int c : n.node().children) l.append(NodeRef{n.s, c});
                                   return l;
                               })
        .def_property_readonly("vertex_count",
                               [](const NodeRef& n) { return nodeVertexCount(*n.s->scene, n.node()); })
        .def_property(
            "visible", [](const NodeRef& n) { return n.node().visible; },
            [](NodeRef& n, bool v) {
                n.node();
                check(n.s->editor->setVisible(n.index, v));
            })
        .def_property(
            "translation", [](const NodeRef& n) { return vec3(n.node().transform.translation); },
            [](NodeRef& n, const pyb::object& v) {
                Transform t = trsOf(n.node().transform);
                t.translation = toVec3(v, "translation");
                check(n.s->editor->setTransform(n.index, t));
            })
        .def_property(
            "rotation",
            [](const NodeRef& n) {
                const glm::quat& q = n.node().transform.rotation;
                return pyb::make_tuple(q.x, q.y, q.z, q.w);
            },
            [](NodeRef& n, const std::vector<double>& q) {
                if (q.size() != 4) failType("rotation is a quaternion (x, y, z, w)");
                Transform t = trsOf(n.node().transform);
                glm::quat r(static_cast<float>(q[3]), static_cast<float>(q[0]), static_cast<float>(q[1]),
                            static_cast<float>(q[2]));
                if (!(glm::length(r) > 0.0f)) failValue("rotation must be a non-zero quaternion");
                t.rotation = glm::normalize(r);
                check(n.s->editor->setTransform(n.index, t));
            },
            "Quaternion (x, y, z, w), as glTF stores it.")
        .def_property(
            "scale", [](const NodeRef& n) { return vec3(n.node().transform.scale); },
            [](NodeRef& n, const pyb::object& v) {
                Transform t = trsOf(n.node().transform);
                t.scale = toVec3(v, "scale");
                check(n.s->editor->setTransform(n.index, t));
            })
        .def_property(
            "matrix", [](const NodeRef& n) { return matrixArray(n.node().transform.local()); },
            [](NodeRef& n, const pyb::object& v) {
                Transform t = n.node().transform;
                t.useMatrix = true;
                t.matrix = toMatrix(v);
                check(n.s->editor->setTransform(n.index, t));
            },
            "The local transform as a 4 x 4 array (rows x columns).")
        .def_property_readonly("world_matrix",
                               [](const NodeRef& n) {
                                   n.node();
                                   return matrixArray(
                                       n.s->scene->worldMatrices()[static_cast<size_t>(n.index)]);
                               })
        .def(
            "positions",
            [](const NodeRef& n, bool world) {
                n.node();
                return positions(*n.s->scene, n.index, world);
            },
            arg("world") = false,
            "Vertex positions as drawn, (vertex_count, 3) float32; world=True in world space.")
        .def(
            "painted",
            [](const NodeRef& n, const std::string& channel) {
                return paintedValues(*n.s->scene, n.node(), parseChannel(channel));
            },
            arg("channel"), "The painted values of a control channel, one float32 per vertex.")
        .def(
            "paint",
            [](NodeRef& n, const std::string& channel, const pyb::object& values, const pyb::object& vertices,
               const std::string& mode) {
                n.node();
                paintNode(*n.s, n.index, channel, values, vertices, mode);
            },
            arg("channel"), arg("values"), arg("vertices") = pyb::none(), arg("mode") = "set",
            "Writes control values onto vertices (one undoable step).")
        .def("__repr__",
             [](const NodeRef& n) {
                 return "<easel.Node " + std::to_string(n.index) + " '" + n.node().name + "'>";
             })
        .def("__eq__", [](const NodeRef& a, const NodeRef& b) { return a.s == b.s && a.index == b.index; })
        .def("__hash__", [](const NodeRef& n) {
            return std::hash<const void*>()(n.s.get()) ^ static_cast<size_t>(n.index);
        });

    pyb::class_<MaterialRef>(m, "Material", "A material of the scene.")
        .def_property_readonly("index", [](const MaterialRef& r) { return r.index; })
        .def_property_readonly("name", [](const MaterialRef& r) { return r.material().name; })
        .def_property_readonly(
            "kind", [](const MaterialRef& r) { return std::string(materialKindName(r.material().kind)); })
        .def_property_readonly("params",
                               [](const MaterialRef& r) {
                                   r.material();
                                   return MaterialParams{r.s, r.index};
                               })
        .def(
            "noise",
            [](const MaterialRef& r, const std::string& channel) {
                return noiseDict(r.material().noise[static_cast<size_t>(parseChannel(channel).index())]);
            },
            arg("channel"))
        .def(
            "set_noise",
            [](MaterialRef& r, const std::string& channel, const pyb::object& enabled,
               const pyb::object& space, const pyb::object& scale, const pyb::object& intensity,
               const pyb::object& shift) {
                Material mat = r.material();
                const ControlChannel c = parseChannel(channel);
                auto& n = mat.noise[static_cast<size_t>(c.index())];
                n = editedNoise(n, enabled, space, scale, intensity, shift);
                check(
                    r.s->editor->setMaterial(r.index, mat, "NoiseFX " + std::string(controlChannelName(c))));
            },
            arg("channel"), arg("enabled") = true, arg("space") = pyb::none(), arg("scale") = pyb::none(),
            arg("intensity") = pyb::none(), arg("shift") = pyb::none(),
            "NoiseFX on one control channel of this material (an undoable edit).")
        .def(
            "apply_preset",
            [](MaterialRef& r, const pyb::object& preset) {
                r.material();
                applyMaterialPresetTo(*r.s, pyb::str(preset).cast<std::string>(), {r.index});
            },
            arg("preset"), "A material preset: a file path or a preset's name (easel.material_presets()).")
        .def("__repr__",
             [](const MaterialRef& r) {
                 return "<easel.Material " + std::to_string(r.index) + " '" + r.material().name + "' (" +
                        materialKindName(r.material().kind) + ")>";
             })
        .def("__eq__",
             [](const MaterialRef& a, const MaterialRef& b) { return a.s == b.s && a.index == b.index; })
        .def("__hash__", [](const MaterialRef& r) {
            return std::hash<const void*>()(r.s.get()) ^ static_cast<size_t>(r.index);
        });

    pyb::class_<PyScene, ScenePtr>(m, "Scene", "A scene and its editor: every edit is one undoable step.")
        .def_property_readonly(
            "path",
            [](const PyScene& s) -> pyb::object { return s.path.empty() ? pyb::none() : pyb::cast(s.path); })
        .def_property_readonly("name", [](const PyScene& s) { return s.scene->name; })
        .def_property_readonly("warnings", [](const PyScene& s) { return s.scene->warnings; })
        .def(
            "save",
            [](PyScene& s, const pyb::object& path) {
                const std::string p = pyb::str(path).cast<std::string>();
                saveScene(*s.scene, p);
                s.path = p;
                s.savedRevision = s.editor->history().stateId();
            },
            arg("path"), "Writes .gltf (+ .bin) or .glb with the painted values, keys and stylization.")
        .def_property_readonly(
            "modified", [](const PyScene& s) { return s.editor->history().stateId() != s.savedRevision; })
        .def(
            "info",
            [](const PyScene& s) {
                return pyb::module_::import("json").attr("loads")(sceneInfo(*s.scene).dump());
            },
            "What `easel info` prints, as a dict.")
        // style and parameters
        .def_property(
            "style", [](const PyScene& s) { return s.scene->stylization.style; },
            [](PyScene& s, const std::string& style) {
                if (!findStyle(style))
                    failName("unknown style '" + style + "' (known: " + knownStyles() + ")");
                check(s.editor->setStyle(style));
            })
        .def_property_readonly("params", [](const ScenePtr& s) { return StyleParams{s}; })
        .def(
            "apply_style_preset",
            [](PyScene& s, const pyb::object& preset) {
                applyStylePresetTo(s, pyb::str(preset).cast<std::string>());
            },
            arg("preset"),
            "A style preset: a file path or a preset's name (easel.style_presets()); one undo step.")
        .def(
            "apply_material_preset",
            [](const ScenePtr& s, const pyb::object& presetArg, const pyb::object& material,
               const pyb::object& node) {
                const std::string preset = pyb::str(presetArg).cast<std::string>();
                std::vector<int> materials;
                if (!material.is_none()) {
                    materials.push_back(pyb::isinstance<MaterialRef>(material)
                                            ? material.cast<MaterialRef>().index
                                            : findMaterial(*s->scene, material));
                } else if (!node.is_none()) {
                    const Node& n = s->scene->nodes[static_cast<size_t>(nodeIndex(*s->scene, node))];
                    requireMesh(*s->scene, n);
                    for (const auto& p : s->scene->meshes[static_cast<size_t>(n.mesh)].primitives)
                        if (p.material >= 0 &&
                            std::find(materials.begin(), materials.end(), p.material) == materials.end())
                            materials.push_back(p.material);
                    if (materials.empty()) fail("node '" + n.name + "' has no material of its own");
                } else {
                    for (size_t i = 0; i < s->scene->materials.size(); ++i)
                        materials.push_back(static_cast<int>(i));
                }
                applyMaterialPresetTo(*s, preset, materials);
            },
            arg("preset"), arg("material") = pyb::none(), arg("node") = pyb::none(),
            "A material preset on one material, on a node's materials, or on every material (one undo step).")
        // contents
        .def_property_readonly("nodes",
                               [](const ScenePtr& s) {
                                   pyb::list l;
                                   for (size_t i = 0; i < s->scene->nodes.size(); ++i)
                                       l.append(NodeRef{s, static_cast<int>(i)});
                                   return l;
                               })
        .def(
            "node",
            [](const ScenePtr& s, const std::string& name) {
                return NodeRef{s, findNode(*s->scene, name)};
            },
            arg("name"), "The node with this name (else the first whose mesh has it).")
        .def_property_readonly("materials",
                               [](const ScenePtr& s) {
                                   pyb::list l;
                                   for (size_t i = 0; i < s->scene->materials.size(); ++i)
                                       l.append(MaterialRef{s, static_cast<int>(i)});
                                   return l;
                               })
        .def(
            "material",
            [](const ScenePtr& s, const pyb::object& which) {
                return MaterialRef{s, findMaterial(*s->scene, which)};
            },
            arg("name_or_index"))
        .def_property_readonly("cameras",
                               [](const PyScene& s) {
                                   pyb::list l;
                                   const Scene& sc = *s.scene;
                                   for (size_t i = 0; i < sc.cameras.size(); ++i) {
                                       const Camera& c = sc.cameras[i];
                                       pyb::dict d;
                                       d["name"] = c.name;
                                       pyb::list nodes;
                                       for (const auto& n : sc.nodes)
                                           if (n.camera == static_cast<int>(i)) nodes.append(n.name);
                                       d["nodes"] = nodes;
                                       d["type"] = c.orthographic ? "orthographic" : "perspective";
                                       d["yfov"] = c.yfov;
                                       d["aspect_ratio"] = c.aspectRatio;
                                       d["xmag"] = c.xmag;
                                       d["ymag"] = c.ymag;
                                       d["znear"] = c.znear;
                                       d["zfar"] = c.zfar;
                                       l.append(d);
                                   }
                                   return l;
                               })
        .def_property_readonly("lights",
                               [](const PyScene& s) {
                                   pyb::list l;
                                   const Scene& sc = *s.scene;
                                   for (size_t i = 0; i < sc.lights.size(); ++i) {
                                       const Light& li = sc.lights[i];
                                       pyb::dict d;
                                       d["name"] = li.name;
                                       pyb::list nodes;
                                       for (const auto& n : sc.nodes)
                                           if (n.light == static_cast<int>(i)) nodes.append(n.name);
                                       d["nodes"] = nodes;
                                       d["type"] = li.type == LightType::Directional ? "directional"
                                                   : li.type == LightType::Point     ? "point"
                                                                                     : "spot";
                                       d["color"] = vec3(li.color);
                                       d["intensity"] = li.intensity;
                                       l.append(d);
                                   }
                                   return l;
                               })
        .def_property_readonly("animations",
                               [](const PyScene& s) {
                                   pyb::list l;
                                   const Scene& sc = *s.scene;
                                   for (const auto& a : sc.animations) {
                                       pyb::dict d;
                                       d["name"] = a.name;
                                       pyb::list channels;
                                       for (const auto& c : a.channels) {
                                           pyb::dict cd;
                                           cd["node"] =
                                               c.node >= 0 && static_cast<size_t>(c.node) < sc.nodes.size()
                                                   ? pyb::cast(sc.nodes[static_cast<size_t>(c.node)].name)
                                                   : pyb::none();
                                           cd["path"] = animationPathName(c.path);
                                           channels.append(cd);
                                       }
                                       d["channels"] = channels;
                                       if (auto r = animationTimeRange({a})) {
                                           d["start"] = r->first;
                                           d["end"] = r->second;
                                       } else {
                                           d["start"] = pyb::none();
                                           d["end"] = pyb::none();
                                       }
                                       l.append(d);
                                   }
                                   return l;
                               })
        .def_property(
            "selection",
            [](const PyScene& s) {
                std::vector<std::string> out;
                for (int n : s.editor->selection())
                    out.push_back(s.scene->nodes[static_cast<size_t>(n)].name);
                return out;
            },
            [](PyScene& s, const pyb::object& nodes) {
                s.editor->setSelection(nodes.is_none() ? std::vector<int>{} : nodeList(*s.scene, nodes));
            })
        .def(
            "delete",
            [](PyScene& s, const pyb::object& nodes) {
                check(s.editor->deleteNodes(nodeList(*s.scene, nodes)));
            },
            arg("nodes"),
            "Deletes nodes and everything under them (one undo step); later nodes are renumbered.")
        .def(
            "duplicate",
            [](const ScenePtr& s, const pyb::object& nodes) {
                check(s->editor->duplicateNodes(nodeList(*s->scene, nodes)));
                pyb::list l;
                for (int n : s->editor->selection()) l.append(NodeRef{s, n});
                return l;
            },
            arg("nodes"), "Copies nodes with meshes as new roots (one undo step); returns the copies.")
        // painting
        .def(
            "paint",
            [](PyScene& s, const pyb::object& node, const std::string& channel, const pyb::object& values,
               const pyb::object& vertices, const std::string& mode) {
                paintNode(s, nodeIndex(*s.scene, node), channel, values, vertices, mode);
            },
            arg("node"), arg("channel"), arg("values"), arg("vertices") = pyb::none(), arg("mode") = "set")
        .def("dab", &dab, arg("position"), arg("radius"), arg("channel") = "pigment.density",
             arg("value") = 1.0, arg("strength") = kDefaultStrength, arg("mode") = "add",
             arg("falloff") = "smooth", arg("node") = pyb::none(), arg("front_faces") = true,
             arg("eye") = pyb::none(), arg("mirror") = "",
             "One brush dab at a world position with a world radius (one undo step); returns the vertices "
             "changed.")
        .def(
            "flood",
            [](PyScene& s, const std::string& channel, double value, const pyb::object& nodes) {
                const ControlChannel c = parseChannel(channel);
                TemporarySelection sel(*s.editor, nodeList(*s.scene, nodes));
                check(s.editor->flood(c, static_cast<float>(value)));
            },
            arg("channel"), arg("value"), arg("nodes") = pyb::none(),
            "MNPR's flood: adds value x 0.5 to every vertex of the nodes (default: every mesh node).")
        .def(
            "reset",
            [](PyScene& s, const std::string& channel, const pyb::object& nodes) {
                const ControlChannel c = parseChannel(channel);
                TemporarySelection sel(*s.editor, nodeList(*s.scene, nodes));
                check(s.editor->reset(c));
            },
            arg("channel"), arg("nodes") = pyb::none())
        // scene-wide controls
        .def(
            "noise",
            [](const PyScene& s, const std::string& channel) {
                return noiseDict(
                    s.scene->stylization.controls.noise[static_cast<size_t>(parseChannel(channel).index())]);
            },
            arg("channel"), "Scene-wide NoiseFX of a control channel (a style preset's controls).")
        .def(
            "set_noise",
            [](PyScene& s, const std::string& channel, const pyb::object& enabled, const pyb::object& space,
               const pyb::object& scale, const pyb::object& intensity, const pyb::object& shift,
               const pyb::object& material) {
                const ControlChannel c = parseChannel(channel);
                if (!material.is_none()) {
                    const int mi = pyb::isinstance<MaterialRef>(material) ? material.cast<MaterialRef>().index
                                                                          : findMaterial(*s.scene, material);
                    Material mat = s.scene->materials[static_cast<size_t>(mi)];
                    auto& n = mat.noise[static_cast<size_t>(c.index())];
                    n = editedNoise(n, enabled, space, scale, intensity, shift);
                    check(s.editor->setMaterial(mi, mat, "NoiseFX " + std::string(controlChannelName(c))));
                    return;
                }
                Stylization st = s.scene->stylization;
                auto& n = st.controls.noise[static_cast<size_t>(c.index())];
                n = editedNoise(n, enabled, space, scale, intensity, shift);
                check(s.editor->setStylization(st, "NoiseFX " + std::string(controlChannelName(c))));
            },
            arg("channel"), arg("enabled") = true, arg("space") = pyb::none(), arg("scale") = pyb::none(),
            arg("intensity") = pyb::none(), arg("shift") = pyb::none(), arg("material") = pyb::none(),
            "NoiseFX on a control channel: scene-wide, or on one material (an undoable edit).")
        .def(
            "control_offset",
            [](const PyScene& s, const std::string& channel) {
                return s.scene->stylization.controls
                    .offset[static_cast<size_t>(parseChannel(channel).index())];
            },
            arg("channel"))
        .def(
            "set_control_offset",
            [](PyScene& s, const std::string& channel, double value) {
                const ControlChannel c = parseChannel(channel);
                if (!std::isfinite(value)) failValue("the offset is not finite");
                Stylization st = s.scene->stylization;
                st.controls.offset[static_cast<size_t>(c.index())] =
                    std::clamp(static_cast<float>(value), -kPaintValueLimit, kPaintValueLimit);
                check(s.editor->setStylization(st, "Control offset " + std::string(controlChannelName(c))));
            },
            arg("channel"), arg("value"),
            "A scene-wide value added to a control channel on every painterly object.")
        // time and keys
        .def_property(
            "frame",
            [](const PyScene& s) {
                return keyFrame(s.scene->timeline.time,
                                s.scene->timeline.fps > 0 ? s.scene->timeline.fps : 24.0);
            },
            [](PyScene& s, const pyb::object& f) { maybeSetFrame(s, f); },
            "The timeline's frame; setting it evaluates every key there (not an edit).")
        .def_property(
            "time", [](const PyScene& s) { return s.scene->timeline.time; },
            [](PyScene& s, double t) {
                if (!std::isfinite(t)) failValue("time is not finite");
                s.editor->setTime(t);
            })
        .def_property_readonly("timeline",
                               [](const PyScene& s) {
                                   pyb::dict d;
                                   d["first"] = s.scene->timeline.firstFrame;
                                   d["last"] = s.scene->timeline.lastFrame;
                                   d["fps"] = s.scene->timeline.fps;
                                   return d;
                               })
        .def(
            "set_timeline",
            [](PyScene& s, const pyb::object& first, const pyb::object& last, const pyb::object& fps) {
                const Timeline& t = s.scene->timeline;
                check(s.editor->setTimeline(first.is_none() ? t.firstFrame : first.cast<int>(),
                                            last.is_none() ? t.lastFrame : last.cast<int>(),
                                            fps.is_none() ? t.fps : fps.cast<double>()));
            },
            arg("first") = pyb::none(), arg("last") = pyb::none(), arg("fps") = pyb::none())
        .def(
            "key_paint",
            [](PyScene& s, const pyb::object& nodes, const pyb::object& map, const pyb::object& frame,
               const std::string& interpolation) {
                const Interpolation interp = parseInterp(interpolation);
                const auto which = parseMap(map);
                maybeSetFrame(s, frame);
                TemporarySelection sel(*s.editor, keyNodes(*s.scene, nodes));
                check(s.editor->setPaintKeys(which, interp));
            },
            arg("nodes") = pyb::none(), arg("map") = pyb::none(), arg("frame") = pyb::none(),
            arg("interpolation") = "linear",
            "Keys the painted values of the nodes (default: every painted or keyed node) at `frame` "
            "(default: "
            "the current one).")
        .def(
            "delete_paint_key",
            [](PyScene& s, const pyb::object& nodes, const pyb::object& map, const pyb::object& frame) {
                const auto which = parseMap(map);
                maybeSetFrame(s, frame);
                TemporarySelection sel(*s.editor, keyNodes(*s.scene, nodes));
                check(s.editor->deletePaintKeys(which));
            },
            arg("nodes") = pyb::none(), arg("map") = pyb::none(), arg("frame") = pyb::none())
        .def(
            "key_param",
            [](PyScene& s, const std::string& name, const pyb::object& value, const pyb::object& frame,
               const pyb::object& material, const std::string& interpolation) {
                const Interpolation interp = parseInterp(interpolation);
                const std::string target = keyTarget(*s.scene, material);
                const ParamDecl* decl = keyDecl(*s.scene, target, name);
                if (!decl) failName("'" + target + "' has no parameter '" + name + "'");
                std::optional<ParamValue> v;
                if (!value.is_none()) {
                    v = toParamValue(*decl, value);
                    checkParamValue(*decl, *v);
                }
                maybeSetFrame(s, frame);
                check(s.editor->setParamKey(target, name, v, interp));
            },
            arg("name"), arg("value") = pyb::none(), arg("frame") = pyb::none(),
            arg("material") = pyb::none(), arg("interpolation") = "linear",
            "Keys a style parameter (or a material attribute with material=) at `frame`; value defaults to "
            "the "
            "current one.")
        .def(
            "delete_param_key",
            [](PyScene& s, const std::string& name, const pyb::object& frame, const pyb::object& material) {
                const std::string target = keyTarget(*s.scene, material);
                maybeSetFrame(s, frame);
                check(s.editor->deleteParamKey(target, name));
            },
            arg("name"), arg("frame") = pyb::none(), arg("material") = pyb::none())
        .def_property_readonly("param_keys", [](const PyScene& s) { return paramKeys(*s.scene); })
        .def_property_readonly("paint_keys", [](const PyScene& s) { return paintKeys(*s.scene); })
        // history
        .def(
            "undo", [](PyScene& s) { return s.editor->undo(); },
            "Undoes the last edit; False when there is none.")
        .def(
            "redo", [](PyScene& s) { return s.editor->redo(); },
            "Redoes the last undone edit; False when there is none.")
        .def_property_readonly("can_undo", [](const PyScene& s) { return s.editor->history().canUndo(); })
        .def_property_readonly("can_redo", [](const PyScene& s) { return s.editor->history().canRedo(); })
        .def_property_readonly("undo_label", [](const PyScene& s) { return s.editor->history().undoLabel(); })
        .def_property_readonly("redo_label", [](const PyScene& s) { return s.editor->history().redoLabel(); })
        .def("__repr__", &describeScene);

    m.def(
        "style_presets", [] { return presetIds(PresetType::Style); },
        "The names of the style presets (yours and the shipped ones).");
    m.def(
        "material_presets", [] { return presetIds(PresetType::Material); },
        "The names of the material presets (yours and the shipped ones).");
    m.def(
        "styles",
        [] {
            std::vector<std::string> out;
            for (const auto& s : styleDecls()) out.push_back(s.name);
            return out;
        },
        "The registered styles.");
    m.def(
        "channels",
        [] {
            std::vector<std::string> out;
            for (int i = 0; i < kControlChannelCount; ++i)
                out.emplace_back(controlChannelName(ControlChannel::fromIndex(i)));
            return out;
        },
        "The twelve control channels.");
}

} // namespace easel::py
