#pragma once
// The concrete undoable edits. Each stores exact before/after state (sparse for painted values), so undo and
// redo are bit-exact. Build them through Editor (edit/editor.h), which validates input first.
#include "edit/history.h"
#include "paint/dab.h"
#include "scene/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace easel {

// Painted values: a brush stroke, a flood or a reset (one step, any number of maps and primitives).
class PaintCommand : public Command {
  public:
    PaintCommand(std::string label, std::vector<PaintDelta> deltas)
        : label_(std::move(label)), deltas_(std::move(deltas)) {}
    void apply(Scene& scene, SceneChanges& changes) override;
    void revert(Scene& scene, SceneChanges& changes) override;
    size_t bytes() const override;
    std::string label() const override { return label_; }
    const std::vector<PaintDelta>& deltas() const { return deltas_; }

  private:
    std::string label_;
    std::vector<PaintDelta> deltas_;
};

// An edit between two whole states of something: apply puts `after`, revert puts `before`. A derived
// command says how a state is put (and what else it names: an index, a track).
template <class State> class StateCommand : public Command {
  public:
    StateCommand(std::string label, State before, State after)
        : label_(std::move(label)), before_(std::move(before)), after_(std::move(after)) {}
    void apply(Scene& scene, SceneChanges& changes) final { put(scene, changes, after_); }
    void revert(Scene& scene, SceneChanges& changes) final { put(scene, changes, before_); }
    std::string label() const override { return label_; }

  protected:
    virtual void put(Scene& scene, SceneChanges& changes, const State& state) = 0;
    std::string label_;
    State before_, after_;
};

// The whole stylization (style name and global values): a parameter set, a style switch or a preset.
class StylizationCommand : public StateCommand<Stylization> {
  public:
    using StateCommand::StateCommand;
    size_t bytes() const override;

  private:
    void put(Scene& scene, SceneChanges& changes, const Stylization& s) override;
};

class MaterialCommand : public StateCommand<Material> {
  public:
    MaterialCommand(std::string label, int index, Material before, Material after)
        : StateCommand(std::move(label), std::move(before), std::move(after)), index_(index) {}
    size_t bytes() const override;

  private:
    void put(Scene& scene, SceneChanges& changes, const Material& m) override;
    int index_;
};

// A node's transform and visibility.
struct NodeState {
    Transform transform;
    bool visible = true;
};
class NodeCommand : public StateCommand<NodeState> {
  public:
    using State = NodeState;
    NodeCommand(std::string label, int node, State before, State after)
        : StateCommand(std::move(label), before, after), node_(node) {}
    size_t bytes() const override { return sizeof(*this) + label_.capacity(); }

  private:
    void put(Scene& scene, SceneChanges& changes, const State& state) override;
    int node_;
};

// The scene's view bookmarks (View > Bookmarks: add, rename, delete).
class BookmarksCommand : public StateCommand<std::vector<Scene::ViewBookmark>> {
  public:
    using StateCommand::StateCommand;
    size_t bytes() const override {
        size_t b = sizeof(*this) + label_.capacity();
        for (const auto* v : {&before_, &after_})
            for (const auto& m : *v) b += sizeof(m) + m.name.capacity();
        return b;
    }

  private:
    void put(Scene& scene, SceneChanges&, const std::vector<Scene::ViewBookmark>& marks) override {
        scene.viewBookmarks = marks;
    }
};

// Sets, replaces or deletes one paint key (nullopt = no key at that time).
class PaintKeyCommand : public StateCommand<std::optional<PaintKey>> {
  public:
    PaintKeyCommand(int mesh, int primitive, ControlMap map, double time, std::optional<PaintKey> before,
                    std::optional<PaintKey> after)
        : StateCommand(after ? "Set paint key" : "Delete paint key", std::move(before), std::move(after)),
          mesh_(mesh), primitive_(primitive), map_(map), time_(time) {}
    size_t bytes() const override;

  private:
    void put(Scene& scene, SceneChanges& changes, const std::optional<PaintKey>& key) override;
    int mesh_, primitive_;
    ControlMap map_;
    double time_;
};

