#pragma once
// Where named widgets were drawn in the last frame, in window coordinates: scripts and workflow tests move
// the real pointer onto them (a row of the outliner, a file dialog's button, a panel's edge) as an artist
// would, without knowing the layout.
#include <imgui.h>

#include <optional>
#include <string>
#include <vector>

namespace easel::ui {

struct ItemRect {
    ImVec2 min, max;
    ImVec2 centre() const { return ImVec2((min.x + max.x) * 0.5f, (min.y + max.y) * 0.5f); }
};

// Starts a frame's record; the last frame's stays readable until the next call.
void beginItemFrame();
// Records the last ImGui item (or the current window) under a name.
void noteItem(const std::string& name);
void noteWindow(const std::string& name);
// A name recorded in the last complete frame.
std::optional<ItemRect> itemRect(const std::string& name);
// Every name of the last complete frame, for an error that lists what there is.
std::vector<std::string> itemNames();

} // namespace easel::ui
