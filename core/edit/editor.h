#pragma once
// The editing layer that the UI, the command line and scripts share: selection, brush strokes, every
// undoable edit, keys and time. All edits go through the history; every change is marked in changes() so
// the renderer uploads only what changed and renders only when something did.
//
// Typical app use:
//   Editor editor(scene);
//   // brush (mouse down / drag / up), unless ImGui wants the mouse:
//   editor.beginStroke(); editor.strokeTo(camera, uv); ...; editor.endStroke();
//   // widgets: editor.setParam("bleedingRadius", 12.0) when the edit ends (IsItemDeactivatedAfterEdit)
//   // Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y: editor.undo(), editor.redo()
//   // each frame: if (editor.changes().any()) { upload editor.changes(); render; editor.changes().clear(); }
#include "edit/changes.h"
#include "edit/history.h"
#include "paint/brush.h"
#include "paint/dab.h"
#include "paint/hit.h"
#include "paint/spatial.h"
#include "scene/camera_view.h"
#include "scene/scene.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace easel {

class PaintCommand;

struct StylePreset;

// nullopt on success, else a message naming the field and the problem.
using EditError = std::optional<std::string>;

class Editor {
  public:
    explicit Editor(Scene& scene, size_t historyCapBytes = History::kDefaultCapBytes);

    Scene& scene() { return scene_; }
    const Scene& scene() const { return scene_; }
    History& history() { return history_; }
    SceneChanges& changes() { return changes_; }
    SceneIndex& index() { return index_; }
    // Call after replacing the scene's geometry (open a file): drops spatial indices, history and selection.
    void sceneReplaced();

    // ---- selection (node indices) ----
    const std::vector<int>& selection() const { return selection_; }
    void setSelection(std::vector<int> nodes);
    // Selects the node with this name, or else the first node whose mesh has it. `add` keeps the selection.
    EditError selectByName(const std::string& name, bool add = false);
    // Every primitive of the selected nodes' meshes.
    std::vector<PaintTarget> selectedPrimitives() const;

    // ---- brush ----
    BrushSettings brush;
    // Validates and sets the brush (radius, strength and value clamped into range).
    EditError setBrush(const BrushSettings& b);
    // Nearest hit of a ray: with a selection, only selected nodes are hit; proxies included.
    std::optional<SceneHit> pick(const Ray& ray);
    void beginStroke();
    // A cursor position (normalised viewport coordinates, origin top left). The first call after
    // beginStroke dabs there; later calls dab every kDabSpacing * radius pixels along the path. Returns the
    // dabs' combined result (changed ranges are also marked in changes()).
    DabResult strokeTo(const ViewCamera& camera, glm::vec2 uv);
    // One dab at a world point with a world radius, inside the current stroke (or as its own stroke when
    // none is open). Targets: the selection, or the node `hitNode` when nothing is selected.
    DabResult dabAt(const glm::vec3& centre, float worldRadius, const DabView& view, int hitNode);
    // Ends the stroke: everything it changed becomes one history step. Returns whether anything changed.
    bool endStroke();
    // Ends the stroke and restores the values from before it (Esc).
    void cancelStroke();
    bool inStroke() const { return stroking_; }
    // Brush radius in world units at a world point seen through a camera.
    float worldRadius(const ViewCamera& camera, const glm::vec3& at) const;