// Replaces one parameter track (nullopt = no track) - setting or deleting a parameter key.
class ParamTrackCommand : public StateCommand<std::optional<ParamTrack>> {
  public:
    ParamTrackCommand(std::string label, std::string target, std::string param,
                      std::optional<ParamTrack> before, std::optional<ParamTrack> after)
        : StateCommand(std::move(label), std::move(before), std::move(after)), target_(std::move(target)),
          param_(std::move(param)) {}
    size_t bytes() const override;

  private:
    void put(Scene& scene, SceneChanges& changes, const std::optional<ParamTrack>& track) override;
    std::string target_, param_;
};

// Adds a node (a root) with its own mesh and material; undo removes them. They are appended at the end of
// the scene's arrays, and history is linear, so they are still last when undone.
class AddNodeCommand : public Command {
  public:
    AddNodeCommand(std::string label, Node node, Mesh mesh, std::optional<Material> material)
        : label_(std::move(label)), node_(std::move(node)), mesh_(std::move(mesh)),
          material_(std::move(material)) {}
    void apply(Scene& scene, SceneChanges& changes) override;
    void revert(Scene& scene, SceneChanges& changes) override;
    size_t bytes() const override;
    std::string label() const override { return label_; }

  private:
    std::string label_;
    Node node_;
    Mesh mesh_;
    std::optional<Material> material_;
};

// Adds a camera and a root node that holds it; undo removes both (appended last, as AddNodeCommand).
class AddCameraCommand : public Command {
  public:
    AddCameraCommand(Node node, Camera camera) : node_(std::move(node)), camera_(std::move(camera)) {}
    void apply(Scene& scene, SceneChanges& changes) override;
    void revert(Scene& scene, SceneChanges& changes) override;
    size_t bytes() const override { return sizeof(*this) + node_.name.capacity() + camera_.name.capacity(); }
    std::string label() const override { return "Camera from view (" + node_.name + ")"; }

  private:
    Node node_;
    Camera camera_;
};

// The node hierarchy (nodes, roots and the animations that target nodes) as a whole: deleting nodes, which
// renumbers the ones after them. Meshes, materials and everything else stay, so undo restores the exact
// scene.
struct NodeTree {
    std::vector<Node> nodes;
    std::vector<int> roots;
    std::vector<Animation> animations; // channels name nodes by index: renumbered with them
    std::vector<Skin> skins;           // joints name nodes by index: renumbered with them
};
class NodeTreeCommand : public StateCommand<NodeTree> {
  public:
    using Tree = NodeTree;
    using StateCommand::StateCommand;
    size_t bytes() const override;
    // The selection the edit was made on (the deleted nodes): an undo selects them again.
    void setSelectionBefore(std::vector<int> s) { selectionBefore_ = std::move(s); }
    const std::vector<int>* selectionBefore() const override { return &selectionBefore_; }

  private:
    void put(Scene& scene, SceneChanges& changes, const Tree& tree) override;
    std::vector<int> selectionBefore_;
};

// The timeline's range and rate (the current time is not an edit and is left alone).
class TimelineCommand : public StateCommand<Timeline> {
  public:
    TimelineCommand(Timeline before, Timeline after) : StateCommand("Timeline range", before, after) {}
    size_t bytes() const override { return sizeof(*this); }

  private:
    void put(Scene& scene, SceneChanges& changes, const Timeline& t) override;
};

// Several commands as one step (applied in order, reverted in reverse).
class CompositeCommand : public Command {
  public:
    explicit CompositeCommand(std::string label) : label_(std::move(label)) {}
    void add(std::unique_ptr<Command> c) { parts_.push_back(std::move(c)); }
    bool empty() const { return parts_.empty(); }
    void apply(Scene& scene, SceneChanges& changes) override;
    void revert(Scene& scene, SceneChanges& changes) override;
    size_t bytes() const override;
    std::string label() const override { return label_; }

  private:
    std::string label_;
    std::vector<std::unique_ptr<Command>> parts_;
};

// Approximate heap bytes of declared values (for the history cap).
size_t paramValuesBytes(const ParamValues& values);

} // namespace easel
