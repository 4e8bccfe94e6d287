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

// The whole stylization (style name and global values): a parameter set, a style switch or a preset.
class StylizationCommand : public Command {
  public:
    StylizationCommand(std::string label, Stylization before, Stylization after)
        : label_(std::move(label)), before_(std::move(before)), after_(std::move(after)) {}
    void apply(Scene& scene, SceneChanges& changes) override;
    void revert(Scene& scene, SceneChanges& changes) override;
    size_t bytes() const override;
    std::string label() const override { return label_; }

  private:
    std::string label_;
    Stylization before_, after_;
};

class MaterialCommand : public Command {
  public:
    MaterialCommand(std::string label, int index, Material before, Material after)
        : label_(std::move(label)), index_(index), before_(std::move(before)), after_(std::move(after)) {}
    void apply(Scene& scene, SceneChanges& changes) override;
    void revert(Scene& scene, SceneChanges& changes) override;
    size_t bytes() const override;
    std::string label() const override { return label_; }

  private:
    std::string label_;
    int index_;
    Material before_, after_;
};

// A node's transform and visibility.
class NodeCommand : public Command {
  public:
    struct State {
        Transform transform;
        bool visible = true;
    };
    NodeCommand(std::string label, int node, State before, State after)
        : label_(std::move(label)), node_(node), before_(before), after_(after) {}
    void apply(Scene& scene, SceneChanges& changes) override;
    void revert(Scene& scene, SceneChanges& changes) override;
    size_t bytes() const override { return sizeof(*this) + label_.capacity(); }
    std::string label() const override { return label_; }

  private:
    std::string label_;
    int node_;
    State before_, after_;
};

// Sets, replaces or deletes one paint key (nullopt = no key at that time).
class PaintKeyCommand : public Command {
  public:
    PaintKeyCommand(int mesh, int primitive, ControlMap map, double time, std::optional<PaintKey> before,
                    std::optional<PaintKey> after)
        : mesh_(mesh), primitive_(primitive), map_(map), time_(time), before_(std::move(before)),
          after_(std::move(after)) {}
    void apply(Scene& scene, SceneChanges& changes) override { put(scene, changes, after_); }
    void revert(Scene& scene, SceneChanges& changes) override { put(scene, changes, before_); }
    size_t bytes() const override;
    std::string label() const override { return after_ ? "Set paint key" : "Delete paint key"; }

  private:
    void put(Scene& scene, SceneChanges& changes, const std::optional<PaintKey>& key);
    int mesh_, primitive_;
    ControlMap map_;
    double time_;
    std::optional<PaintKey> before_, after_;
};

// Replaces one parameter track (nullopt = no track) - setting or deleting a parameter key.
class ParamTrackCommand : public Command {
  public:
    ParamTrackCommand(std::string label, std::string target, std::string param,
                      std::optional<ParamTrack> before, std::optional<ParamTrack> after)
        : label_(std::move(label)), target_(std::move(target)), param_(std::move(param)),
          before_(std::move(before)), after_(std::move(after)) {}
    void apply(Scene& scene, SceneChanges& changes) override { put(scene, changes, after_); }
    void revert(Scene& scene, SceneChanges& changes) override { put(scene, changes, before_); }
    size_t bytes() const override;
    std::string label() const override { return label_; }

  private:
    void put(Scene& scene, SceneChanges& changes, const std::optional<ParamTrack>& track);
    std::string label_, target_, param_;
    std::optional<ParamTrack> before_, after_;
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

// The node hierarchy (nodes, roots and the animations that target nodes) as a whole: deleting nodes, which
// renumbers the ones after them. Meshes, materials and everything else stay, so undo restores the exact
// scene.
class NodeTreeCommand : public Command {
  public:
    struct Tree {
        std::vector<Node> nodes;
        std::vector<int> roots;
        std::vector<Animation> animations; // channels name nodes by index: renumbered with them
        std::vector<Skin> skins;           // joints name nodes by index: renumbered with them
    };
    NodeTreeCommand(std::string label, Tree before, Tree after)
        : label_(std::move(label)), before_(std::move(before)), after_(std::move(after)) {}
    void apply(Scene& scene, SceneChanges& changes) override;
    void revert(Scene& scene, SceneChanges& changes) override;
    size_t bytes() const override;
    std::string label() const override { return label_; }

  private:
    std::string label_;
    Tree before_, after_;
};

// The timeline's range and rate (the current time is not an edit and is left alone).
class TimelineCommand : public Command {
  public:
    TimelineCommand(Timeline before, Timeline after) : before_(before), after_(after) {}
    void apply(Scene& scene, SceneChanges& changes) override;
    void revert(Scene& scene, SceneChanges& changes) override;
    size_t bytes() const override { return sizeof(*this); }
    std::string label() const override { return "Timeline range"; }

  private:
    Timeline before_, after_;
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