    // ---- edits: each is one history step; nothing is recorded when nothing changes ----
    EditError flood(ControlChannel channel, float value); // on the selection: adds value * kFloodScale
    // Writes one channel at given vertices of a node's mesh (one step): `vertices` number the vertices of
    // the mesh's primitives one after another (primitive 0 first); `values` holds one value per vertex, or
    // one for all. `add` adds to the current values instead of replacing them. Values are clamped to
    // +-kPaintValueLimit; a vertex given twice takes its last value (or both additions).
    EditError setVertexValues(int node, ControlChannel channel, const std::vector<uint32_t>& vertices,
                              const std::vector<float>& values, bool add = false);
    EditError reset(ControlChannel channel); // on the selection: sets 0
    EditError setStyle(const std::string& style);
    // A style or framework parameter of the active style, validated and clamped through its declaration.
    // `warning` (optional) receives a note when the value was clamped.
    EditError setParam(const std::string& name, ParamValue value, std::string* warning = nullptr);
    // Replaces the stylization with a preset (one step); `warnings` gets the preset's warnings.
    EditError applyStylePreset(const StylePreset& preset, std::vector<std::string>* warnings = nullptr);
    EditError setStylization(const Stylization& s, const std::string& label);
    EditError setMaterial(int index, const Material& m, const std::string& label = "Edit material");
    // A painterly/proxy attribute, validated through the material declarations.
    EditError setMaterialParam(int index, const std::string& name, ParamValue value,
                               std::string* warning = nullptr);
    EditError setTransform(int node, const Transform& t);
    // The scene's view bookmarks, replaced as one step (names must not be empty).
    EditError setViewBookmarks(std::vector<Scene::ViewBookmark> marks, const std::string& label);
    // Several nodes' transforms as one step (a handle dragged on a multiple selection), labelled
    // "<label> <node>" for one node and "<label> N objects" for more.
    EditError setTransforms(const std::vector<std::pair<int, Transform>>& edits, const std::string& label);
    EditError setVisible(int node, bool visible);
    // Deletes the nodes and everything under them (one step; later nodes are renumbered, meshes and
    // materials stay so that undo is exact). Clears the selection.
    EditError deleteNodes(const std::vector<int>& nodes);
    // Duplicates each node with a mesh as a new root at the same world placement, with its own copy of the
    // mesh (painted values and keys included) and the same material; children are not copied. One step;
    // selects the copies.
    EditError duplicateNodes(const std::vector<int>& nodes);
    // The timeline's range and rate (one step): first <= last, fps in (0, 1000].
    EditError setTimeline(int firstFrame, int lastFrame, double fps);
    // Adds a proxy: a root node named `name` holding `geometry` with a new proxy material. Returns the node.
    // A glTF camera placed where `view` looks from (its view matrix, field of view and clip planes), as a
    // new root node named `name` (made unique: "Camera", "Camera 2", ...); one undo step. Returns the node.
    int addCameraFromView(const ViewCamera& view, const std::string& name = "Camera");
    int addProxy(const std::string& name, Primitive geometry, const Transform& transform,
                 Material material = {});

    // ---- keys (at the timeline's current time) ----
    // Auto-key (on by default, as in Maya): a paint edit (stroke, flood, reset, vertex values) on a control
    // map that has keys also keys that map at the current time, in the same undo step. Maps without keys
    // are not animated and keep their paint either way.
    bool autoKey = true;
    struct UnkeyedPaint {
        int mesh = -1, primitive = -1;
        ControlMap map = ControlMap::Pigment;
        friend bool operator==(const UnkeyedPaint&, const UnkeyedPaint&) = default;
    };
    // With auto-key off: keyed maps painted since the last frame change and not keyed since. The next frame
    // change replaces their paint with the keys' values (the editor warns while this is not empty).
    const std::vector<UnkeyedPaint>& unkeyedPaint() const { return unkeyed_; }
    // How many unkeyed maps the last time change replaced with their keys' values (then 0 until the next).
    size_t takeLostUnkeyed() { return std::exchange(lostUnkeyed_, 0); }
    // Keys the painted values of the selection: `map` only, or every map that is painted or keyed.
    EditError setPaintKeys(std::optional<ControlMap> map, Interpolation interp = Interpolation::Linear);
    EditError deletePaintKeys(std::optional<ControlMap> map);
    // Keys a parameter: target "style" or "material:<i>"; value = the current one when nullopt.
    EditError setParamKey(const std::string& target, const std::string& name, std::optional<ParamValue> value,
                          Interpolation interp = Interpolation::Linear);
    EditError deleteParamKey(const std::string& target, const std::string& name);

    // ---- time: evaluates every key at the new time (not an edit: not in the history) ----
    void setTime(double seconds);
    // time = frame / fps
    void setFrame(double frame);
    // Re-evaluates keys at the current time (after loading a scene with keys).
    void evaluateKeys();

    bool undo();
    bool redo();

  private:
    std::vector<PaintTarget> targetsFor(int hitNode) const;
    std::vector<UnkeyedPaint> keyedMapsOf(const std::vector<PaintDelta>& deltas) const;
    // Records a paint edit already in the scene, with its auto-keys (see autoKey).
    void recordPaint(std::unique_ptr<PaintCommand> cmd);
    void noteUnkeyed(const Command& undoneOrRedone);
    std::vector<UnkeyedPaint> unkeyed_;
    size_t lostUnkeyed_ = 0;
    void markDab(const DabResult& r);
    Scene& scene_;
    History history_;
    SceneChanges changes_;
    SceneIndex index_;
    std::vector<int> selection_;
    bool stroking_ = false;
    StrokeRecorder recorder_;
    std::optional<glm::vec2> lastPx_;
    float carry_ = 0.0f; // pixels travelled since the last dab
};

} // namespace easel
