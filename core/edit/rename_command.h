#pragma once
// Renaming a node, as an undoable command.
#include "edit/history.h"

#include <string>

namespace easel {

class RenameNodeCommand : public Command {
  public:
    RenameNodeCommand(int node, std::string before, std::string after)
        : node_(node), before_(std::move(before)), after_(std::move(after)) {}
    void apply(Scene& scene, SceneChanges& changes) override;
    void revert(Scene& scene, SceneChanges& changes) override;
    size_t bytes() const override { return sizeof(*this) + before_.capacity() + after_.capacity(); }
    std::string label() const override { return "Rename " + before_; }

  private:
    int node_;
    std::string before_, after_;
};

} // namespace easel
