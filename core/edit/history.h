#pragma once
// The command history: every edit is a Command that can be applied and reverted. Undo restores values
// bit-exactly (commands keep the exact before/after values they replace). The history has a memory cap:
// when the steps' bytes exceed it, the oldest steps are dropped first (a single step larger than the cap is
// dropped too, so the cap always holds; that edit then cannot be undone).
#include "edit/changes.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace easel {

struct Scene;

class Command {
  public:
    virtual ~Command() = default;
    virtual void apply(Scene& scene, SceneChanges& changes) = 0;
    virtual void revert(Scene& scene, SceneChanges& changes) = 0;
    virtual size_t bytes() const = 0;
    virtual std::string label() const = 0;
    // The node selection an undo of this command restores (a delete: the nodes it removed, back again);
    // null: the undo leaves the selection as it is.
    virtual const std::vector<int>* selectionBefore() const { return nullptr; }
};

class History {
  public:
    static constexpr size_t kDefaultCapBytes = size_t(512) << 20;
    explicit History(size_t capBytes = kDefaultCapBytes) : cap_(capBytes) {}

    // Applies the command and records it (clearing the redo steps).
    void execute(std::unique_ptr<Command> cmd, Scene& scene, SceneChanges& changes);
    // Records a command whose effect is already in the scene (a finished brush stroke).
    void record(std::unique_ptr<Command> cmd);

    bool undo(Scene& scene, SceneChanges& changes);
    bool redo(Scene& scene, SceneChanges& changes);
    bool canUndo() const { return undoCount_ > 0; }
    bool canRedo() const { return undoCount_ < steps_.size(); }
    // The step the last undo reverted (the next redo's), or null.
    const Command* nextRedo() const {
        return undoCount_ < steps_.size() ? steps_[undoCount_].get() : nullptr;
    }
    std::string undoLabel() const;
    std::string redoLabel() const;

    size_t size() const { return steps_.size(); } // undo + redo steps
    size_t undoCount() const { return undoCount_; }
    size_t bytes() const { return bytes_; }
    size_t cap() const { return cap_; }
    void setCap(size_t capBytes);
    void clear();
    // Increases with every execute, record, undo and redo (something changed).
    uint64_t revision() const { return revision_; }
    // Names the state the history is at: each recorded step gets its own id, and undo or redo back to a
    // step gives its id again ("document modified" tracking: undoing back to the saved state is unmodified).
    uint64_t stateId() const { return undoCount_ ? serials_[undoCount_ - 1] : base_; }

  private:
    void dropRedo();
    void enforceCap();
    std::vector<std::unique_ptr<Command>> steps_; // oldest first; [0, undoCount_) are done
    std::vector<size_t> stepBytes_;
    std::vector<uint64_t> serials_;      // each step's id (stateId)
    uint64_t nextSerial_ = 1, base_ = 0; // base_: the state before the oldest step kept
    size_t undoCount_ = 0;
    size_t bytes_ = 0;
    size_t cap_;
    uint64_t revision_ = 0;
};

} // namespace easel
