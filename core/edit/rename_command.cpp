#include "edit/rename_command.h"

#include "scene/scene.h"

namespace easel {

void RenameNodeCommand::apply(Scene& scene, SceneChanges& changes) {
    if (node_ >= 0 && static_cast<size_t>(node_) < scene.nodes.size())
        scene.nodes[static_cast<size_t>(node_)].name = after_;
    changes.markStructure();
}

void RenameNodeCommand::revert(Scene& scene, SceneChanges& changes) {
    if (node_ >= 0 && static_cast<size_t>(node_) < scene.nodes.size())
        scene.nodes[static_cast<size_t>(node_)].name = before_;
    changes.markStructure();
}

} // namespace easel
