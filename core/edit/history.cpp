#include "edit/history.h"

namespace easel {

void History::execute(std::unique_ptr<Command> cmd, Scene& scene, SceneChanges& changes) {
    if (!cmd) return;
    cmd->apply(scene, changes);
    record(std::move(cmd));
}

void History::record(std::unique_ptr<Command> cmd) {
    if (!cmd) return;
    dropRedo();
    size_t b = cmd->bytes();
    steps_.push_back(std::move(cmd));
    stepBytes_.push_back(b);
    serials_.push_back(nextSerial_++);
    bytes_ += b;
    ++undoCount_;
    ++revision_;
    enforceCap();
}

bool History::undo(Scene& scene, SceneChanges& changes) {
    if (undoCount_ == 0) return false;
    steps_[--undoCount_]->revert(scene, changes);
    ++revision_;
    return true;
}

bool History::redo(Scene& scene, SceneChanges& changes) {
    if (undoCount_ >= steps_.size()) return false;
    steps_[undoCount_++]->apply(scene, changes);
    ++revision_;
    return true;
}

std::string History::undoLabel() const {
    return canUndo() ? steps_[undoCount_ - 1]->label() : std::string();
}
std::string History::redoLabel() const {
    return canRedo() ? steps_[undoCount_]->label() : std::string();
}

void History::setCap(size_t capBytes) {
    cap_ = capBytes;
    enforceCap();
}

void History::clear() {
    steps_.clear();
    stepBytes_.clear();
    serials_.clear();
    base_ = nextSerial_++;
    undoCount_ = 0;
    bytes_ = 0;
}

void History::dropRedo() {
    while (steps_.size() > undoCount_) {
        bytes_ -= stepBytes_.back();
        steps_.pop_back();
        stepBytes_.pop_back();
        serials_.pop_back();
    }
}

void History::enforceCap() {
    // Redo steps go first (they are the least likely to be wanted), then the oldest undo steps.
    while (bytes_ > cap_ && steps_.size() > undoCount_) {
        bytes_ -= stepBytes_.back();
        steps_.pop_back();
        stepBytes_.pop_back();
        serials_.pop_back();
    }
    size_t drop = 0, freed = 0;
    while (bytes_ - freed > cap_ && drop < steps_.size()) freed += stepBytes_[drop++];
    if (drop == 0) return;
    steps_.erase(steps_.begin(), steps_.begin() + static_cast<std::ptrdiff_t>(drop));
    stepBytes_.erase(stepBytes_.begin(), stepBytes_.begin() + static_cast<std::ptrdiff_t>(drop));
    base_ = serials_[drop - 1];
    serials_.erase(serials_.begin(), serials_.begin() + static_cast<std::ptrdiff_t>(drop));
    bytes_ -= freed;
    undoCount_ -= drop;
}

} // namespace easel
